<?xml version="1.0"?>
<!-- LoopInt over a static queue, a reactive fallback and RetryUntilSuccessful. -->
<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="sum := 0; attempts := 0"/>
      <LoopInt queue="1;2;3;4" value="{item}">
        <Script code="sum += item"/>
      </LoopInt>
      <ReactiveFallback>
        <ScriptCondition code="sum == 10"/>
        <AlwaysFailure/>
      </ReactiveFallback>
      <RetryUntilSuccessful num_attempts="5">
        <Sequence>
          <Script code="attempts += 1"/>
          <ScriptCondition code="attempts &gt;= 3"/>
        </Sequence>
      </RetryUntilSuccessful>
    </Sequence>
  </BehaviorTree>
</root>
