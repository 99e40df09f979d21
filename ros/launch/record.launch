<!-- Recording training data: the simulator as a robot, driven by o4a_wander_node (random
     exploration with the laser) for `actions` actions, everything it sees and is told recorded
     into the bag `record`. Everything stops when the driver is done; the bag is then complete.
     Then `o4a import rosbag` turns the bag into a dataset (README, "Run it on a robot"). -->
<launch>
  <arg name="map" default="apartment"/>
  <arg name="record"/>
  <arg name="actions" default="200"/>
  <arg name="seed" default="0"/>
  <arg name="start_x" default="1.0"/>
  <arg name="start_y" default="1.0"/>
  <arg name="start_theta" default="0.0"/>
  <arg name="linear_speed" default="0.5"/>
  <arg name="angular_speed" default="1.0"/>
  <arg name="settle_time" default="0.15"/>
  <include file="$(dirname)/sim.launch">
    <arg name="map" value="$(arg map)"/>
    <arg name="record" value="$(arg record)"/>
    <arg name="start_x" value="$(arg start_x)"/>
    <arg name="start_y" value="$(arg start_y)"/>
    <arg name="start_theta" value="$(arg start_theta)"/>
  </include>
  <node pkg="o4a_ros" type="o4a_wander_node" name="o4a_wander_node" output="screen" required="true">
    <param name="actions" value="$(arg actions)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="linear_speed" value="$(arg linear_speed)"/>
    <param name="angular_speed" value="$(arg angular_speed)"/>
    <param name="settle_time" value="$(arg settle_time)"/>
  </node>
</launch>
