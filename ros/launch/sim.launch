<launch>
  <!-- dronebee_sim alone: the embedded simulator on ROS topics, publishing /clock. It waits for a
       dronebee_mission (mission.launch) to connect, then runs with it: free-running by default
       (steps at `rate` simulated seconds per wall second whatever the mission does, holding its
       last command, as a vehicle would), or in lockstep (lockstep:=true, and the mission too). -->
  <arg name="config" default="configs/missions/harvest_sim.yaml"/>
  <arg name="seed" default="1"/>
  <arg name="apples" default="-1"/>         <!-- -1: the world file's count -->
  <arg name="lockstep" default="false"/>    <!-- true: one period per mission answer -->
  <arg name="rate" default="1.0"/>          <!-- free-running: sim s per wall s, 0 = as fast as it can -->
  <arg name="step_timeout" default="10.0"/> <!-- lockstep: wall s to wait for the mission's answer -->
  <param name="/use_sim_time" value="true"/>
  <node pkg="dronebee_ros" type="dronebee_sim" name="dronebee_sim" output="screen" required="true">
    <param name="config" value="$(arg config)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="apples" value="$(arg apples)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="step_timeout" value="$(arg step_timeout)"/>
  </node>
</launch>
