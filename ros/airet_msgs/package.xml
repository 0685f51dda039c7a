<?xml version="1.0"?>
<package format="2">
  <name>airet_msgs</name>
  <version>0.1.0</version>
  <description>
    Airet's ROS interfaces: the reasoner as a service (Reason), fault and repair reports,
    knowledge reads and journalled writes, decisions and knowledge changes as topics, and
    missions (behaviour trees run by the Airet agent) as an action.
  </description>
  <maintainer email="airet@example.org">Airet</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>actionlib_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
