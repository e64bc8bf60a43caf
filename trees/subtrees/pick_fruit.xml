<?xml version="1.0"?>
<root BTCPP_format="4">
  <include path="../harvest_nodes.xml"/>
  <TreeNodesModel>
    <SubTree ID="PickFruit">
      <input_port name="target">instance id of the apple to pick</input_port>
    </SubTree>
    <SubTree ID="GraspAndDeliver">
      <input_port name="target">instance id of the apple to pick</input_port>
      <input_port name="clearance">VisualServo tip_clearance: fingertips short of the apple's far side [m]</input_port>
      <input_port name="preshape">PreshapeJaw margin: fingertip circle beyond the apple's radius [m]; 0.1 opens fully</input_port>
    </SubTree>
  </TreeNodesModel>

  <!-- One attempt, as in the paper's state machine: open, servo, grasp, retreat, deliver,
       release. A failed try opens the jaw fully (it may hold trellis wood: Retreat finds that
       out when the pull does not move the vehicle) and tries once more with the fingertips kept
       further short of the wood behind the apple; when that fails too the apple is marked failed
       and the mission goes on with the next one. Either way it goes back to the observation pose. -->
  <BehaviorTree ID="PickFruit">
    <Sequence name="steps">
      <OpenGripper timeout="5"/>
      <Fallback name="attempt">
        <SubTree ID="GraspAndDeliver" name="first_try" target="{target}" clearance="0.005" preshape="0.03"
                 _autoremap="true"/>
        <Sequence name="second_try">
          <Release name="let_go" timeout="5"/>
          <SubTree ID="GraspAndDeliver" name="short_of_the_wood" target="{target}" clearance="0.02" preshape="0.1"
                   _autoremap="true"/>
        </Sequence>
        <Sequence name="recover">
          <Release timeout="5"/>
          <MarkTarget target="{target}" state="failed"/>
          <Script code="failed_attempts += 1"/>
        </Sequence>
      </Fallback>
      <ReturnToHover/>
    </Sequence>
  </BehaviorTree>

  <!-- Fly a straight line to where the jaw takes the apple (approach_distance 0: the line ends at
       the grasp point; the servo takes over once the vehicle is there and slow, and finishes on
       the live estimate), grasp, confirm by stroke, pull the apple off its stem, fly to the
       nearest edge of the basket (arrived below 0.25 m/s: the apple keeps that speed as it falls,
       ~11 cm from 0.9 m, inside the basket) and let go as soon as the fingers opened 10 mm (the
       apple is free 5 mm past the contact stroke). -->
  <BehaviorTree ID="GraspAndDeliver">
    <Sequence name="grasp_and_deliver">
      <!-- the jaw closes to the apple's radius + `preshape` while the vehicle flies in (the retry,
           which starts at the apple and maybe at the wood, opens fully instead) -->
      <Parallel name="approach" success_count="-1" failure_count="1">
        <PreshapeJaw target="{target}" margin="{preshape}"/>
        <VisualServo target="{target}" standoff="0.0" approach_distance="0.0" approach_speed="0.50" gain="2.0" z_gain="3.0"
                     tolerance="0.02" stable_time="0.15" tip_clearance="{clearance}"/>
      </Parallel>
      <Grasp timeout="5"/>
      <IsGrasped/>
      <!-- pull toward 0.40 m back, done 7 cm back (the stem lets go after ~4 cm): the longer line
           pulls harder early, which matters at low battery (0.25 m took 0.9 s at 50 %, 0.4 m 0.5 s) -->
      <Retreat distance="0.40" tolerance="0.33"/>
      <Deliver spot="-0.84;-1.5;0.9" radius="0.2" arrival_speed="0.25"/>
      <Release timeout="5" opened_by="0.010"/>
      <MarkTarget target="{target}" state="delivered"/>
      <Script code="harvested += 1"/>
    </Sequence>
  </BehaviorTree>
</root>
