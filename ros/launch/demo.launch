<!-- The default demo closed over ROS: veer_sim_node (the simulated cell) and veer_node (the controller).
     roslaunch veer demo.launch [width:=128 height:=106] [report:=/tmp/report.json] [rviz:=false]
     RViz (package rviz) starts with launch/demo.rviz when there is a display (DISPLAY set). -->
<launch>
  <arg name="scenario" default="" doc="scenario file; empty: the built-in demo" />
  <arg name="width" default="0" doc="camera pixels (0: the scenario's)" />
  <arg name="height" default="0" />
  <arg name="report" default="" doc="ground-truth report (JSON) of the run" />
  <arg name="bag" default="" doc="bag of the run, for veer replay-bag" />
  <arg name="duration" default="0" doc="simulated seconds (0: the scenario's)" />
  <arg name="rviz" default="$(eval optenv('DISPLAY', '') != '')"
       doc="start RViz with launch/demo.rviz; default: when there is a display" />

  <node pkg="veer" type="veer_node" name="veer_node" output="screen" required="true">
    <param name="scenario" value="$(eval arg('scenario') or 'builtin')" />
  </node>
  <node pkg="veer" type="veer_sim_node" name="veer_sim_node" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)" />
    <param name="width" value="$(arg width)" />
    <param name="height" value="$(arg height)" />
    <param name="report" value="$(arg report)" />
    <param name="bag" value="$(arg bag)" />
    <param name="duration" value="$(arg duration)" type="double" />
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find veer)/launch/demo.rviz" />
</launch>
