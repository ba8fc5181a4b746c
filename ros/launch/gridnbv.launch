<!-- gridnbv on a ROS 1 robot (docs/ros.md). The robot provides: a sensor_msgs/PointCloud2 per RoSi
     rotation on cloud_topic (in the sensor frame), TF odom -> base_link -> sensor, and a move_base
     action server (or drives to the PoseStamped goals on /gridnbv/goal itself).
     roslaunch gridnbv.launch config:=my_robot.yaml
     With sim:=true the simulated lab (gridnbv_sim_node) stands in for the robot. -->
<launch>
  <arg name="config" default="" doc="a gridnbv YAML config (docs/config.md); empty: defaults"/>
  <arg name="cloud_topic" default="rosi/points"/>
  <arg name="scan_service" default="rosi/scan" doc="std_srvs/Trigger asked before each image; empty: none"/>
  <arg name="move_base_action" default="move_base" doc="empty: goals on /gridnbv/goal only"/>
  <arg name="out" default="" doc="a folder for map.yaml/pgm, trajectory.tum and model.ply at the end"/>
  <arg name="sim" default="false"/>
  <arg name="world" default="builtin:lab" doc="with sim:=true: the world to simulate"/>

  <node if="$(arg sim)" pkg="gridnbv" type="gridnbv_sim_node" name="gridnbv_sim" output="screen">
    <param name="world" value="$(arg world)"/>
    <param name="config" value="$(arg config)"/>
    <param name="cloud_topic" value="$(arg cloud_topic)"/>
    <param name="scan_service" value="$(arg scan_service)"/>
  </node>

  <node pkg="gridnbv" type="gridnbv_node" name="gridnbv" output="screen" required="true">
    <param name="config" value="$(arg config)"/>
    <param name="cloud_topic" value="$(arg cloud_topic)"/>
    <param name="scan_service" value="$(arg scan_service)"/>
    <param name="move_base_action" value="$(arg move_base_action)"/>
    <param name="map_frame" value="map"/>
    <param name="odom_frame" value="odom"/>
    <param name="base_frame" value="base_link"/>
    <param name="sensor_frame" value="sensor"/>
    <param name="out" value="$(arg out)"/>
  </node>
</launch>
