<launch>
  <!-- dronebee_mission alone: the onboard mission core (EKF, perception, fruit map, controller,
       gripper judge, safety, tree) on ROS topics. By default free-running on ROS time, as on the
       drone (wall time unless use_sim_time:=true). With sim.launch: use_sim_time:=true, and
       lockstep:=true on both for the deterministic simulated mission. -->
  <arg name="config" default="configs/missions/harvest_sim.yaml"/>
  <arg name="tree" default=""/>              <!-- a tree file instead of the config's -->
  <arg name="bag" default=""/>               <!-- also write the recorder's bag here -->
  <arg name="lockstep" default="false"/>     <!-- true: one period per SimStep of dronebee_sim -->
  <arg name="use_sim_time" default="false"/> <!-- true: ROS time is the simulator's /clock -->
  <arg name="step_timeout" default="10.0"/>
  <param name="/use_sim_time" value="true" if="$(arg use_sim_time)"/>
  <node pkg="dronebee_ros" type="dronebee_mission" name="dronebee_mission" output="screen" required="true">
    <param name="config" value="$(arg config)"/>
    <param name="tree" value="$(arg tree)"/>
    <param name="bag" value="$(arg bag)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="step_timeout" value="$(arg step_timeout)"/>
  </node>
</launch>
