# Copyright 2026 rescue_sim developers
#
# Licensed under the Apache License, Version 2.0 (the "License");
# you may not use this file except in compliance with the License.
# You may obtain a copy of the License at
#
#     http://www.apache.org/licenses/LICENSE-2.0
#
# Unless required by applicable law or agreed to in writing, software
# distributed under the License is distributed on an "AS IS" BASIS,
# WITHOUT WARRANTIES OR CONDITIONS OF ANY KIND, either express or implied.
# See the License for the specific language governing permissions and
# limitations under the License.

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
