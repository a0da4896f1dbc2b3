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

"""Faults and bad messages at the node level: the physics stays up and keeps its word."""
import math

from conftest import spin_for, spin_until, wait_matched
import yaml


def test_diverging_state_publishes_fault_stays_up_and_resets(nodes, probe, tmp_path):
    from rescue_msgs.msg import SimStatus
    from rescue_sim.nodes.common import QOS
    from std_srvs.srv import SetBool, Trigger
    bad = tmp_path / 'diverge.yaml'
    bad.write_text(yaml.safe_dump({'integrator': 'verlet', 'step': 0.01,
                                   'sea': {'spectrum': 'calm'}}))
    status = []
    sub = probe.create_subscription(SimStatus, '/sim/status', status.append, QOS['reliable'])
    # The state diverges at the first step and the fault is published once: start paused,
    # and let it step only once the probe is matched (as wait_matched does for publishers).
    phys = nodes.start('physics', scenario=str(bad), real_time_factor=4.0, autostart=False)
    assert spin_until(probe, lambda: sub.get_publisher_count() > 0, 60.0), nodes.log('physics')
    pause = probe.create_client(SetBool, '/physics/pause')
    assert pause.wait_for_service(timeout_sec=10.0)
    fut = pause.call_async(SetBool.Request(data=False))
    assert spin_until(probe, fut.done, 10.0) and fut.result().success
    assert spin_until(probe, lambda: any(s.phase == 'fault' for s in status), 60.0), \
        nodes.log('physics')
    fault = next(s for s in status if s.phase == 'fault')
    assert 'diverged' in fault.message or 'non-finite' in fault.message
    n = len(status)
    spin_for(probe, 1.0)
    assert len(status) == n                  # stepping stopped: nothing new is published
    assert phys.poll() is None               # ... and the node is still up
    cli = probe.create_client(Trigger, '/physics/reset')
    assert cli.wait_for_service(timeout_sec=10.0)
    fut = cli.call_async(Trigger.Request())
    assert spin_until(probe, fut.done, 10.0)
    assert fut.result().success
    assert spin_until(probe, lambda: status[-1].phase == 'hanging', 10.0)
    for s in status:
        assert all(math.isfinite(v) for v in (s.sim_time, s.height_above_water, s.buoyancy))


def test_bad_winch_commands_are_refused_and_the_sim_keeps_stepping(nodes, probe):
    from geometry_msgs.msg import PoseStamped
    from rclpy.qos import qos_profile_sensor_data
    from rescue_msgs.msg import WinchCommand
    from rescue_sim.nodes.common import QOS
    poses = []
    probe.create_subscription(PoseStamped, '/boat/pose', poses.append, qos_profile_sensor_data)
    pub = probe.create_publisher(WinchCommand, '/winch/command', QOS['reliable'])
    nodes.start('physics', winch_mode='manual', real_time_factor=2.0)
    assert spin_until(probe, lambda: len(poses) > 10, 60.0)
    assert wait_matched(probe, pub)
    for mode, speed in [(1, math.nan), (1, math.inf), (1, -1.0), (2, 50.0), (9, 0.5)]:
        pub.publish(WinchCommand(mode=mode, speed=speed))
        spin_for(probe, 0.2)
    n = len(poses)
    spin_for(probe, 2.0)
    assert len(poses) > n + 50               # still stepping at 2x real time (100 msg/s)
    log = nodes.log('physics')
    assert 'speed: must be a finite number' in log
    assert 'speed: must be >= 0' in log
    assert 'exceeds winch.max_speed' in log
    assert 'mode: unknown mode 9' in log
    for p in poses:
        assert all(math.isfinite(v) for v in (p.pose.position.x, p.pose.position.y,
                                              p.pose.position.z))
    z = [p.pose.position.z for p in poses]
    assert max(z) - min(z) < 1.5             # nothing was lowered or hoisted


