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

"""Ship RAOs: long-wave limits, roll resonance, and the fixed ship."""
import math

import numpy as np
import pytest

from rescue_sim.model import scenario_from_dict, Sea
from rescue_sim.model import waves as w
from rescue_sim.model.ship_motion import imo_roll_period, ShipMotion


def _ship(**ship):
    sc = scenario_from_dict({'ship': ship} if ship else {})
    field = w.WaveField(w.calm(), 0.0)
    return sc, ShipMotion(sc.ship, sc.ship_displacement(), field)


def test_heave_rao_tends_to_one_in_long_waves():
    _, ship = _ship()
    omega = np.array([0.02, 0.05])
    rao = ship.raos(omega, w.dispersion_k(omega, 0.0), np.full(2, -math.pi / 2))
    assert abs(rao[2, 0]) == pytest.approx(1.0, abs=0.01)
    assert abs(rao[1, 0]) == pytest.approx(1.0, abs=0.01)      # sway follows the particles


def test_roll_follows_wave_slope_in_long_waves():
    _, ship = _ship()
    omega = np.array([0.03])
    k = w.dispersion_k(omega, 0.0)
    rao = ship.raos(omega, k, np.array([-math.pi / 2]))
    assert abs(rao[3, 0]) / k[0] == pytest.approx(ship.cfg.roll_slope_factor, rel=0.01)


def test_roll_peak_matches_damping_and_gm():
    sc, ship = _ship()
    omega = np.linspace(0.2, 0.6, 4001)
    k = w.dispersion_k(omega, 0.0)
    rao = ship.raos(omega, k, np.full(omega.size, -math.pi / 2))
    # Dynamic amplification |roll| / (gamma k s(kB/2)): peak 1 / (2 zeta sqrt(1 - zeta^2)).
    s = np.sinc(k * sc.ship.beam / 2 / math.pi)
    amp = np.abs(rao[3]) / (sc.ship.roll_slope_factor * k * s)
    z = sc.ship.roll_damping
    assert amp.max() == pytest.approx(1 / (2 * z * math.sqrt(1 - z ** 2)), rel=0.05)
    t_peak = 2 * math.pi / omega[np.argmax(amp)]
    # shared/reference/physics.md: for this ship C = 0.426, T = 17.7 / sqrt(GM) s.
    t_gm = 17.7 / math.sqrt(sc.ship.gm)
    assert imo_roll_period(20.8, 4.4, 130.55, sc.ship.gm) == pytest.approx(t_gm, rel=0.005)
    assert t_peak == pytest.approx(t_gm / math.sqrt(1 - 2 * z ** 2), rel=0.05)


def test_fixed_ship_stays_still():
    sc = scenario_from_dict({'ship': {'motion': 'fixed'}})
    sea = Sea.from_scenario(sc)
    st = sea.ship.state(12.3)
    assert np.all(st.position == 0) and np.array_equal(st.rotation, np.eye(3))


def test_ship_point_kinematics_consistent():
    sc = scenario_from_dict({})
    sea = Sea.from_scenario(sc)
    r = np.array([[-20.0, 9.4, 7.0]])
    h = 1e-5
    p0, v0, a0 = sea.ship.state(5.0).points(r)
    pp, vp, _ = sea.ship.state(5.0 + h).points(r)
    pm, vm, _ = sea.ship.state(5.0 - h).points(r)
    assert np.allclose((pp - pm) / (2 * h), v0, rtol=1e-5, atol=1e-8)
    assert np.allclose((vp - vm) / (2 * h), a0, rtol=1e-4, atol=1e-6)
