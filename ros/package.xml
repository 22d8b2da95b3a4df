<?xml version="1.0"?>
<package format="2">
  <name>veer</name>
  <version>0.1.0</version>
  <description>
    Real-time obstacle avoidance for robot manipulators: veer_node turns depth frames into convex obstacle hulls,
    checks the arm's path ahead and re-plans around obstacles; veer_sim_node is a simulated cell (camera, tf,
    joint states, arm) to close the loop against it.
  </description>
  <maintainer email="veer@localhost">veer</maintainer>
  <license>see the repository</license>

  <buildtool_depend>cmake</buildtool_depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>rosbag_storage</depend>
  <exec_depend>roslaunch</exec_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
