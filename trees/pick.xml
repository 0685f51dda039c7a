<?xml version="1.0"?>
<!-- Pick {object} with {robot}: case studies 1, 2 and 3 (thesis §5-2). The runner sets {robot}
     and {object} on the root blackboard. -->
<root BTCPP_format="4" main_tree_to_execute="Pick">
  <include path="pick-place-subtrees.xml"/>
  <BehaviorTree ID="Pick">
    <SubTree ID="PickObject" _autoremap="true"/>
  </BehaviorTree>
</root>
