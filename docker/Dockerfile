# rescue_sim on the official ROS 2 Kilted image (untested here: no container engine runs on
# the development machines). Build from the repository root:
#   docker build -f docker/Dockerfile -t rescue_sim .
FROM ros:kilted
RUN apt-get update && apt-get install -y --no-install-recommends \
      python3-numpy python3-scipy python3-yaml python3-pip ros-kilted-tf2-msgs \
      ros-kilted-visualization-msgs ros-kilted-std-srvs \
    && rm -rf /var/lib/apt/lists/*
RUN pip3 install --break-system-packages rosbags numba aiohttp
WORKDIR /ws
COPY src/rescue_msgs src/rescue_msgs
COPY src/rescue_sim src/rescue_sim
RUN . /opt/ros/kilted/setup.sh && colcon build --packages-select rescue_msgs rescue_sim
ENV ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
CMD ["bash", "-c", ". /ws/install/setup.bash && ros2 run rescue_sim physics"]
