<?xml version="1.0"?>
<package format="2">
  <name>airet_ros</name>
  <version>0.1.0</version>
  <description>
    The airet_ros node: Airet's OWL knowledge base and reasoner served over ROS 1 (Reason,
    fault reports, knowledge reads and journalled writes), built by Airet's own CMake.
  </description>
  <maintainer email="airet@example.org">Airet</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>actionlib</depend>
  <depend>move_base_msgs</depend>
  <depend>airet_msgs</depend>
</package>
