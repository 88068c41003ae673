<!-- pnlidar live: any pipeline as a ROS 1 node, and RViz showing what it found.
     ROS_PACKAGE_PATH must hold the pnlidar package: build/ros in a build tree, <prefix>/share
     installed. Example:
       roslaunch pnlidar pnlidar.launch model:=/data/model/models/classify/latest.json
       roslaunch pnlidar pnlidar.launch pipeline:=$(pwd)/my.yaml set:="[source.pose=tf]" rviz:=false -->
<launch>
  <arg name="pipeline" default="$(dirname)/live.yaml" doc="the pipeline file"/>
  <arg name="set" default="[]" doc="list of stage.param=value overrides, as pnlidar run --set"/>
  <arg name="model" default="" doc="a model file for the pipeline's classifier (from train_model.yaml)"/>
  <arg name="output" default="" doc="folder for models, samples and metrics; empty: none"/>
  <arg name="resume" default="true" doc="continue the run already in output"/>
  <arg name="topic" default="/velodyne_points" doc="the scans' topic, remapped onto sources.ros's"/>
  <arg name="rviz" default="true" doc="start RViz with pipelines/ros/pnlidar.rviz"/>

  <node name="pnlidar" pkg="pnlidar" type="pnlidar_ros" output="screen" required="true">
    <param name="pipeline" value="$(arg pipeline)"/>
    <rosparam param="set" subst_value="true">$(arg set)</rosparam>
    <param name="output" value="$(arg output)"/>
    <param name="resume" value="$(arg resume)"/>
    <param name="model" value="$(arg model)"/>
    <remap from="/velodyne_points" to="$(arg topic)"/>
  </node>

  <node if="$(arg rviz)" name="rviz" pkg="rviz" type="rviz" args="-d $(dirname)/pnlidar.rviz"/>
</launch>
