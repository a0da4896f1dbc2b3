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

"""The nodes as separate processes over DDS (loopback): rate, action, sea changes, contacts."""
import math

import numpy as np
import yaml

from conftest import CONFIG, spin_for, spin_until


def _roll(q) -> float:
    return math.atan2(2 * (q.w * q.x + q.y * q.z), 1 - 2 * (q.x * q.x + q.y * q.y))


def test_physics_rate_then_lower_boat_action_releases(nodes, probe):
    from geometry_msgs.msg import PoseStamped
    from rclpy.action import ActionClient
    from rclpy.qos import qos_profile_sensor_data
    from rescue_msgs.action import LowerBoat
    nodes.start('wave', use_sim_time=True)
    nodes.start('physics', winch_mode='manual', real_time_factor=1.0, rate=50.0)
    nodes.start('winch', use_sim_time=True)
    poses = []
    probe.create_subscription(PoseStamped, '/boat/pose', poses.append, qos_profile_sensor_data)
    assert spin_until(probe, lambda: len(poses) > 5, 60.0), nodes.log('physics')
    n0 = len(poses)
    spin_for(probe, 10.0)
    rate = (len(poses) - n0) / 10.0
    assert rate >= 0.95 * 50.0, f'{rate:.1f} Hz'
    stamps = [p.header.stamp.sec + 1e-9 * p.header.stamp.nanosec for p in poses]
    assert np.all(np.diff(stamps) > 0)
    z0 = poses[-1].pose.position.z

    client = ActionClient(probe, LowerBoat, '/lower_boat')
    assert client.wait_for_server(timeout_sec=20.0)
    feedback = []
    goal = client.send_goal_async(LowerBoat.Goal(speed=0.0, release_when_waterborne=True),
                                  feedback_callback=lambda f: feedback.append(f.feedback))
    assert spin_until(probe, goal.done, 10.0)
    handle = goal.result()
    assert handle.accepted
    res = handle.get_result_async()
    assert spin_until(probe, res.done, 60.0), nodes.log('winch')
    result = res.result().result
    assert result.success, result.message
    assert result.message == 'boat released'
    assert feedback and feedback[-1].phase in ('waterborne', 'released', 'lowering')
    assert min(f.height_above_water for f in feedback) < 0.5
    assert poses[-1].pose.position.z < z0 - 3.0          # it went down to the water


def test_lower_boat_rejects_an_over_limit_speed(nodes, probe):
    from rclpy.action import ActionClient
    from rescue_msgs.action import LowerBoat
    nodes.start('winch')
    client = ActionClient(probe, LowerBoat, '/lower_boat')
    assert client.wait_for_server(timeout_sec=20.0)
    goal = client.send_goal_async(LowerBoat.Goal(speed=9.0, release_when_waterborne=False))
    assert spin_until(probe, goal.done, 10.0)
    assert not goal.result().accepted
    assert spin_until(probe, lambda: 'exceeds winch.max_speed' in nodes.log('winch'), 15.0)


def test_set_sea_state_changes_the_ship_roll(nodes, probe):
    from geometry_msgs.msg import PoseStamped
    from rclpy.qos import qos_profile_sensor_data
    from rescue_msgs.msg import SeaState
    from rescue_msgs.srv import SetSeaState
    nodes.start('wave')
    nodes.start('physics', winch_mode='hold', real_time_factor=8.0)
    rolls = []
    probe.create_subscription(
        PoseStamped, '/ship/pose',
        lambda m: rolls.append((m.header.stamp.sec + 1e-9 * m.header.stamp.nanosec,
                                _roll(m.pose.orientation))), qos_profile_sensor_data)
    cli = probe.create_client(SetSeaState, 'set_sea_state')
    assert cli.wait_for_service(timeout_sec=20.0)
    assert spin_until(probe, lambda: rolls and rolls[-1][0] > 20.0, 60.0)
    before = max(abs(r) for t, r in rolls if t > 5.0)

    bad = SetSeaState.Request(sea=SeaState(spectrum='regular', height=50.0, period=14.5,
                                           sea_state_code=255, direction=-math.pi / 2))
    fut = cli.call_async(bad)
    assert spin_until(probe, fut.done, 10.0)
    assert not fut.result().accepted and 'sea.height' in fut.result().message

    t_change = rolls[-1][0]
    good = SetSeaState.Request(sea=SeaState(spectrum='regular', height=3.0, period=14.5,
                                            sea_state_code=255, direction=-math.pi / 2,
                                            ramp_time=2.0))
    fut = cli.call_async(good)
    assert spin_until(probe, fut.done, 10.0)
    assert fut.result().accepted, fut.result().message
    assert spin_until(probe, lambda: rolls[-1][0] > t_change + 60.0, 60.0)
    after = max(abs(r) for t, r in rolls if t > t_change + 30.0)
    # Resonant roll (T = 14.5 s is the roll period of GM 1.5 m) is far larger.
    assert after > 2.5 * before, (before, after)


