"""``recorder`` node: records rescue_sim topics into a rosbag2 bag with the rosbags library.

Each message is stored as the CDR bytes received (raw subscription), with the topic's QoS,
and the scenario and seed in the bag's custom metadata. MCAP by default (``storage``:
``mcap`` | ``sqlite3``). On SIGINT or SIGTERM the bag is closed so that it opens in
``ros2 bag info`` and in rosbags.
"""
from __future__ import annotations

import datetime
from pathlib import Path
import sys

from rclpy.node import Node

from .common import default_scenario_path, describe, msg_class, QOS, run_node
from ..bag import qos_for, typestore
from ..topics import TOPICS

EXTRA = {'/tf': ('tf2_msgs/msg/TFMessage', 'tf')}


class RecorderNode(Node):
    """Subscribe raw, write bytes."""

    def __init__(self):
        super().__init__('recorder')
        from rosbags.rosbag2 import StoragePlugin, Writer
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
        Path(self.output).parent.mkdir(parents=True, exist_ok=True)
        self.ts = typestore()
        plugin = StoragePlugin.MCAP if storage == 'mcap' else StoragePlugin.SQLITE3
        self.writer = Writer(Path(self.output), version=9, storage_plugin=plugin)
        try:
            text = Path(scenario).read_text()
        except OSError:
            text = ''
        self.writer.set_custom_data('scenario', text)
        self.writer.set_custom_data('scenario_path', str(scenario))
        self.writer.open()
        self.counts = {}
        self.conns = {}
        for name in self.topics:
            msgtype, qos = (TOPICS[name].msgtype, TOPICS[name].qos) if name in TOPICS \
                else EXTRA[name]
            self.conns[name] = self.writer.add_connection(
                name, msgtype, typestore=self.ts,
                offered_qos_profiles=qos_for(qos if qos != 'tf' else 'reliable'))
            self.counts[name] = 0
            self.create_subscription(msg_class(msgtype), name, self._writer_for(name),
                                     QOS[qos], raw=True)
        self.closed = False
        self.get_logger().info(f'recording {len(self.topics)} topics to {self.output}')

    def _writer_for(self, name: str):
        conn = self.conns[name]

        def write(raw: bytes) -> None:
            if self.closed:
                return
            t_ns = self.get_clock().now().nanoseconds
            self.writer.write(conn, t_ns, raw)
            self.counts[name] += 1
        return write

    def close(self) -> None:
        """Close the bag once (metadata.yaml is written here)."""
        if not self.closed:
            self.closed = True
            self.writer.close()
            total = sum(self.counts.values())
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
    return run_node(RecorderNode, args)


if __name__ == '__main__':
    sys.exit(main(sys.argv))
