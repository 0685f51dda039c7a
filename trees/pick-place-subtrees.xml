<?xml version="1.0"?>
<!-- The reusable parts of Airet missions (thesis Figure 4-5): reason about a task, then reach its
     encoded desire by active inference with the reasoner's priors over plans E. Every tick first
     applies fault reports to the knowledge, so the next Reason sees a failed component at once. -->
<root BTCPP_format="4">
  <BehaviorTree ID="PickObject">
    <ReactiveSequence>
      <UpdateKnowledge/>
      <Reason robot_type="TIAGo++" robot="{robot}" task="pick" object="{object}" target="{target}"
              priors="{pick_priors}"/>
      <Fallback>
        <IsHolding object="{object}"/>
        <DesiredState predicate="isHolding" object="{object}" priors="{pick_priors}"/>
      </Fallback>
    </ReactiveSequence>
  </BehaviorTree>

  <BehaviorTree ID="PlaceObject">
    <ReactiveSequence>
      <UpdateKnowledge/>
      <Reason robot_type="TIAGo++" robot="{robot}" task="place" object="{object}" target="{target}"
              priors="{place_priors}"/>
      <Fallback>
        <IsPlacedAt object="{object}" target="{target}"/>
        <DesiredState predicate="isPlacedAt" object="{object}" target="{target}" priors="{place_priors}"/>
      </Fallback>
    </ReactiveSequence>
  </BehaviorTree>
</root>
