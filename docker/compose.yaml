# wave, physics and winch as separate services sharing the host's loopback DDS
# (network_mode: host keeps discovery on LOCALHOST). Untested here.
x-node: &node
  image: rescue_sim
  build: {context: .., dockerfile: docker/Dockerfile}
  network_mode: host
  ipc: host
  environment:
    ROS_AUTOMATIC_DISCOVERY_RANGE: LOCALHOST
    ROS_DOMAIN_ID: "42"
services:
  wave:
    <<: *node
    command: ["bash", "-c", ". /ws/install/setup.bash && ros2 run rescue_sim wave --ros-args -p use_sim_time:=true"]
  physics:
    <<: *node
    command: ["bash", "-c", ". /ws/install/setup.bash && ros2 run rescue_sim physics --ros-args -p winch_mode:=manual"]
  winch:
    <<: *node
    command: ["bash", "-c", ". /ws/install/setup.bash && ros2 run rescue_sim winch --ros-args -p use_sim_time:=true"]
  station:
    <<: *node
    command: ["bash", "-c", ". /ws/install/setup.bash && ros2 run rescue_sim station"]
