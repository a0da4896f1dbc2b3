# Minimal stand-in for tf2_msgs (only TFMessage), built only when the environment has no
# tf2_msgs (the PyPI ROS 2 wheels lack it). Wire-compatible with Kilted's tf2_msgs/TFMessage.
cmake_minimum_required(VERSION 3.16)
project(tf2_msgs)
find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(geometry_msgs REQUIRED)
rosidl_generate_interfaces(${PROJECT_NAME} "msg/TFMessage.msg" DEPENDENCIES geometry_msgs)
ament_export_dependencies(rosidl_default_runtime)
ament_package()
