<?xml version="1.0"?>
<!-- Models of the harvesting leaves (ports, types, units), written as BT.CPP 4.10 writes
     them (descriptions under <MetadataFields>, type names as BT.CPP prints them), so that Groot2 and
     `dronebee tree validate` know them. The implementations live in actions/ and conditions/
     (registered by runtime::registerHarvestNodes, runtime/harvest_leaves.hpp); tests/actions/test_registration.cpp checks
     that these models and the registered ones agree, and prints the registered ones when they
     do not. Every asynchronous action has a `timeout` [s] after which it fails, leaving the
     vehicle safe. -->
<root BTCPP_format="4">
    <TreeNodesModel>
        <Action ID="ArmMotors">
            <input_port name="timeout" type="double" default="5">give up (vehicle left safe) after this long [s]</input_port>
            <MetadataFields>
                <Metadata description="arm the motors on the ground"/>
            </MetadataFields>
        </Action>
        <Condition ID="BatteryAbove">
            <input_port name="percent" type="double" default="25">threshold [%] of state of charge</input_port>
            <MetadataFields>
                <Metadata description="battery state of charge above a threshold"/>
            </MetadataFields>
        </Condition>
        <Action ID="Deliver">
            <input_port name="spot" type="std::vector&lt;double, std::allocator&lt;double&gt; &gt;" default="-0.5;-1.0;1.0">x;y;z [m], world</input_port>
            <input_port name="radius" type="double" default="0">stop this far short of the spot, horizontally [m]</input_port>
            <input_port name="arrival_speed" type="double" default="0.1">arrived once slower than this [m/s]</input_port>
            <input_port name="tolerance" type="double" default="0.1">arrival position tolerance [m]</input_port>
            <input_port name="timeout" type="double" default="30">give up (vehicle left safe) after this long [s]</input_port>
            <MetadataFields>
                <Metadata description="fly to the delivery spot"/>
            </MetadataFields>
        </Action>
        <Action ID="DetectFruit">
            <input_port name="min_confidence" type="double" default="0.5">detector score threshold [0..1]</input_port>
            <input_port name="observe_time" type="double" default="1">time to observe before counting [s]</input_port>
            <input_port name="min_frames" type="int" default="5">RGB-D frames to process before counting</input_port>
            <output_port name="count" type="int">confirmed apples in the map that are not harvested yet</output_port>
            <input_port name="timeout" type="double" default="5">give up (vehicle left safe) after this long [s]</input_port>
            <MetadataFields>
                <Metadata description="run the fruit detector into the instance map; count the apples not harvested yet"/>
            </MetadataFields>
        </Action>
        <Action ID="Disarm">
            <input_port name="timeout" type="double" default="3">give up (vehicle left safe) after this long [s]</input_port>
            <MetadataFields>
                <Metadata description="stop the motors on the ground"/>
            </MetadataFields>
        </Action>
        <Action ID="Grasp">
            <input_port name="timeout" type="double" default="5">give up (vehicle left safe) after this long [s]</input_port>
            <MetadataFields>
                <Metadata description="close the jaw and confirm the grip by stroke"/>
            </MetadataFields>
        </Action>
        <Condition ID="HasTarget">
            <input_port name="target" type="int">instance id of the apple (from SelectTarget)</input_port>
            <MetadataFields>
                <Metadata description="a target is chosen and the instance map still has it"/>
            </MetadataFields>
        </Condition>
        <Action ID="HoldStandoff">
            <input_port name="target" type="int">instance id of the apple</input_port>
            <input_port name="standoff" type="double" default="0.2">keep the jaw centre this far before the apple centre [m]</input_port>
            <input_port name="below" type="double" default="0">keep the jaw centre this far below the apple centre, e.g. so that the camera sees the apple past the jaw [m]</input_port>
            <input_port name="lead" type="double" default="0">also extrapolate the apple this far ahead at its estimated velocity, for the lag of its estimate [s]</input_port>
            <input_port name="duration" type="double" default="30">hold this long, then succeed [s]</input_port>
            <input_port name="max_lost" type="double" default="1">fail when the apple has not been seen for this long [s]</input_port>
            <output_port name="tracked" type="int">instance id followed last (another when the map split the apple off)</output_port>
            <input_port name="timeout" type="double" default="120">give up (vehicle left safe) after this long [s]</input_port>
            <MetadataFields>
                <Metadata description="keep the jaw a standoff before a moving tracked apple for a while: position in x, y, z with the apple&apos;s velocity fed forward"/>
            </MetadataFields>
        </Action>
        <Action ID="Hover">
            <input_port name="altitude" type="double" default="1">hover altitude, world z [m]</input_port>
            <input_port name="tolerance" type="double" default="0.05">position tolerance [m]</input_port>
            <input_port name="stable_time" type="double" default="2">time within tolerance [s]</input_port>
            <output_port name="observation" type="std::vector&lt;double, std::allocator&lt;double&gt; &gt;" default="{observation_pose}">where it settled: x;y;z [m] world; yaw [rad]</output_port>
            <input_port name="timeout" type="double" default="20">give up (vehicle left safe) after this long [s]</input_port>
            <MetadataFields>
                <Metadata description="hold position at an altitude until stable"/>
            </MetadataFields>
        </Action>
        <Condition ID="IsGrasped">
            <MetadataFields>
                <Metadata description="the jaw holds an apple (stroke stopped short)"/>
            </MetadataFields>
        </Condition>
        <Condition ID="IsHoverStable">
            <input_port name="tolerance" type="double" default="0.05">position tolerance [m]</input_port>
            <input_port name="stable_time" type="double" default="1">time within tolerance [s]</input_port>
            <MetadataFields>
                <Metadata description="the vehicle holds its setpoint within tolerance for the stable time"/>
            </MetadataFields>
        </Condition>
        <Condition ID="KillSwitchReleased">
            <MetadataFields>
                <Metadata description="the ground station&apos;s kill switch is not pressed"/>
            </MetadataFields>
        </Condition>
        <Action ID="Land">
            <input_port name="timeout" type="double" default="30">give up (vehicle left safe) after this long [s]</input_port>
            <MetadataFields>
                <Metadata description="descend and touch down (a halt keeps descending)"/>
            </MetadataFields>
        </Action>
        <Condition ID="LocalizationHealthy">
            <input_port name="max_sigma" type="double" default="0.5">largest accepted position standard deviation [m]</input_port>
            <input_port name="grace" type="double" default="0">how long a loss is tolerated before FAILURE [s]</input_port>
            <MetadataFields>
                <Metadata description="the estimator is converged and its pose is fresh"/>
            </MetadataFields>
        </Condition>
        <Action ID="MarkTarget">
            <input_port name="target" type="int">instance id of the apple</input_port>
            <input_port name="state" type="std::string">seen | targeted | grasped | failed | delivered</input_port>
            <MetadataFields>
                <Metadata description="record the outcome of an attempt in the instance map"/>
            </MetadataFields>
        </Action>
        <Action ID="NextViewpoint">
            <input_port name="region" type="std::vector&lt;double, std::allocator&lt;double&gt; &gt;" default="1.8;-1.1;1.1;0.8;1.5">the rig's harvesting region: face_x;y_min;y_max;z_min;z_max [m] world</input_port>
            <input_port name="standoff" type="double" default="1.8">viewpoints this far in front of the face [m]</input_port>
            <input_port name="altitude_min" type="double" default="0.8">lowest viewpoint, world z [m]</input_port>
            <input_port name="altitude_max" type="double" default="1.4">highest viewpoint, world z [m]</input_port>
            <input_port name="coverage_goal" type="double" default="0.95">fraction of the region to see before the search ends</input_port>
            <input_port name="max_views" type="int" default="8">observation poses in all, this one included (1: one hover point)</input_port>
            <output_port name="viewpoint" type="std::vector&lt;double, std::allocator&lt;double&gt; &gt;" default="{observation_pose}">where to look from next: x;y;z [m] world; yaw [rad]</output_port>
            <MetadataFields>
                <Metadata description="look from here, then choose where to look at the rig from next"/>
            </MetadataFields>
        </Action>
        <Action ID="OpenGripper">
            <input_port name="timeout" type="double" default="5">give up (vehicle left safe) after this long [s]</input_port>
            <MetadataFields>
                <Metadata description="open the jaw fully (confirmed by stroke feedback)"/>
            </MetadataFields>
        </Action>
        <Action ID="PreshapeJaw">
            <input_port name="target" type="int">instance id of the apple to fit</input_port>
            <input_port name="margin" type="double" default="0.03">fingertip circle radius beyond the apple's [m]</input_port>
            <input_port name="min_distance" type="double" default="0.15">open fully instead when the jaw is this close to the apple [m]</input_port>
            <input_port name="timeout" type="double" default="5">give up (vehicle left safe) after this long [s]</input_port>
            <MetadataFields>
                <Metadata description="open the jaw to fit the target apple (radius + margin)"/>
            </MetadataFields>
        </Action>
        <Action ID="Release">
            <input_port name="opened_by" type="double" default="0">succeed once the stroke opened this much [m]; 0: when fully open</input_port>
            <input_port name="timeout" type="double" default="5">give up (vehicle left safe) after this long [s]</input_port>
            <MetadataFields>
                <Metadata description="open the jaw and let the apple go"/>
            </MetadataFields>
        </Action>
        <Action ID="Retreat">
            <input_port name="distance" type="double" default="0.3">backward distance along -body x [m]</input_port>
            <input_port name="stuck_time" type="double" default="2.5">time after which a pull that has not moved fails [s]; 0: never</input_port>
            <input_port name="stuck_distance" type="double" default="0.02">least airframe motion by stuck_time [m]</input_port>
            <input_port name="tolerance" type="double" default="0.05">arrival position tolerance [m]</input_port>
            <input_port name="timeout" type="double" default="10">give up (vehicle left safe) after this long [s]</input_port>
            <MetadataFields>
                <Metadata description="pull back along -body x to detach the apple"/>
            </MetadataFields>
        </Action>
        <Action ID="ReturnToHover">
            <input_port name="observation" type="std::vector&lt;double, std::allocator&lt;double&gt; &gt;" default="{observation_pose}">observation pose x;y;z [m] world; yaw [rad] (Hover, NextViewpoint write it)</input_port>
            <input_port name="tolerance" type="double" default="0.05">arrival position tolerance [m]</input_port>
            <input_port name="timeout" type="double" default="30">give up (vehicle left safe) after this long [s]</input_port>
            <MetadataFields>
                <Metadata description="go back to the observation pose (where Hover settled)"/>
            </MetadataFields>
        </Action>
        <Action ID="SelectTarget">
            <input_port name="policy" type="std::string" default="nearest">nearest | lowest_first | left_to_right</input_port>
            <input_port name="max_range" type="double" default="2.5">largest vehicle-to-apple distance [m]</input_port>
            <output_port name="target" type="int">instance id of the chosen apple</output_port>
            <input_port name="timeout" type="double" default="3">give up (vehicle left safe) after this long [s]</input_port>
            <MetadataFields>
                <Metadata description="choose the next apple from the instance map and mark it targeted; FAILURE if none"/>
            </MetadataFields>
        </Action>
        <Action ID="TakeOff">
            <input_port name="altitude" type="double" default="1">target altitude above the take-off point [m]</input_port>
            <input_port name="timeout" type="double" default="20">give up (vehicle left safe) after this long [s]</input_port>
            <MetadataFields>
                <Metadata description="climb to an altitude above the take-off point"/>
            </MetadataFields>
        </Action>
        <Condition ID="TargetReached">
            <input_port name="target" type="int">instance id of the apple</input_port>
            <input_port name="standoff" type="double" default="0">jaw this far before the apple centre [m]</input_port>
            <input_port name="tolerance" type="double" default="0.02">per-axis jaw position tolerance [m]</input_port>
            <MetadataFields>
                <Metadata description="the jaw is at the target apple, within tolerance"/>
            </MetadataFields>
        </Condition>
        <Action ID="VisualServo">
            <input_port name="target" type="int">instance id of the apple</input_port>
            <input_port name="standoff" type="double" default="0">stop the jaw this far before the apple centre [m]</input_port>
            <input_port name="approach_speed" type="double" default="0.15">largest forward (x) speed [m/s]</input_port>
            <input_port name="tolerance" type="double" default="0.02">per-axis jaw position tolerance [m]</input_port>
            <input_port name="stable_time" type="double" default="0.3">time the jaw stays within tolerance [s]</input_port>
            <input_port name="gain" type="double" default="1">x speed per metre of x error near the goal [1/s]</input_port>
            <input_port name="z_gain" type="double" default="0">climb rate per metre of z error [1/s], capped at approach_speed; 0: hold z with the position loop</input_port>
            <input_port name="finger_reach" type="double" default="0.04">how far the fingers reach past the jaw centre [m]</input_port>
            <input_port name="tip_clearance" type="double" default="-1">keep the fingertips this far short of the apple's far side [m]; &lt; 0: off</input_port>
            <input_port name="max_standoff" type="double" default="0.025">largest standoff tip_clearance may ask for [m]</input_port>
            <input_port name="approach_distance" type="double" default="-1">fly a straight line to this far short of the goal first, then servo [m]; &lt; 0: servo all the way</input_port>
            <input_port name="replan_distance" type="double" default="0.03">re-plan that line when the target estimate moves this far [m]</input_port>
            <input_port name="handover" type="double" default="0.04">servo once the airframe is this close to the line's end [m]</input_port>
            <input_port name="handover_speed" type="double" default="0.15">... and slower than this [m/s]</input_port>
            <input_port name="timeout" type="double" default="20">give up (vehicle left safe) after this long [s]</input_port>
            <MetadataFields>
                <Metadata description="bring the jaw to the target apple: velocity in x, position in y and z"/>
            </MetadataFields>
        </Action>
    </TreeNodesModel>
</root>
