<!-- The built-in simulator as a robot: cmd_vel in; front/image_raw, back/image_raw, scan,
     odom and tf out. Cameras as the bundle was trained, under its navigation light, when `bundle` is given; `record`: a bag
     path to record the sensors and cmd_vel into (for `o4a import rosbag`). -->
<launch>
  <arg name="map" default="apartment"/>
  <arg name="bundle" default=""/>
  <arg name="start_x" default="1.0"/>
  <arg name="start_y" default="1.0"/>
  <arg name="start_theta" default="0.0"/>
  <arg name="sensor_rate" default="20.0"/>
  <arg name="control_rate" default="100.0"/>
  <arg name="record" default=""/>
  <node pkg="o4a_ros" type="o4a_sim_node" name="o4a_sim_node" output="screen" required="true">
    <param name="map" value="$(arg map)"/>
    <param name="bundle" value="$(arg bundle)"/>
    <param name="start_x" value="$(arg start_x)"/>
    <param name="start_y" value="$(arg start_y)"/>
    <param name="start_theta" value="$(arg start_theta)"/>
    <param name="sensor_rate" value="$(arg sensor_rate)"/>
    <param name="control_rate" value="$(arg control_rate)"/>
    <param name="record" value="$(arg record)"/>
  </node>
</launch>
