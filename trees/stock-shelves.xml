<?xml version="1.0"?>
<!-- The stocking mission of `airet demo`: take each product from the table to the shelf it
     belongs on. A product that cannot be stocked (the reasoner finds the task ill-posed, or no
     healthy arm can do it) is declined and the mission goes on with the next one. -->
<root BTCPP_format="4" main_tree_to_execute="StockShelves">
  <include path="pick-place-subtrees.xml"/>

  <BehaviorTree ID="StockProduct">
    <Sequence>
      <SubTree ID="PickObject" _autoremap="true"/>
      <SubTree ID="PlaceObject" _autoremap="true"/>
    </Sequence>
  </BehaviorTree>

  <BehaviorTree ID="StockShelves">
    <Sequence>
      <ForceSuccess><SubTree ID="StockProduct" robot="{robot}" object="Hagelslag1" target="ShelfA"/></ForceSuccess>
      <ForceSuccess><SubTree ID="StockProduct" robot="{robot}" object="TomatoBox1" target="ShelfB"/></ForceSuccess>
      <ForceSuccess><SubTree ID="StockProduct" robot="{robot}" object="CerealBox1" target="ShelfA"/></ForceSuccess>
      <ForceSuccess><SubTree ID="StockProduct" robot="{robot}" object="YoghurtBottle1" target="ShelfC"/></ForceSuccess>
      <ForceSuccess><SubTree ID="StockProduct" robot="{robot}" object="TeaBox1" target="ShelfB"/></ForceSuccess>
    </Sequence>
  </BehaviorTree>
</root>
