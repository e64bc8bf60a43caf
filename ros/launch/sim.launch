<launch>
  <!-- dronebee_sim alone: the embedded simulator on ROS topics, publishing /clock. It waits for a
       dronebee_mission (mission.launch) and then runs in lockstep with it. -->
  <arg name="config" default="configs/missions/harvest_sim.yaml"/>
  <arg name="seed" default="1"/>
  <arg name="apples" default="-1"/>         <!-- -1: the world file's count -->
  <arg name="step_timeout" default="10.0"/> <!-- wall s to wait for the mission's answer -->
  <param name="/use_sim_time" value="true"/>
  <node pkg="dronebee_ros" type="dronebee_sim" name="dronebee_sim" output="screen" required="true">
    <param name="config" value="$(arg config)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="apples" value="$(arg apples)"/>
    <param name="step_timeout" value="$(arg step_timeout)"/>
  </node>
</launch>
