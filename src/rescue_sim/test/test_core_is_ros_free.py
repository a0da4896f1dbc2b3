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

"""The physics core must not import ROS: any script can step it."""
import ast
from pathlib import Path
import subprocess
import sys

MODEL = Path(__file__).resolve().parents[1] / 'rescue_sim' / 'model'


def test_no_ros_import_in_the_model_sources():
    for path in MODEL.glob('*.py'):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            names = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module:
                names = [node.module]
            for n in names:
                root = n.split('.')[0]
                assert root not in ('rclpy', 'rosbags', 'rosidl_runtime_py', 'std_msgs',
                                    'geometry_msgs'), f'{path.name} imports {n}'


def test_model_imports_without_rclpy_on_the_path():
    code = ('import sys; sys.modules["rclpy"] = None\n'
            'from rescue_sim.model import Simulation, scenario_from_dict\n'
            'Simulation(scenario_from_dict({})).advance()\n'
            'assert "rclpy" not in [m for m in sys.modules if sys.modules[m] is not None]\n')
    env_path = str(Path(__file__).resolve().parents[1])
    proc = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                          env={**__import__('os').environ, 'PYTHONPATH': env_path})
    assert proc.returncode == 0, proc.stderr
