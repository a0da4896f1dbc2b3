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

"""SetSeaState with arbitrary (impossible) values: refused with the field, or a valid sea."""
import math

from hypothesis import given, HealthCheck, settings
from hypothesis import strategies as st
import pytest


@pytest.fixture(scope='module')
def wave_node():
    import os
    import rclpy
    os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    os.environ.setdefault('ROS_DOMAIN_ID', '199')
    ctx = rclpy.context.Context()
    rclpy.init(context=ctx)
    from rescue_sim.nodes.wave_node import WaveNode
    node = WaveNode(context=ctx)
    published = []
    node.publish = lambda sc, ramp_time: published.append((sc, ramp_time))
    yield node, published
    node.destroy_node()
    rclpy.shutdown(context=ctx)


floats = st.one_of(st.floats(allow_nan=True, allow_infinity=True),
                   st.floats(-1e3, 1e3), st.sampled_from([0.0, -1.0, 1e9]))


@settings(max_examples=200, deadline=None, suppress_health_check=[
    HealthCheck.function_scoped_fixture])
@given(spectrum=st.sampled_from(['calm', 'regular', 'jonswap', 'pierson_moskowitz', 'storm',
                                 '']),
       height=floats, period=floats, wavelength=floats, direction=floats, depth=floats,
       gamma=floats, ramp=floats, code=st.integers(0, 255))
def test_set_sea_state_refuses_or_publishes_a_valid_sea(wave_node, spectrum, height, period,
                                                        wavelength, direction, depth, gamma,
                                                        ramp, code):
    from rescue_msgs.msg import SeaState
    from rescue_msgs.srv import SetSeaState
    node, published = wave_node
    before = len(published)
    req = SetSeaState.Request(sea=SeaState(
        spectrum=spectrum, height=height, period=period, wavelength=wavelength,
        direction=direction, depth=depth, gamma=gamma, ramp_time=ramp, sea_state_code=code))
    res = node.on_set_sea_state(req, SetSeaState.Response())
    if res.accepted:
        sc, ramp_time = published[-1]
        h, t = sc.sea_height_period()
        assert math.isfinite(h) and math.isfinite(t) and math.isfinite(ramp_time)
        assert sc.sea.spectrum == spectrum
        # a negative value is refused, never read as "not given"
        assert min(height, period, wavelength, depth, ramp) >= 0
    else:
        assert len(published) == before
        assert res.message.startswith(('sea.', 'seed')), res.message
