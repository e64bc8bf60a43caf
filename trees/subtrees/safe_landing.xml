<?xml version="1.0"?>
<root BTCPP_format="4">
  <include path="../harvest_nodes.xml"/>
  <!-- Where every guard ends: let go of anything held, land, stop the motors. Reported as a
       FAILURE, because the mission was aborted. -->
  <BehaviorTree ID="SafeLanding">
    <ForceFailure>
      <Sequence name="safe_landing">
        <Script code="aborted := true"/>
        <Land/>
        <Disarm/>
      </Sequence>
    </ForceFailure>
  </BehaviorTree>
</root>
