<?xml version="1.0"?>
<!-- Exp "servo" (Kumar & Behera, RA-L 2024, Table "Visual servoing performance"): take off,
     hover, find the apple held on a stick in front of the vehicle, then keep the jaw 0.20 m
     before it while the experiment moves the stick in x, y or z (runtime/servo_experiment.hpp).
     The experiment sets `hold_s` (how long HoldStandoff holds, s), `standoff`, `below` (m) and `lead` (s)
     on the blackboard before the first tick.
     Guards as in the mission: the kill switch and localization health land the drone. -->
<root BTCPP_format="4" main_tree_to_execute="Servo">
  <include path="../harvest_nodes.xml"/>
  <include path="../subtrees/safe_landing.xml"/>

  <BehaviorTree ID="Servo">
    <Sequence name="experiment">
      <Script code="aborted := false; airborne := false"/>
      <ReactiveFallback name="guarded_or_land">
        <ReactiveSequence name="guarded" _skipIf="aborted">
          <KillSwitchReleased/>
          <LocalizationHealthy grace="1.5" _skipIf="!airborne"/>
          <Sequence name="flight">
            <Timeout name="wait_for_localization" msec="10000">
              <RetryUntilSuccessful num_attempts="-1">
                <LocalizationHealthy name="localization_ready"/>
              </RetryUntilSuccessful>
            </Timeout>
            <ArmMotors/>
            <TakeOff altitude="1.0" _onSuccess="airborne := true"/>
            <Hover altitude="1.0" tolerance="0.05" stable_time="2.0"/>
            <DetectFruit min_confidence="0.5" count="{apples_seen}"/>
            <SelectTarget policy="nearest" target="{target}"/>
            <HoldStandoff target="{target}" standoff="{standoff}" below="{below}" lead="{lead}"
                          duration="{hold_s}" max_lost="1.0"
                          timeout="600"/>
            <Land/>
            <Disarm _onSuccess="airborne := false"/>
          </Sequence>
        </ReactiveSequence>
        <SubTree ID="SafeLanding" _autoremap="true"/>
      </ReactiveFallback>
    </Sequence>
  </BehaviorTree>
</root>
