<?xml version="1.0"?>
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <DesiredState predicate="isAt" target="{location}"/>
  </BehaviorTree>
</root>
