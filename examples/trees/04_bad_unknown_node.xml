<?xml version="1.0"?>
<!-- Deliberately invalid: "OpenGripper" is not registered (airet bt check reports line 6). -->
<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <OpenGripper width="0.08"/>
    </Sequence>
  </BehaviorTree>
</root>
