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

"""Load: 20 subscribers on every topic and operator commands at 1 kHz, on loopback."""
import os
import subprocess
import sys
import textwrap
import time

from conftest import assert_bag_has_every_status, spin_for, spin_until

SUBSCRIBERS = textwrap.dedent('''
    import sys, time, rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.node import Node
    from rescue_sim.nodes.common import QOS, msg_class
    from rescue_sim.messages.topics import TOPICS
    rclpy.init()
    node = Node('load_subscribers')
    count = [0]
    def cb(_):
        count[0] += 1
    for i in range(20):
        for name, t in TOPICS.items():
            node.create_subscription(msg_class(t.msgtype), name, cb, QOS[t.qos], raw=True)
    ex = SingleThreadedExecutor()
    ex.add_node(node)
    end = time.time() + float(sys.argv[1])
    while time.time() < end:
        ex.spin_once(timeout_sec=0.05)
    print(count[0], flush=True)
''')

COMMANDER = textwrap.dedent('''
    import sys, time, rclpy
    from rclpy.node import Node
    from rescue_msgs.msg import WinchCommand
    from rescue_sim.nodes.common import QOS
    rclpy.init()
    node = Node('load_commander')
    pub = node.create_publisher(WinchCommand, '/winch/operator', QOS['reliable'])
    end = time.time() + float(sys.argv[1])
    n = 0
    next_t = time.time()
    while time.time() < end:
        pub.publish(WinchCommand(mode=WinchCommand.HOLD, speed=0.0))
        n += 1
        next_t += 1e-3
        delay = next_t - time.time()
        if delay > 0:
            time.sleep(delay)
    print(n, flush=True)
''')


def test_rate_and_recording_hold_under_load(nodes, probe, tmp_path):
    from rescue_msgs.msg import SimStatus
    from rescue_sim.messages.bag import read_messages
    from rescue_sim.nodes.common import QOS
    out = tmp_path / 'load'
    rec = nodes.start('recorder', output=str(out))
    nodes.start('winch')
    status = []
    probe.create_subscription(SimStatus, '/sim/status', status.append, QOS['reliable'])
    phys = nodes.start('physics', winch_mode='manual')
    assert spin_until(probe, lambda: len(status) > 10, 60.0)
    seconds = 10.0
    env = dict(os.environ)
    subs = subprocess.Popen([sys.executable, '-c', SUBSCRIBERS, str(seconds + 4)],
                            stdout=subprocess.PIPE, text=True, env=env)
    cmd = subprocess.Popen([sys.executable, '-c', COMMANDER, str(seconds + 2)],
                           stdout=subprocess.PIPE, text=True, env=env)
    spin_for(probe, 2.0)                    # the load is on
    n0, t0 = len(status), time.monotonic()
    spin_for(probe, seconds)
    rate = (len(status) - n0) / (time.monotonic() - t0)
    sent = int(cmd.communicate(timeout=30)[0])
    received = int(subs.communicate(timeout=30)[0])
    assert sent >= 0.9 * 1000 * (seconds + 2)          # the commander really ran at 1 kHz
    # The 20 subscribers really listened: a quarter of what was sent to them at least (one
    # Python process taking 9000 messages a second gets what this machine's cores leave it:
    # 45 % of them once under the full suite, on a slow day; the load is what this test is
    # about, the subscribers' own throughput is not the product's).
    assert received > 20 * 9 * 50 * seconds * 0.25, f'{received} messages to the subscribers'
    assert rate >= 0.95 * 50.0, f'{rate:.1f} Hz under load'
    assert nodes.stop(phys) == 0
    spin_for(probe, 1.0)
    assert nodes.stop(rec) == 0
    got = assert_bag_has_every_status(out, status)
    poses = sum(1 for _ in read_messages(out, ['/boat/pose']))
    # Best-effort poses under this load: the live bar of issue 14, 95 % of them (the reliable
    # status above must all be there).
    assert poses >= 0.95 * len(got), f'{poses} poses for {len(got)} status messages'
