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
``recorder`` node: records rescue_sim topics into a rosbag2 bag with the rosbags library.

Each message is stored as the CDR bytes received (raw subscription), with the topic's QoS,
and the scenario and seed in the bag's custom metadata. MCAP by default (``storage``:
``mcap`` | ``sqlite3``). On SIGINT or SIGTERM the bag is closed so that it opens in
``ros2 bag info`` and in rosbags. Data reach the disk in closed segments every
``segment_period`` seconds; after a crash (SIGKILL, power loss) ``rescue-sim recover OUTPUT``
rebuilds the bag from them (see rescue_sim.messages.bag.SegmentedBag). /diagnostics once a second:
messages written (per topic) and dropped (arrived but not written).
"""
from __future__ import annotations

import datetime
from pathlib import Path
import sys

from diagnostic_msgs.msg import DiagnosticArray
from rclpy.clock import Clock, ClockType
from rclpy.node import Node

from . import diagnostics as diag
from .common import describe, msg_class, QOS, run_node
from ..messages.bag import SegmentedBag
from ..messages.resources import default_scenario_path
from ..messages.topics import TOPICS

#: Topics recorded beside rescue_sim.messages.topics.TOPICS (name -> (type, QoS kind)).
EXTRA: dict[str, tuple[str, str]] = {}


class RecorderNode(Node):
    """Subscribe raw, write bytes."""

    def __init__(self):
        super().__init__('recorder')
        self.topics = list(self.declare_parameter(
            'topics', list(TOPICS) + list(EXTRA),
            describe('topics to record', read_only=True)).value)
        stamp = datetime.datetime.now().strftime('%Y%m%d-%H%M%S')
        self.output = self.declare_parameter(
            'output', f'bags/rescue_{stamp}', describe('bag directory (must not exist)',
                                                       read_only=True)).value
        storage = self.declare_parameter('storage', 'mcap', describe(
            'mcap | sqlite3', read_only=True)).value
        scenario = self.declare_parameter('scenario', default_scenario_path(),
                                          describe('scenario file stored in the metadata',
                                                   read_only=True)).value
        scenario = scenario or default_scenario_path()
        unknown = [t for t in self.topics if t not in TOPICS and t not in EXTRA]
        if unknown:
            self.get_logger().fatal(f'topics: not rescue_sim topics: {", ".join(unknown)}')
            raise SystemExit(2)
        if storage not in ('mcap', 'sqlite3'):
            self.get_logger().fatal(f'storage: must be mcap or sqlite3 (got {storage!r})')
            raise SystemExit(2)
        period = self.declare_parameter(
            'segment_period', 1.0, describe('seconds between flushes to disk (crash safety)',
                                            lo=0.1, hi=3600.0, read_only=True)).value
        Path(self.output).parent.mkdir(parents=True, exist_ok=True)
        seed = self.declare_parameter('seed', -1, describe(
            "wave seed stored in the metadata, -1 = the scenario's", lo=-1, hi=2**31 - 1,
            integer=True, read_only=True)).value
        try:
            text = Path(scenario).read_text()
            if seed < 0:
                from ..model import load_scenario
                seed = load_scenario(scenario).seed
        except (OSError, ValueError):
            text = ''
        specs = []
        for name in self.topics:
            msgtype, qos = (TOPICS[name].msgtype, TOPICS[name].qos) if name in TOPICS \
                else EXTRA[name]
            specs.append((name, msgtype, qos if qos != 'tf' else 'reliable'))
        try:
            self.bag = SegmentedBag(self.output, specs, storage=storage, segment_period=period,
                                    custom={'scenario': text, 'scenario_path': str(scenario),
                                            'seed': str(seed)})
        except FileExistsError as exc:
            self.get_logger().fatal(str(exc))
            raise SystemExit(2) from None
        self.closed = False
        self.dropped = 0
        try:
            for name, msgtype, _ in specs:
                kind = TOPICS[name].qos if name in TOPICS else EXTRA[name][1]
                kind = 'sensor_record' if kind == 'sensor' else kind
                self.create_subscription(msg_class(msgtype), name, self._writer_for(name),
                                         QOS[kind], raw=True)
            self.diag_pub = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
            self.create_timer(diag.PERIOD, self.publish_diagnostics,
                              clock=Clock(clock_type=ClockType.STEADY_TIME))
        except BaseException:
            self.close()      # (stopped while it starts: the bag it opened is closed, empty)
            raise
        self.get_logger().info(f'recording {len(self.topics)} topics to {self.output}')

    def _writer_for(self, name: str):
        def write(raw: bytes) -> None:
            if self.closed:
                self.dropped += 1
                return
            try:
                self.bag.write(name, self.get_clock().now().nanoseconds, raw)
            except (OSError, ValueError) as exc:
                self.dropped += 1
                self.get_logger().error(f'{name}: message not written: {exc}',
                                        throttle_duration_sec=5.0)
        return write

    def publish_diagnostics(self) -> None:
        """Messages written (total and per topic) and dropped, on /diagnostics."""
        counts = dict(self.bag.counts)
        level = diag.WARN if self.dropped else diag.OK
        values = {'output': str(self.output), 'written': sum(counts.values()),
                  'dropped': self.dropped}
        values.update({f'written {t}': n for t, n in sorted(counts.items())})
        text = f'{self.dropped} messages not written' if self.dropped else 'recording'
        self.diag_pub.publish(diag.array(self, [diag.status('rescue_sim recorder', level,
                                                            text, values)]))

    def close(self) -> None:
        """Close the bag once (metadata.yaml is written here)."""
        if not self.closed:
            self.closed = True
            self.bag.close()
            total = sum(self.bag.counts.values())
            text = f'bag {self.output} closed: {total} messages'
            if self.context.ok():
                self.get_logger().info(text)
            else:
                print(f'[recorder] {text}', file=sys.stderr)

    def destroy_node(self):
        self.close()
        return super().destroy_node()


def main(args=None) -> int:
    """Run the recorder; the bag is closed on exit (Ctrl-C, SIGTERM)."""
    return run_node(RecorderNode, args, stop_between_callbacks=True)


if __name__ == '__main__':
    sys.exit(main(sys.argv))
