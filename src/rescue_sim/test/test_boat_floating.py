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

"""The boat floating freely in calm water and in long regular waves."""
import math

import numpy as np
import pytest

from rescue_sim.model import Simulation
from rescue_sim.model.reference_models import isolated, zero_crossing_periods
from rescue_sim.model.rotations import euler_from_matrix, quat_from_euler, quat_to_matrix


def _float(sc, z_offset=0.0, roll=0.0, seconds=8.0):
    sim = Simulation(sc)
    hull = sim.system.hull
    z_eq = -hull.design_draft + sc.boat_kg()
    sim.set_boat_state([0.0, 40.0, z_eq + z_offset], quat_from_euler(roll, 0.0, 0.0),
                       hooked=False)
    out = sim.run(seconds)
    t = np.array([o.time for o in out])
    z = np.array([o.boat_position[2] for o in out])
    r = np.array([euler_from_matrix(quat_to_matrix(o.boat_quaternion))[0] for o in out])
    return sim, t, z, r, z_eq


def test_draft_displaces_the_weight():
    sc = isolated()
    sim, t, z, _, z_eq = _float(sc, z_offset=0.02)
    periods = zero_crossing_periods(t, z)
    # Mean over whole periods after the first one.
    n = int(round(4 * periods.mean() * sc.output_rate))
    draft = -(z[-n:].mean() - sc.boat_kg())
    expected = sc.boat.mass / (1025.0 * sc.boat.length * sc.boat.beam)
    assert draft == pytest.approx(expected, rel=0.01)


def test_heave_and_roll_periods_match_hydrostatics():
    sc = isolated()
    sim, t, z, r, _ = _float(sc, z_offset=0.03, roll=0.04)
    hull = sim.system.hull
    m, a = sc.boat.mass, hull.added_mass
    t_heave = 2 * math.pi * math.sqrt((m + a[2]) / (1025 * 9.81 * sc.boat.length * sc.boat.beam))
    gm = hull.hydrostatic_gm()
    t_roll = 2 * math.pi * math.sqrt((sc.boat.inertia[0] + a[3]) / (m * 9.81 * gm))
    assert np.mean(zero_crossing_periods(t, z)) == pytest.approx(t_heave, rel=0.05)
    assert np.mean(zero_crossing_periods(t, r)) == pytest.approx(t_roll, rel=0.05)


def test_emergent_gm_matches_table_1():
    sc = isolated()
    sim = Simulation(sc)
    # GM from the box geometry and the CG read from cg_offset; Table 1 says 1.7 m.
    assert sim.system.hull.hydrostatic_gm() == pytest.approx(sc.boat.gm, rel=0.02)
    # And from the simulated restoring moment at a small heel.
    z_eq = -sim.system.hull.design_draft + sc.boat_kg()
    phi = 0.02
    sim.set_boat_state([0.0, 40.0, z_eq], quat_from_euler(phi, 0.0, 0.0), hooked=False)
    torque = sim.last.hydro.torque[0]
    gm = -torque / (sc.boat.mass * 9.81 * math.sin(phi))
    assert gm == pytest.approx(sim.system.hull.hydrostatic_gm(), rel=0.02)


def test_heave_follows_long_waves():
    sc = isolated({'sea': {'spectrum': 'regular', 'height': 1.0, 'period': 12.0,
                           'sea_state': None, 'direction': -math.pi / 2},
                   'boat': {'drag_coefficient_water': 1.2}})
    sim = Simulation(sc)
    z_eq = -sim.system.hull.design_draft + sc.boat_kg()
    sim.set_boat_state([0.0, 40.0, z_eq], hooked=False)
    out = sim.run(36.0)
    z = np.array([o.boat_position[2] for o in out])[-int(24 * sc.output_rate):]
    # Heave amplitude equals the wave amplitude (RAO -> 1, T = 12 s >> 1.2 s).
    assert (z.max() - z.min()) / 2 == pytest.approx(0.5, rel=0.05)
