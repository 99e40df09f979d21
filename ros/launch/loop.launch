<!-- The whole loop on one machine: the simulator as a robot and the navigator driving it. -->
<launch>
  <arg name="map" default="apartment"/>
  <arg name="bundle"/>
  <arg name="dataset" default=""/>
  <arg name="start_x" default="1.0"/>
  <arg name="start_y" default="1.0"/>
  <arg name="start_theta" default="0.0"/>
  <arg name="linear_speed" default="0.5"/>
  <arg name="angular_speed" default="1.0"/>
  <arg name="settle_time" default="0.15"/>
  <arg name="sensor_timeout" default="1.0"/>
  <arg name="latency_log" default=""/>
  <include file="$(dirname)/sim.launch">
    <arg name="map" value="$(arg map)"/>
    <arg name="bundle" value="$(arg bundle)"/>
    <arg name="start_x" value="$(arg start_x)"/>
    <arg name="start_y" value="$(arg start_y)"/>
    <arg name="start_theta" value="$(arg start_theta)"/>
  </include>
  <include file="$(dirname)/navigator.launch">
    <arg name="bundle" value="$(arg bundle)"/>
    <arg name="dataset" value="$(arg dataset)"/>
    <arg name="linear_speed" value="$(arg linear_speed)"/>
    <arg name="angular_speed" value="$(arg angular_speed)"/>
    <arg name="settle_time" value="$(arg settle_time)"/>
    <arg name="sensor_timeout" value="$(arg sensor_timeout)"/>
    <arg name="latency_log" value="$(arg latency_log)"/>
  </include>
</launch>
