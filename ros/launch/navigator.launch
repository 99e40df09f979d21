<!-- The O4A navigator behind the navigate_to_image action: front/back images and a scan in,
     cmd_vel, reached and decision_image out. -->
<launch>
  <arg name="bundle"/>
  <arg name="environment" default=""/>
  <arg name="dataset" default=""/>
  <arg name="front_topic" default="front/image_raw"/>
  <arg name="back_topic" default="back/image_raw"/>
  <arg name="scan_topic" default="scan"/>
  <arg name="cmd_vel_topic" default="cmd_vel"/>
  <arg name="linear_speed" default="0.5"/>
  <arg name="angular_speed" default="1.0"/>
  <arg name="settle_time" default="0.15"/>
  <arg name="sensor_timeout" default="1.0"/>
  <arg name="max_steps" default="500"/>
  <arg name="latency_log" default=""/>
  <arg name="end_on_blocked" default="false"/>
  <node pkg="o4a_ros" type="o4a_navigator_node" name="o4a_navigator_node" output="screen" required="true">
    <param name="bundle" value="$(arg bundle)"/>
    <param name="environment" value="$(arg environment)"/>
    <param name="dataset" value="$(arg dataset)"/>
    <param name="front_topic" value="$(arg front_topic)"/>
    <param name="back_topic" value="$(arg back_topic)"/>
    <param name="scan_topic" value="$(arg scan_topic)"/>
    <param name="cmd_vel_topic" value="$(arg cmd_vel_topic)"/>
    <param name="linear_speed" value="$(arg linear_speed)"/>
    <param name="angular_speed" value="$(arg angular_speed)"/>
    <param name="settle_time" value="$(arg settle_time)"/>
    <param name="sensor_timeout" value="$(arg sensor_timeout)"/>
    <param name="max_steps" value="$(arg max_steps)"/>
    <param name="latency_log" value="$(arg latency_log)"/>
    <param name="end_on_blocked" value="$(arg end_on_blocked)"/>
  </node>
</launch>
