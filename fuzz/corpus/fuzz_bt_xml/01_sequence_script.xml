<?xml version="1.0"?>
<!-- Scripts, arithmetic and a pre-condition: a counter reaches 3, the greeting is built with '..'. -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="count := 0; name := 'world'"/>
      <Repeat num_cycles="3">
        <Script code="count += 1"/>
      </Repeat>
      <Script code="greeting := 'hello ' .. name; ratio := count / 2"/>
      <AlwaysSuccess _skipIf="count != 3" _onSuccess="done := true"/>
    </Sequence>
  </BehaviorTree>
</root>