def test_contact_events_close_to_the_side_in_sea_state_5(nodes, probe, tmp_path):
    from rescue_msgs.msg import ContactEvent

    from rescue_sim.nodes.common import QOS
    path = tmp_path / 'ss5.yaml'
    path.write_text(yaml.safe_dump({'seed': 3, 'sea': {'spectrum': 'jonswap', 'sea_state': 5},
                                    'initial': {'distance_boat_widths': 0.5}}))
    events = []
    probe.create_subscription(ContactEvent, '/contact', events.append, QOS['reliable'])
    nodes.start('physics', scenario=str(path), real_time_factor=4.0)
    assert spin_until(probe, lambda: any(e.phase == ContactEvent.SEPARATED for e in events),
                      90.0), nodes.log('physics')
    first = events[0]
    assert first.phase == ContactEvent.COMPRESSION and first.impact_velocity > 0
    assert first.header.frame_id == 'world'
    sep = [e for e in events if e.phase == ContactEvent.SEPARATED][0]
    assert sep.contact_id == first.contact_id and sep.peak_force > 0
    assert sep.normal_velocity < 0             # moving apart


def test_live_topics_match_the_headless_bag(nodes, probe, tmp_path):
    from geometry_msgs.msg import PoseStamped

    from rescue_sim.messages.bag import read_messages
    from rescue_sim.model import load_scenario
    from rescue_sim.nodes.common import QOS
    from rescue_sim.apps.runner import run_headless
    scenario = CONFIG / 'default.yaml'
    bag = tmp_path / 'headless'
    run_headless(load_scenario(scenario), bag=bag, duration=2.5)
    # The pose at t = 0 goes out before any subscriber can match; compare the next 100.
    ref = [m for topic, _, m in read_messages(bag, ['/boat/pose'])][1:101]
    live = []
    probe.create_subscription(PoseStamped, '/boat/pose', live.append, QOS['reliable_state'])
    from std_srvs.srv import SetBool
    nodes.start('physics', scenario=str(scenario), real_time_factor=10.0,
                state_qos='reliable', autostart=False)
    # Start stepping only once this probe is matched, so no pose goes out unheard.
    assert spin_until(probe, lambda: probe.count_publishers('/boat/pose') > 0, 60.0)
    spin_for(probe, 1.0)
    cli = probe.create_client(SetBool, '/physics/pause')
    assert cli.wait_for_service(timeout_sec=10.0)
    fut = cli.call_async(SetBool.Request(data=False))
    assert spin_until(probe, fut.done, 10.0) and fut.result().success
    def key(m):
        return m.header.stamp.sec, m.header.stamp.nanosec
    wanted = {key(m) for m in ref}
    assert spin_until(probe, lambda: wanted <= {key(m) for m in live}, 60.0), \
        nodes.log('physics')
    by_stamp = {key(m): m for m in live}
    worst = 0.0
    for m in ref:
        lp = by_stamp[key(m)].pose
        a = [lp.position.x, lp.position.y, lp.position.z, lp.orientation.x,
             lp.orientation.y, lp.orientation.z, lp.orientation.w]
        b = [m.pose.position.x, m.pose.position.y, m.pose.position.z, m.pose.orientation.x,
             m.pose.orientation.y, m.pose.orientation.z, m.pose.orientation.w]
        worst = max(worst, float(np.max(np.abs(np.subtract(a, b)))))
    assert worst <= 1e-9
    assert len(ref) == 100


def test_lower_boat_is_strict_and_answers_while_a_goal_runs(nodes, probe):
    import time

    from action_msgs.msg import GoalStatus
    from rclpy.action import ActionClient
    from rescue_msgs.action import LowerBoat
    nodes.start('physics', winch_mode='manual', real_time_factor=1.0)
    nodes.start('winch')
    client = ActionClient(probe, LowerBoat, '/lower_boat')
    assert client.wait_for_server(timeout_sec=20.0)
    # NaN, infinite and negative speeds are refused (only exactly 0 means "default").
    for bad in (math.nan, math.inf, -1.0):
        goal = client.send_goal_async(LowerBoat.Goal(speed=bad, release_when_waterborne=False))
        assert spin_until(probe, goal.done, 10.0)
        assert not goal.result().accepted, bad
    assert spin_until(probe, lambda: nodes.log('winch').count('LowerBoat goal rejected: speed')
                      >= 3, 15.0), nodes.log('winch')
    log = nodes.log('winch')
    assert 'speed: must be a finite number' in log and 'speed: must be >= 0' in log

    def send(speed):
        t0 = time.monotonic()
        fut = client.send_goal_async(LowerBoat.Goal(speed=speed, release_when_waterborne=False))
        assert spin_until(probe, fut.done, 10.0)
        return fut.result(), time.monotonic() - t0

    first, _ = send(0.3)
    assert first.accepted
    first_result = first.get_result_async()
    spin_for(probe, 1.0)                          # the first goal is lowering now
    second, latency = send(0.4)
    assert second.accepted and latency < 0.5, latency
    assert spin_until(probe, first_result.done, 5.0)
    res = first_result.result()
    assert res.status == GoalStatus.STATUS_ABORTED
    assert 'preempted' in res.result.message
    t0 = time.monotonic()
    cancel = second.cancel_goal_async()
    assert spin_until(probe, cancel.done, 5.0)
    cancel_latency = time.monotonic() - t0
    assert len(cancel.result().goals_canceling) == 1 and cancel_latency < 0.5, cancel_latency
    second_result = second.get_result_async()
    assert spin_until(probe, second_result.done, 5.0)
    assert second_result.result().status == GoalStatus.STATUS_CANCELED
    print(f'goal answered in {1e3 * latency:.0f} ms, cancel in {1e3 * cancel_latency:.0f} ms')
