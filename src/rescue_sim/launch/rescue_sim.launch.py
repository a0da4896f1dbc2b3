"""ros2 launch rescue_sim rescue_sim.launch.py: physics, wave and winch (untested here).

The PyPI ROS 2 wheels have no ``launch`` packages; on a full ROS 2 install this starts the
same three nodes as ``bringup --processes``.
"""
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument, SetEnvironmentVariable
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node


def generate_launch_description():
    scenario = LaunchConfiguration('scenario')
    args = [DeclareLaunchArgument('scenario', default_value='',
                                  description='scenario YAML (empty = installed default)')]
    params = [{'scenario': scenario}]
    return LaunchDescription(args + [
        SetEnvironmentVariable('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST'),
        Node(package='rescue_sim', executable='wave', parameters=params + [
            {'use_sim_time': True}]),
        Node(package='rescue_sim', executable='physics', parameters=params),
        Node(package='rescue_sim', executable='winch', parameters=params + [
            {'use_sim_time': True}]),
    ])
