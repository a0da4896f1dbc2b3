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
``wave`` node: owns the sea. Publishes /sea_state (transient local) and serves set_sea_state.

The sea comes from the scenario's ``sea`` block (parameter ``scenario``) and ``seed``; a
SetSeaState request is validated with the same rules as a scenario file (the error names
the field), turned into a component list, and published with ``ramp_time`` so the physics
blends it in. Frame of /sea_state: ``world``.
"""
from __future__ import annotations

import sys

from rclpy.node import Node
from rescue_msgs.msg import SeaState
from rescue_msgs.srv import SetSeaState

from .common import describe, QOS, run_node
from ..messages.resources import default_scenario_path
from ..messages.topics import sea_state_message, to_rclpy
from ..model import load_scenario, ScenarioError, with_overrides
from ..model.inputs import sea_request
from ..model.waves import components_from_sea


class WaveNode(Node):
    """Publish the sea and change it on request."""

    def __init__(self, *, context=None):
        super().__init__('wave', context=context)
        path = self.declare_parameter('scenario', default_scenario_path(),
                                      describe('scenario YAML file', read_only=True)).value
        path = path or default_scenario_path()
        self.ramp_time = self.declare_parameter(
            'ramp_time', 10.0, describe('default blend time of a new sea [s]',
                                        lo=0.0, hi=600.0)).value
        seed = self.declare_parameter('seed', -1, describe(
            "wave seed, -1 = the scenario's", lo=-1, hi=2**31 - 1, integer=True,
            read_only=True)).value
        try:
            sc = load_scenario(path)
            if seed >= 0:
                sc = with_overrides(sc, {'seed': int(seed)})
        except (ScenarioError, OSError) as exc:
            self.get_logger().fatal(f'cannot load scenario {path}: {exc}')
            raise SystemExit(2) from None
        self.scenario = sc
        self.pub = self.create_publisher(SeaState, '/sea_state', QOS['latched'])
        self.create_service(SetSeaState, 'set_sea_state', self.on_set_sea_state)
        self.publish(sc, ramp_time=0.0)

    def publish(self, sc, ramp_time: float) -> SeaState:
        h, t = sc.sea_height_period()
        comps = components_from_sea(sc.sea, h, t, sc.seed)
        data = sea_state_message(0.0, sc.sea, h, t, comps, sc.seed)
        data['ramp_time'] = float(ramp_time)
        msg = to_rclpy(SeaState, data)
        msg.header.stamp = self.get_clock().now().to_msg()
        self.pub.publish(msg)
        self.get_logger().info(f'sea: {sc.sea.spectrum}, H {h:.2f} m, T {t:.2f} s, '
                               f'{len(comps)} components, ramp {ramp_time:.1f} s')
        return msg

    def on_set_sea_state(self, request, response):
        req = request.sea
        fields = {key: getattr(req, key) for key in (
            'spectrum', 'height', 'period', 'wavelength', 'direction', 'depth', 'gamma',
            'ramp_time', 'seed')}
        fields['sea_state'] = int(req.sea_state_code)
        try:
            sc = sea_request(self.scenario, fields)
        except ScenarioError as exc:
            response.accepted, response.message = False, str(exc)
            self.get_logger().warning(f'set_sea_state refused: {exc}')
            return response
        self.scenario = sc
        ramp = req.ramp_time if req.ramp_time > 0 else self.ramp_time
        self.publish(sc, ramp_time=ramp)
        response.accepted = True
        response.message = f'new sea published, blended in over {ramp:.1f} s'
        return response


def main(args=None) -> int:
    """Run the wave node."""
    return run_node(WaveNode, args)


if __name__ == '__main__':
    sys.exit(main(sys.argv))
