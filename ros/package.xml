<?xml version="1.0"?>
<!-- Lets roslaunch find o4a's nodes: CMake copies this file next to the built executables,
     and ROS_PACKAGE_PATH names that build folder (README, "Run it on a robot"). -->
<package format="2">
  <name>o4a_ros</name>
  <version>0.1.0</version>
  <description>ROS 1 nodes of o4a: the O4A navigator and the built-in simulator as a robot.</description>
  <maintainer email="o4a@example.org">o4a</maintainer>
  <license>see the o4a repository</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>roscpp</depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>std_msgs</depend>
  <depend>tf2_ros</depend>
</package>
