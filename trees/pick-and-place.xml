<?xml version="1.0"?>
<!-- Thesis Figure 4-5: move to a location, pick a product and place it in the basket. The runner
     sets {robot}, {object}, {location} and {target} (e.g. Table1, Hagelslag1, Basket1). -->
<root BTCPP_format="4" main_tree_to_execute="PickAndPlace">
  <include path="pick-place-subtrees.xml"/>
  <BehaviorTree ID="PickAndPlace">
    <Sequence>
      <Fallback>
        <IsAt location="{location}"/>
        <DesiredState predicate="isAt" target="{location}"/>
      </Fallback>
      <SubTree ID="PickObject" _autoremap="true"/>
      <SubTree ID="PlaceObject" _autoremap="true"/>
    </Sequence>
  </BehaviorTree>
</root>
