<launch>
  <!-- The simulated harvest over ROS: dronebee_sim + dronebee_mission on /clock, in lockstep (the
       default: the same run as `dronebee run`) or free-running (lockstep:=false: the mission on
       ROS time as on the drone, the simulator at `rate` x real time).
       roslaunch dronebee_ros harvest.launch [seed:=1] [apples:=1] [bag:=/tmp/mission.bag]
                                             [lockstep:=false [rate:=1.0]]
       Both nodes are required: when the mission ends (report on /dronebee/mission_report), the
       launch ends. -->
  <arg name="config" default="configs/missions/harvest_sim.yaml"/>
  <arg name="seed" default="1"/>
  <arg name="apples" default="-1"/>
  <arg name="tree" default=""/>
  <arg name="bag" default=""/>
  <arg name="lockstep" default="true"/>
  <arg name="rate" default="1.0"/>
  <arg name="step_timeout" default="10.0"/>
  <include file="$(dirname)/sim.launch">
    <arg name="config" value="$(arg config)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="apples" value="$(arg apples)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="rate" value="$(arg rate)"/>
    <arg name="step_timeout" value="$(arg step_timeout)"/>
  </include>
  <include file="$(dirname)/mission.launch">
    <arg name="config" value="$(arg config)"/>
    <arg name="tree" value="$(arg tree)"/>
    <arg name="bag" value="$(arg bag)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="use_sim_time" value="true"/>
    <arg name="step_timeout" value="$(arg step_timeout)"/>
  </include>
</launch>
