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

"""Interfaces and executables: every rescue_msgs type crosses a process boundary over DDS."""
import os
import subprocess
import sys
import textwrap

from conftest import executable, spin_until

PUBLISHER = textwrap.dedent('''
    import time, rclpy
    from rclpy.node import Node
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from rescue_msgs.msg import (ContactEvent, SeaState, SimStatus, SlingState, WaveComponent,
                                 WinchCommand)
    rclpy.init()
    n = Node('type_publisher')
    q = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
    msgs = {
        'contact': ContactEvent(contact_id=7, phase=ContactEvent.COMPRESSION, peak_force=1.5e6),
        'sling': SlingState(unstretched_length=3.25, tension=20800.0, hooked=True,
                            hook_state='locked'),
        'wave': WaveComponent(amplitude=1.0, omega=0.5, wavenumber=0.0255, phase=0.1,
                              direction=-1.5707963267948966),
        'sea': SeaState(spectrum='regular', height=2.0, components=[
            WaveComponent(amplitude=1.0, omega=1.01, wavenumber=0.1047)]),
        'winch': WinchCommand(mode=WinchCommand.LOWER, speed=0.55),
        'status': SimStatus(phase='lowering', sim_time=12.5, steps=99),
    }
    pubs = {k: n.create_publisher(type(m), '/types/' + k, q) for k, m in msgs.items()}
    end = time.time() + 20
    while time.time() < end:
        for k, m in msgs.items():
            pubs[k].publish(m)
        time.sleep(0.05)
''')


def test_ros2_run_resolves_every_executable():
    for name in ('physics', 'wave', 'winch', 'bringup', 'recorder', 'rescue-sim'):
        path = executable(name)
        assert os.access(path, os.X_OK), path
        assert path.endswith(os.path.join('lib', 'rescue_sim', name))


def test_every_message_type_crosses_processes(probe):
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from rescue_msgs.msg import (ContactEvent, SeaState, SimStatus, SlingState, WaveComponent,
                                 WinchCommand)
    types = {'contact': ContactEvent, 'sling': SlingState, 'wave': WaveComponent,
             'sea': SeaState, 'winch': WinchCommand, 'status': SimStatus}
    got = {}
    q = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
    for key, cls in types.items():
        probe.create_subscription(cls, '/types/' + key,
                                  lambda m, k=key: got.setdefault(k, m), q)
    proc = subprocess.Popen([sys.executable, '-c', PUBLISHER], env=dict(os.environ))
    try:
        assert spin_until(probe, lambda: len(got) == len(types), 20.0), sorted(got)
    finally:
        proc.terminate()
        proc.wait(timeout=10)
    assert got['contact'].contact_id == 7 and got['contact'].phase == 1
    assert got['sling'].tension == 20800.0 and got['sling'].hook_state == 'locked'
    assert got['wave'].direction == -1.5707963267948966
    assert got['sea'].components[0].omega == 1.01
    assert got['winch'].mode == WinchCommand.LOWER and got['winch'].speed == 0.55
    assert got['status'].phase == 'lowering' and got['status'].steps == 99
