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

"""A new sea blended in mid-run: continuous ship motion, no fault, the old sea dropped after."""
import math

import numpy as np

from rescue_sim.messages.resources import default_scenario_path
from rescue_sim.model import load_scenario, Sea, Simulation, with_overrides


def _scenario(**sea):
    sc = load_scenario(default_scenario_path())
    # The 3 m beam sea swings the hanging boat past the brake's 1.5 x working load (it slips
    # a few cm with the default); a brake three times as strong keeps the winch still.
    return with_overrides(sc, {'winch': {'mode': 'hold', 'brake_factor': 3.0},
                               **({'sea': sea} if sea else {})})


def test_blended_sea_is_continuous_and_drops_the_old_sea_after_the_ramp():
    sc = _scenario()
    sim = Simulation(sc)
    sim.run(4.0)
    new = Sea.from_scenario(_scenario(spectrum='regular', height=3.0, period=14.5,
                                      sea_state=None, direction=-math.pi / 2))
    t0 = sim.time
    sim.set_sea(new, ramp_time=2.0)
    assert len(sim.system.waves.components) == len(sim.sea.waves.components)
    blend_size = len(sim.system.waves.components)         # both seas' components, weighted
    outs = sim.run(6.0)
    assert sim.system.waves is new.waves and sim.system.ship is new.ship
    assert len(sim.system.waves.components) < blend_size   # the old sea's components dropped
    pos = np.array([o.ship_position for o in outs])
    vel = np.array([o.ship_velocity for o in outs])
    dt = sim.output_interval
    # The ship's velocity integrates to its position through the ramp (trapezoid rule; the
    # half-cosine ramp's acceleration jumps at its ends, so no derivative test there). Without
    # the ramp's rate in the velocity the step error is 2.7 cm here.
    step = pos[1:] - pos[:-1]
    trapezoid = 0.5 * (vel[1:] + vel[:-1]) * dt
    assert np.max(np.abs(step - trapezoid)) < 1e-4
    roll = np.array([o.ship_euler[0] for o in outs])
    assert np.max(np.abs(np.diff(roll))) < 0.02            # no jump in roll either
    assert all(o.phase == 'hanging' for o in outs)
    assert all(np.isfinite(o.tension) and o.tension > 1e4 for o in outs)
    assert outs[-1].time > t0 + 5.9
