"""The compiled twins (kernels.py) against the numpy reference code they restate."""
import math

import numpy as np
import pytest
from rescue_sim.model import scenario_from_dict, Sea
from rescue_sim.model.boat import Hull, hydro_loads
from rescue_sim.model.rotations import quat_from_euler, quat_to_matrix


@pytest.mark.parametrize('depth', [0.0, 12.0])
@pytest.mark.parametrize('spectrum', ['regular', 'jonswap'])
def test_hydro_kernel_matches_numpy(depth, spectrum):
    sea = {'spectrum': spectrum, 'depth': depth, 'sea_state': 5}
    if spectrum == 'regular':
        sea.update(height=2.0, period=6.2, sea_state=None)
    sc = scenario_from_dict({'sea': sea})
    waves = Sea.from_scenario(sc).waves
    hull = Hull.from_config(sc.boat, sc.boat_kg())
    rng = np.random.default_rng(5)
    checked = 0
    for _ in range(60):
        r_g = np.array([rng.uniform(-30, 30), rng.uniform(10, 30), rng.uniform(-0.8, 1.2)])
        rot = quat_to_matrix(quat_from_euler(*rng.normal(0, 0.2, 3)))
        v, w = rng.normal(0, 1.0, 3), rng.normal(0, 0.5, 3)
        t = rng.uniform(0, 100)
        a = hydro_loads(hull, sc.boat, r_g, rot, v, w, waves, t, compiled=False)
        b = hydro_loads(hull, sc.boat, r_g, rot, v, w, waves, t, compiled=True)
        scale = max(1.0, np.abs(a.force).max())
        assert np.allclose(a.force, b.force, rtol=1e-9, atol=1e-9 * scale)
        assert np.allclose(a.torque, b.torque, rtol=1e-9, atol=1e-9 * scale)
        assert np.allclose(a.added_mass, b.added_mass, rtol=1e-12)
        assert a.buoyancy == pytest.approx(b.buoyancy, rel=1e-12, abs=1e-9)
        assert a.volume == pytest.approx(b.volume, rel=1e-12, abs=1e-12)
        assert a.keel_clearance == pytest.approx(b.keel_clearance, rel=1e-12, abs=1e-12)
        checked += a.volume > 0
    assert checked > 20           # most states were in the water
    assert math.isfinite(a.force[0])
