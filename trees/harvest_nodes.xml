<?xml version="1.0"?>
<!-- Models of the harvesting leaves (ports, types, units), so that Groot2 and
     `dronebee tree validate` know them. The implementations live in actions/ and conditions/. -->
<root BTCPP_format="4">
  <TreeNodesModel>
    <Action ID="ArmMotors" description="arm the motors on the ground"/>
    <Action ID="TakeOff" description="climb to an altitude above the take-off point">
      <input_port name="altitude" type="double" default="1.0">target altitude [m]</input_port>
    </Action>
    <Action ID="Hover" description="hold position until stable">
      <input_port name="altitude" type="double" default="1.0">hover altitude [m]</input_port>
      <input_port name="tolerance" type="double" default="0.05">position tolerance [m]</input_port>
      <input_port name="stable_time" type="double" default="2.0">time within tolerance [s]</input_port>
    </Action>
    <Action ID="DetectFruit" description="run the fruit detector and update the instance map">
      <input_port name="min_confidence" type="double" default="0.5">detector score threshold</input_port>
      <output_port name="count" type="int">apples in the map that are not harvested yet</output_port>
    </Action>
    <Action ID="SelectTarget" description="choose the next apple from the instance map; FAILURE if none">
      <input_port name="policy" type="std::string" default="nearest">nearest | lowest | left_to_right</input_port>
      <output_port name="target" type="int">instance id of the chosen apple</output_port>
    </Action>
    <Action ID="OpenGripper" description="open the jaw fully (confirmed by stroke feedback)"/>
    <Action ID="VisualServo" description="approach the target: velocity in x, position in y and z">
      <input_port name="target" type="int">instance id of the apple</input_port>
      <input_port name="standoff" type="double" default="0.0">stop this far before the apple [m]</input_port>
      <input_port name="approach_speed" type="double" default="0.15">forward speed [m/s]</input_port>
      <input_port name="tolerance" type="double" default="0.02">lateral/vertical tolerance [m]</input_port>
    </Action>
    <Action ID="Grasp" description="close the jaw and confirm the grip by stroke"/>
    <Action ID="Retreat" description="pull back to detach the apple">
      <input_port name="distance" type="double" default="0.30">backward distance [m]</input_port>
    </Action>
    <Action ID="Deliver" description="fly to the delivery spot">
      <input_port name="spot" type="std::vector&lt;double&gt;" default="-0.5;-1.0;1.0">x;y;z [m], world</input_port>
    </Action>
    <Action ID="Release" description="open the jaw and let the apple go"/>
    <Action ID="ReturnToHover" description="go back to the observation pose">
      <input_port name="altitude" type="double" default="1.0">hover altitude [m]</input_port>
    </Action>
    <Action ID="Land" description="descend and touch down"/>
    <Action ID="Disarm" description="stop the motors on the ground"/>
    <Action ID="MarkTarget" description="record the outcome of an attempt in the instance map">
      <input_port name="target" type="int">instance id</input_port>
      <input_port name="state" type="std::string">failed | delivered</input_port>
    </Action>
    <Condition ID="IsGrasped" description="the jaw holds an apple (stroke stopped short)"/>
    <Condition ID="BatteryAbove" description="battery state of charge above a threshold">
      <input_port name="percent" type="double" default="25">threshold [%]</input_port>
    </Condition>
    <Condition ID="KillSwitchReleased" description="the ground station's kill switch is not pressed"/>
    <Condition ID="LocalizationHealthy" description="the estimator is converged and its pose is fresh"/>
  </TreeNodesModel>
</root>
