# ROS tests (label ros): added below.
