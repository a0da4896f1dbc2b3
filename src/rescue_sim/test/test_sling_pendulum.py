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

"""Boat on the sling from a rigid boom on a still ship: swing, bounce, payout, slack."""
import math

import numpy as np
import pytest

from rescue_sim.model import Simulation
from rescue_sim.model.reference_models import compound_pendulum, isolated, zero_crossing_periods
from rescue_sim.model.rotations import quat_from_euler
from rescue_sim.model.winch import LOWER


def _hanging(overrides=None):
    sc = isolated(overrides)
    return sc, Simulation(sc)


def test_small_swing_period_is_the_compound_pendulum():
    sc, sim = _hanging({'sling': {'damping_ratio': 0.0}})
    tip = sim.system.tip(sim.s.q, sim.s.u, sim.last.ship)[0]
    weight = sc.boat.mass * 9.81
    length = sim.winch.payout + sim.system.sling.static_stretch(sim.winch.payout, weight)
    h = sc.boat.hook_offset
    omegas, modes = compound_pendulum(length, h, sc.boat.mass, sc.boat.inertia[0])
    # Start in the slow mode: string angle th1, boat roll th2 (about x, port up = +).
    th1 = 0.03
    th2 = th1 * modes[1, 0] / modes[0, 0]
    hook = tip + length * np.array([0.0, math.sin(th1), -math.cos(th1)])
    rot_q = quat_from_euler(-th2, 0.0, 0.0)
    r_g = hook - np.array([0.0, -h * math.sin(th2), h * math.cos(th2)])
    sim.set_boat_state(r_g, rot_q)
    out = sim.run(3 * 2 * math.pi / omegas[0])
    t = np.array([o.time for o in out])
    y = np.array([o.boat_position[1] for o in out])
    period = np.mean(zero_crossing_periods(t, y))
    assert period == pytest.approx(2 * math.pi / omegas[0], rel=0.01)


def test_wire_bounce_frequency():
    sc, sim = _hanging({'sling': {'damping_ratio': 0.0}})
    k = sim.system.sling.stiffness(sim.winch.payout)
    r_g = sim.s.q[0:3].copy()
    sim.set_boat_state(r_g + np.array([0.0, 0.0, -0.001]))   # < static stretch 3.4 mm
    out = sim.run(1.5)
    t = np.array([o.time for o in out])
    z = np.array([o.boat_position[2] for o in out])
    omega = 2 * math.pi / np.mean(zero_crossing_periods(t, z))
    assert omega == pytest.approx(math.sqrt(k / sc.boat.mass), rel=0.01)


def test_payout_descent_equals_speed_times_time():
    sc, sim = _hanging({'winch': {'acceleration': 0.5}, 'output_rate': 200.0})
    z0, p0 = sim.s.q[2], sim.winch.payout
    v, acc = 0.5, 0.5
    assert sim.command(LOWER, v)[0]
    out = sim.run(4.0)
    # Average over two bounce periods at the end (starting to lower rings the wire a little).
    k = sim.system.sling.stiffness(sim.winch.payout)
    n = int(round(2 * 2 * math.pi / math.sqrt(k / sc.boat.mass) * sc.output_rate))
    t = np.array([o.time for o in out])[-n:]
    z = np.array([o.boat_position[2] for o in out])[-n:]
    paid = np.array([o.payout for o in out])[-n:] - p0
    # The winch pays out v (t - v / 2a) (ramp at the acceleration limit) ...
    assert np.allclose(paid, v * (t - v / (2 * acc)), rtol=1e-9)
    # ... and the boat descends by that plus the extra static stretch of the longer wire.
    weight = sc.boat.mass * 9.81
    expected = paid + weight * paid / sim.system.sling.ea
    assert np.mean(z0 - z) == pytest.approx(np.mean(expected), rel=1e-3)


def test_slack_wire_carries_nothing_and_boat_falls_freely():
    sc, sim = _hanging()
    r_g = sim.s.q[0:3].copy()
    sim.set_boat_state(r_g + np.array([0.0, 0.0, 0.2]), velocity=[0.0, 0.0, 0.0])
    assert sim.last.sling.slack and sim.last.sling.tension == 0.0
    out = sim.advance(0.05)
    assert out.slack and out.tension == 0.0
    assert out.boat_accel[2] == pytest.approx(-9.81, rel=1e-9)


def test_tension_never_negative():
    sc, sim = _hanging({'sling': {'damping_ratio': 1.5}})
    r_g = sim.s.q[0:3].copy()
    sim.set_boat_state(r_g + np.array([0.0, 0.0, -0.01]), velocity=[0.0, 0.0, 3.0])
    tensions = [o.tension for o in sim.run(1.0)]
    assert min(tensions) >= 0.0


def test_hook_release_needs_the_water_or_two_deliberate_actions_on_load():
    from rescue_sim.model.winch import ARM_ON_LOAD, RELEASE
    _, sim = _hanging()
    ok, why = sim.command(RELEASE)
    assert not ok and 'not waterborne' in why
    assert sim.output().hooked and sim.output().hook_state == 'locked'
    ok, why = sim.command(ARM_ON_LOAD)
    assert not ok and 'winch.on_load_release is false' in why
    _, sim = _hanging({'winch': {'on_load_release': True}})
    ok, why = sim.command(RELEASE)                  # the handle alone: refused
    assert not ok and '/winch/arm_on_load' in why and sim.output().hooked
    assert sim.command(ARM_ON_LOAD)[0] and sim.output().hook_state == 'override'
    assert sim.output().safety_pin
    ok, why = sim.command(RELEASE)
    assert ok and 'on load' in why and not sim.output().safety_pin
    out = sim.advance(0.2)
    assert out.hook_state == 'released' and out.tension == 0.0
    assert out.boat_accel[2] == pytest.approx(-9.81, rel=1e-9)    # free fall in still air
    _, sim = _hanging({'winch': {'release': 'never', 'on_load_release': True}})
    assert not sim.command(RELEASE)[0]
