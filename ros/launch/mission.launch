<launch>
  <!-- dronebee_mission alone: the onboard mission core (EKF, perception, fruit map, controller,
       gripper judge, safety, tree) on ROS topics. With sim.launch: the simulated mission. -->
  <arg name="config" default="configs/missions/harvest_sim.yaml"/>
  <arg name="tree" default=""/>              <!-- a tree file instead of the config's -->
  <arg name="bag" default=""/>               <!-- also write the recorder's bag here -->
  <arg name="step_timeout" default="10.0"/>
  <param name="/use_sim_time" value="true"/>
  <node pkg="dronebee_ros" type="dronebee_mission" name="dronebee_mission" output="screen" required="true">
    <param name="config" value="$(arg config)"/>
    <param name="tree" value="$(arg tree)"/>
    <param name="bag" value="$(arg bag)"/>
    <param name="step_timeout" value="$(arg step_timeout)"/>
  </node>
</launch>
