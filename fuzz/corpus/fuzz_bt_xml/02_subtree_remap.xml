<?xml version="1.0"?>
<!-- SubTree remapping: the child writes its port "result" into the parent's "answer". -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <SetBlackboard output_key="goal" value="shelf_3"/>
      <SubTree ID="Pick" target="{goal}" result="{answer}" attempts="2"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Pick">
    <Sequence>
      <Script code="result := 'picked from ' .. target"/>
      <Script code="tries := attempts"/>
    </Sequence>
  </BehaviorTree>
</root>
