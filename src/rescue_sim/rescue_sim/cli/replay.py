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

"""
``rescue-sim replay BAG``: publish a recorded run back on its topics, with /clock.

Messages go out as the CDR bytes stored in the bag, in recording order, paced by their
recorded times divided by ``--rate``; /clock follows the recorded simulation time, so RViz or
Foxglove (use_sim_time) shows the run as it happened. It starts when a first subscriber has
matched (or after 10 s without one), so a viewer started just before sees the run from t = 0.
"""
from __future__ import annotations

import os
from pathlib import Path
import sys
import time


#: Longest wait [s] for a first subscriber before the replay starts regardless.
MATCH_WAIT = 10.0


def _wait_for_subscribers(pubs: list, timeout: float) -> None:
    """Wait until some publisher has a matched subscriber (then a moment for the others)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline and not any(p.get_subscription_count() for p in pubs):
        time.sleep(0.05)
    time.sleep(0.5)


def replay(bag: str, rate: float) -> int:
    import rclpy
    from rclpy.node import Node
    from rosbags.rosbag2 import Reader

    from ..nodes.common import msg_class, QOS
    from ..messages.topics import TOPICS
    if rate <= 0:
        print('rescue-sim replay: --rate must be > 0', file=sys.stderr)
        return 2
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    rclpy.init()
    node = Node('replay')
    count = 0
    try:
        with Reader(Path(bag)) as reader:
            pubs = {}
            for c in reader.connections:
                kind = TOPICS[c.topic].qos if c.topic in TOPICS else 'reliable'
                pubs[c.topic] = node.create_publisher(msg_class(c.msgtype), c.topic,
                                                      QOS['tf' if c.topic == '/tf' else kind])
            _wait_for_subscribers(list(pubs.values()), MATCH_WAIT)
            start_wall, start_bag = time.monotonic(), None
            for conn, t_ns, raw in reader.messages():
                if start_bag is None:
                    start_bag = t_ns
                due = start_wall + (t_ns - start_bag) * 1e-9 / rate
                delay = due - time.monotonic()
                if delay > 0:
                    time.sleep(delay)
                pubs[conn.topic].publish(raw)
                count += 1
    except KeyboardInterrupt:
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    print(f'replayed {count} messages from {bag}')
    return 0
