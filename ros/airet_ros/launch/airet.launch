<launch>
  <!-- Airet's reasoner, fault reports and knowledge updates over ROS (docs/ros.md).
       roslaunch airet_ros airet.launch [world:=airlab] [journal:=FILE|none]
       AIRET_DATA_DIR (set by build/ros/setup.bash) is where ontology/ and worlds/ are. -->
  <arg name="data" default="$(optenv AIRET_DATA_DIR .)"/>
  <arg name="world" default="airlab"/>
  <arg name="journal" default="$(arg data)/worlds/$(arg world)/airet-updates.journal"/>
  <node pkg="airet_ros" type="airet_ros" name="airet" output="screen" required="true"
        args="--kb $(arg data)/ontology --kb $(arg data)/worlds/$(arg world)">
    <!-- The defaults, written out: change them here or with rosparam before the node starts. -->
    <param name="journal" value="$(arg journal)"/>
    <param name="infeasible_prior" type="double" value="1.0e-16"/>
    <param name="idle_prior" type="double" value="1.0"/>
    <param name="default_failed_prior" type="double" value="0.03"/>
    <param name="learning" value="false"/>
    <param name="learning_strength" type="double" value="20.0"/>
    <param name="fault_topic" value="faults"/>
    <param name="repair_topic" value="repairs"/>
    <param name="decision_topic" value="decisions"/>
    <param name="knowledge_topic" value="knowledge_changes"/>
    <param name="queue_size" value="10"/>
    <param name="tick_period_s" type="double" value="0.5"/>
    <param name="reason_queue" value="inline"/>
    <param name="time_slice_us" type="double" value="100.0"/>
  </node>
</launch>
