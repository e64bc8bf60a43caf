<?xml version="1.0"?>
<root BTCPP_format="4">
  <include path="../harvest_nodes.xml"/>
  <TreeNodesModel>
    <SubTree ID="PickFruit">
      <input_port name="target">instance id of the apple to pick</input_port>
    </SubTree>
  </TreeNodesModel>

  <!-- One attempt, as in the paper's state machine: open, servo, grasp, retreat, deliver,
       release. A failed attempt opens the jaw (it may hold trellis wood), marks the apple as
       failed, and goes back to the observation pose; the mission goes on with the next apple. -->
  <BehaviorTree ID="PickFruit">
    <Sequence name="steps">
      <OpenGripper timeout="5"/>
      <Fallback name="attempt">
        <Sequence name="grasp_and_deliver">
          <VisualServo target="{target}" standoff="0.0" approach_speed="0.30" tolerance="0.02"/>
          <Grasp timeout="5"/>
          <IsGrasped/>
          <Retreat distance="0.30"/>
          <Deliver spot="-0.84;-1.5;0.9"/>
          <Release timeout="5"/>
          <MarkTarget target="{target}" state="delivered"/>
          <Script code="harvested += 1"/>
        </Sequence>
        <Sequence name="recover">
          <Release timeout="5"/>
          <MarkTarget target="{target}" state="failed"/>
          <Script code="failed_attempts += 1"/>
        </Sequence>
      </Fallback>
      <ReturnToHover altitude="1.0"/>
    </Sequence>
  </BehaviorTree>
</root>
