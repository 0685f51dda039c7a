<?xml version="1.0"?>
<!-- Case study 4 (thesis §5-2-4): pick {object} with the left arm, and when that desire cannot be
     reached, "the same behaviour tree is constructed for the right arm". With Airet, a fault
     report lowers the left arm's prior below idle's, the left desire fails and the right one is
     tried; the baseline, which does not reason on faults, keeps retrying the broken left arm. -->
<root BTCPP_format="4" main_tree_to_execute="PickLeftThenRight">
  <BehaviorTree ID="PickLeftThenRight">
    <ReactiveSequence>
      <UpdateKnowledge/>
      <Reason robot_type="TIAGo++" robot="{robot}" task="pick" object="{object}" priors="{pick_priors}"/>
      <Fallback>
        <IsHolding object="{object}"/>
        <DesiredState name="pick_with_left_arm" predicate="isHolding" object="{object}" side="left"
                      priors="{pick_priors}"/>
        <DesiredState name="pick_with_right_arm" predicate="isHolding" object="{object}" side="right"
                      priors="{pick_priors}"/>
      </Fallback>
    </ReactiveSequence>
  </BehaviorTree>
</root>
