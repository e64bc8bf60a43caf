<?xml version="1.0"?>
<!-- The harvesting mission (Kumar & Behera, RA-L 2024, state machine of Fig. 2): arm, take off,
     hover at 1 m, then detect, select, pick and deliver apples until none is left, from one
     viewpoint after another until the rig has been searched; land and disarm. Reactive guards (kill switch, battery, localization health) are checked on every
     tick and land the drone safely when one fails. -->
<root BTCPP_format="4" main_tree_to_execute="Harvest">
  <include path="harvest_nodes.xml"/>
  <include path="subtrees/pick_fruit.xml"/>
  <include path="subtrees/safe_landing.xml"/>

  <BehaviorTree ID="Harvest">
    <Sequence name="mission">
      <Script code="harvested := 0; failed_attempts := 0; aborted := false; airborne := false"/>
      <ReactiveFallback name="guarded_or_land">
        <ReactiveSequence name="guarded" _skipIf="aborted">
          <KillSwitchReleased/>
          <BatteryAbove percent="25"/>
          <LocalizationHealthy grace="1.5" _skipIf="!airborne"/>
          <Sequence name="flight">
            <!-- pre-flight: the estimator must have converged before the motors spin -->
            <Timeout name="wait_for_localization" msec="10000">
              <RetryUntilSuccessful num_attempts="-1">
                <LocalizationHealthy name="localization_ready"/>
              </RetryUntilSuccessful>
            </Timeout>
            <ArmMotors/>
            <TakeOff altitude="1.0" _onSuccess="airborne := true"/>
            <Hover altitude="1.0" tolerance="0.05" stable_time="2.0"/>
            <SubTree ID="HarvestLoop" _autoremap="true"/>
            <Land/>
            <Disarm _onSuccess="airborne := false"/>
          </Sequence>
        </ReactiveSequence>
        <SubTree ID="SafeLanding" _autoremap="true"/>
      </ReactiveFallback>
    </Sequence>
  </BehaviorTree>

  <!-- The search of the rig: harvest what this view shows, then fly to the viewpoint that sees
       the most of the harvesting region not seen yet, until the region is covered (NextViewpoint
       fails, saying why, and the Inverter turns the end of the search into SUCCESS). The region is
       the rig's front face, face_x;y_min;y_max;z_min;z_max in the world frame (the paper's rig:
       2.20 m x 0.70 m from 0.80 m up, 1.8 m ahead of the take-off point). max_views="1" keeps the
       paper's single hover point. -->
  <BehaviorTree ID="HarvestLoop">
    <Inverter>
      <KeepRunningUntilFailure>
        <Sequence name="view">
          <SubTree ID="HarvestView" _autoremap="true"/>
          <NextViewpoint region="1.8;-1.1;1.1;0.8;1.5" standoff="1.8" altitude_min="0.9" altitude_max="1.3"
                         coverage_goal="0.95" max_views="8" viewpoint="{observation_pose}"/>
          <ReturnToHover name="fly_to_viewpoint"/>
        </Sequence>
      </KeepRunningUntilFailure>
    </Inverter>
  </BehaviorTree>

  <!-- Detect and pick until SelectTarget finds no apple left in reach of this view:
       KeepRunningUntilFailure loops on success, and the Inverter turns "no target left" into
       this subtree's SUCCESS. -->
  <BehaviorTree ID="HarvestView">
    <Inverter>
      <KeepRunningUntilFailure>
        <Sequence name="next_fruit">
          <DetectFruit min_confidence="0.5" count="{apples_left}"/>
          <SelectTarget policy="nearest" target="{target}"/>
          <SubTree ID="PickFruit" name="pick" target="{target}" _autoremap="true"/>
        </Sequence>
      </KeepRunningUntilFailure>
    </Inverter>
  </BehaviorTree>
</root>
