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

"""Undamped boat on a flexible boom and elastic sling, still ship: energy is conserved."""
import numpy as np
import pytest

from rescue_sim.model import Simulation
from rescue_sim.model.reference_models import isolated


def _swinging(integrator, nodes=5):
    sc = isolated({'boom': {'model': 'flexible', 'nodes': nodes, 'damping_ratio': 0.0},
                   'sling': {'damping_ratio': 0.0}, 'integrator': integrator,
                   'initial': {'swing_angle': 0.1}, 'output_rate': 10.0})
    sim = Simulation(sc)
    sim.system.damping = False
    rest = Simulation(isolated({'boom': {'model': 'flexible', 'nodes': nodes}}))
    e_rest = rest.system.energy(rest.s.q, np.zeros_like(rest.s.u), rest.winch.payout)
    return sim, e_rest


def _energy(sim):
    return sim.system.energy(sim.s.q, sim.s.u, sim.winch.payout)


@pytest.mark.slow
def test_energy_drift_multirate_20s():
    sim, e_rest = _swinging('multirate')
    e0 = _energy(sim)
    swing = e0 - e_rest              # the energy of the motion (about 100 J)
    assert swing > 50.0
    drift = [abs(_energy(sim) - e0) for _ in sim.run(20.0)]
    assert max(drift) / swing < 1e-4


def test_energy_drift_verlet_and_rk4_2s():
    for scheme, tol in [('verlet', 1e-4), ('rk4', 1e-4)]:
        sim, e_rest = _swinging(scheme, nodes=3)
        e0 = _energy(sim)
        drift = [abs(_energy(sim) - e0) for _ in sim.run(1.0)]
        assert max(drift) / (e0 - e_rest) < tol, scheme


def test_multirate_matches_single_rate_reference():
    a, _ = _swinging('multirate', nodes=4)
    b, _ = _swinging('verlet', nodes=4)
    for _ in range(10):
        oa, ob = a.advance(), b.advance()
    assert np.max(np.abs(oa.boat_position - ob.boat_position)) < 1e-4
    assert np.max(np.abs(oa.boom_nodes - ob.boom_nodes)) < 1e-4


def test_stiff_boom_takes_a_large_step_and_keeps_its_energy():
    # N = 20: an explicit scheme would need steps below the boom's stability bound (62 us
    # here); the implicit chain steps take 5 ms, 80 times more, and still conserve the energy.
    sim, e_rest = _swinging('multirate', nodes=20)
    assert sim.free.substep >= 50 * sim.system.boom.stable_step()
    e0 = _energy(sim)
    swing = e0 - e_rest
    assert swing > 50.0
    drift = [abs(_energy(sim) - e0) for _ in sim.run(5.0)]
    assert max(drift) / swing < 1e-4
