<launch>
  <!-- Airet on a simulated ROS robot (docs/ros.md, "The simulated ROS robot"): airet_ros_sim
       serves the robot's actions and topics over the retail simulator, on simulated time
       (/clock, /use_sim_time), and airet_ros runs missions on it (~run_mission).
       roslaunch airet_ros sim.launch [world_file:=...] [robot:=Tiago1] [seed:=1] [rate:=10]
       then send a RunMission goal, e.g. with the case 4-B tree (docs/ros.md). -->
  <arg name="data" default="$(optenv AIRET_DATA_DIR .)"/>
  <arg name="world_file" default="$(arg data)/worlds/airlab/world-left-servomotor-fault.yaml"/>
  <arg name="robot" default="Tiago1"/>
  <arg name="seed" default="1"/>
  <arg name="rate" default="10.0"/>
  <arg name="journal" default="none"/>
  <param name="/use_sim_time" value="true"/>
  <node pkg="airet_ros" type="airet_ros_sim" name="sim" output="screen" required="true"
        args="--world $(arg world_file) --robot $(arg robot) --seed $(arg seed)">
    <param name="rate" type="double" value="$(arg rate)"/>
    <param name="step_s" type="double" value="0.1"/>
    <param name="start_paused" value="true"/>
  </node>
  <include file="$(find airet_ros)/launch/airet.launch">
    <arg name="data" value="$(arg data)"/>
    <arg name="journal" value="$(arg journal)"/>
  </include>
</launch>