def test_params_file_and_out_of_range_parameter_updates(nodes, probe, tmp_path):
    from rcl_interfaces.msg import Parameter, ParameterType, ParameterValue
    from rcl_interfaces.srv import SetParameters
    from rescue_msgs.msg import SimStatus
    from rescue_sim.nodes.common import QOS
    params = tmp_path / 'physics.yaml'
    params.write_text(yaml.safe_dump({'physics': {'ros__parameters': {
        'rate': 20.0, 'real_time_factor': 3.0, 'winch_mode': 'hold'}}}))
    status = []
    probe.create_subscription(SimStatus, '/sim/status', status.append, QOS['reliable'])
    nodes.start('physics', params_file=str(params))
    assert spin_until(probe, lambda: len(status) > 5, 60.0), nodes.log('physics')
    stamps = [s.sim_time for s in status[-5:]]
    assert all(abs(b - a - 0.05) < 1e-9 for a, b in zip(stamps, stamps[1:]))   # 20 Hz
    cli = probe.create_client(SetParameters, '/physics/set_parameters')
    assert cli.wait_for_service(timeout_sec=10.0)

    def set_param(name, value):
        req = SetParameters.Request(parameters=[Parameter(name=name, value=ParameterValue(
            type=ParameterType.PARAMETER_DOUBLE, double_value=value))])
        fut = cli.call_async(req)
        assert spin_until(probe, fut.done, 10.0)
        return fut.result().results[0]
    res = set_param('rate', 5000.0)
    assert not res.successful and 'rate' in res.reason
    res = set_param('real_time_factor', -1.0)
    assert not res.successful and 'real_time_factor' in res.reason
    n = len(status)
    spin_for(probe, 1.0)
    assert len(status) > n                   # still stepping after the refusals
    res = set_param('rate', 50.0)
    assert res.successful


def test_physics_restart_under_running_recorder_and_winch(nodes, probe, tmp_path):
    from diagnostic_msgs.msg import DiagnosticArray
    from rescue_msgs.msg import SimStatus, WinchCommand
    from rescue_sim.messages.bag import read_messages
    from rescue_sim.nodes.common import QOS
    out = tmp_path / 'restart'
    rec = nodes.start('recorder', output=str(out))
    nodes.start('winch')
    status, diags = [], []
    probe.create_subscription(SimStatus, '/sim/status', status.append, QOS['reliable'])
    probe.create_subscription(DiagnosticArray, '/diagnostics', diags.append, 10)
    op = probe.create_publisher(WinchCommand, '/winch/operator', QOS['reliable'])
    phys = nodes.start('physics', winch_mode='manual', real_time_factor=2.0)
    assert spin_until(probe, lambda: len(status) > 20, 60.0)

    def recorded_status() -> int:
        # The recorder's own count (its /diagnostics): it has matched the physics node.
        for m in reversed(diags):
            for st in m.status:
                if st.name == 'rescue_sim recorder':
                    return int({kv.key: kv.value for kv in st.values}.get(
                        'written /sim/status', 0))
        return 0
    assert spin_until(probe, lambda: recorded_status() > 25, 60.0), nodes.log('recorder')
    assert wait_matched(probe, op)
    op.publish(WinchCommand(mode=WinchCommand.LOWER, speed=0.5))
    # Lowering at 0.5 m/s takes the boat to the water about 11 s after the command.
    assert spin_until(probe, lambda: status[-1].phase == 'lowering'
                      and status[-1].sim_time > 5.0, 30.0), nodes.log('winch')
    # (under load the recorder lags the probe: let it catch up before the node goes)
    seen = len(status)
    assert spin_until(probe, lambda: recorded_status() >= seen, 30.0), nodes.log('recorder')
    assert nodes.stop(phys) == 0
    n_before = len(status)
    spin_for(probe, 1.0)
    first_run = recorded_status()
    nodes.start('physics', winch_mode='manual', real_time_factor=2.0)
    # The new physics starts at t = 0 and gets the winch's repeated setpoint: it lowers again.
    assert spin_until(probe, lambda: len(status) > n_before + 20
                      and status[-1].phase == 'lowering', 60.0), nodes.log('physics')
    assert min(s.sim_time for s in status[n_before:]) < status[n_before - 1].sim_time
    # ... and the recorder has matched the new node too.
    assert spin_until(probe, lambda: recorded_status() > first_run + 25, 60.0), \
        nodes.log('recorder')
    assert nodes.stop(rec) == 0
    times = [m.sim_time for _, _, m in read_messages(out, ['/sim/status'])]
    # The recorder kept going across the restart: the bag holds both runs.
    restart = next(i for i in range(1, len(times)) if times[i] < times[i - 1])
    assert restart > 20 and len(times) - restart > 20
    assert times[restart - 1] > 5.0          # the first run was recorded up to its stop
