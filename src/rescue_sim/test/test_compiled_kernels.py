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


def test_banded_lu_solves_like_numpy():
    from rescue_sim.model.implicit_chain import band_lu, band_solve, BAND
    rng = np.random.default_rng(3)
    n = 33
    a = np.zeros((n, n))
    for i in range(n):
        for j in range(max(0, i - BAND), min(n, i + BAND + 1)):
            a[i, j] = rng.normal()
        a[i, i] += 4 * BAND           # diagonally dominant, as 2M + h^2 K/2 + h C is
    rhs = rng.normal(size=n)
    lu = a.copy()
    band_lu(lu, BAND)
    z = rhs.copy()
    band_solve(lu, BAND, z)
    assert np.allclose(z, np.linalg.solve(a, rhs), rtol=1e-12, atol=1e-12)


def test_compiled_output_evaluation_matches_numpy():
    from rescue_sim.model import Simulation
    from rescue_sim.model.reference_models import isolated
    sim = Simulation(isolated({'boom': {'model': 'flexible', 'nodes': 6},
                               'initial': {'swing_angle': 0.1}}))
    sim.run(0.5)                       # swinging, boom vibrating
    sysm, s = sim.system, sim.s
    r = sim._inputs(s.t)
    slow = sysm.slow_accelerations(s.t, s.q, s.u)
    a = sysm.evaluate(s.t, s.q, s.u, r)
    b = sysm.evaluate_fast(s.t, s.q, s.u, r, slow)
    assert np.allclose(a.udot, b.udot, rtol=1e-9, atol=1e-9 * np.abs(a.udot).max())
    assert b.sling.tension == pytest.approx(a.sling.tension, rel=1e-12)
    assert b.sling.length == pytest.approx(a.sling.length, rel=1e-14)
    assert b.sling.rate == pytest.approx(a.sling.rate, rel=1e-9, abs=1e-12)
    assert np.allclose(a.boom_x, b.boom_x, rtol=0, atol=1e-14)
    assert a.sling.tension > 1e4 and np.abs(a.udot[6:]).max() > 1e-3
    # The end-of-step outputs of the compiled outer step (sim.last) at the same state: the
    # boat hangs in air, so the loads found before the closing half-kick differ only by air
    # drag at a speed 10 ms of slow acceleration apart.
    c = sim.last
    assert sim.fast.carry.end_t == s.t
    assert np.allclose(a.udot, c.udot, rtol=1e-7, atol=1e-7 * np.abs(a.udot).max())
    assert c.sling.tension == pytest.approx(a.sling.tension, rel=1e-12)
    assert c.sling.rate == pytest.approx(a.sling.rate, rel=1e-9, abs=1e-12)
    assert np.allclose(a.sling.direction, c.sling.direction, rtol=0, atol=1e-14)


@pytest.mark.parametrize('ramp', [0.0, 30.0])
def test_ship_state_kernel_matches_numpy(ramp):
    sc = scenario_from_dict({'sea': {'spectrum': 'jonswap', 'sea_state': 5, 'ramp_time': ramp,
                                     'direction': -1.2}})
    ship = Sea.from_scenario(sc).ship
    for t in (0.0, 3.7, 12.5, 29.9, 55.0):
        a, b = ship._state(t, compiled=False), ship._state(t, compiled=True)
        for name in ('position', 'velocity', 'acceleration', 'omega', 'alpha', 'euler',
                     'rotation'):
            va, vb = getattr(a, name), getattr(b, name)
            assert np.allclose(va, vb, rtol=1e-10, atol=1e-12), (t, name, va, vb)
    rolls = [ship._state(t).euler[0] for t in np.linspace(30.0, 90.0, 121)]
    assert np.max(np.abs(rolls)) > 5e-3                        # the ship does roll


def test_ship_velocity_is_the_rate_of_its_position_under_the_ramp():
    sc = scenario_from_dict({'sea': {'spectrum': 'jonswap', 'sea_state': 5, 'ramp_time': 10.0}})
    ship = Sea.from_scenario(sc).ship
    h = 1e-4
    for t in (2.0, 5.0, 9.0):
        a, b, c = ship._state(t - h), ship._state(t), ship._state(t + h)
        assert np.allclose((c.position - a.position) / (2 * h), b.velocity, atol=1e-7)
        assert np.allclose((c.velocity - a.velocity) / (2 * h), b.acceleration, atol=1e-6)
        assert np.allclose((c.euler - a.euler) / (2 * h), b.omega, atol=2e-3 * np.abs(
            b.omega).max() + 1e-8)


def test_sphere_gaps_kernel_matches_numpy_geometry():
    from rescue_sim.model import Simulation
    sc = scenario_from_dict({'sea': {'spectrum': 'jonswap', 'sea_state': 5},
                             'initial': {'distance_boat_widths': 0.6}})
    sim = Simulation(sc)
    rng = np.random.default_rng(11)
    near = 0
    for _ in range(40):
        q, u = sim.s.q.copy(), sim.s.u.copy()
        q[0:3] += rng.normal(0, [0.5, 0.8, 2.0])
        q[3:7] = quat_from_euler(*rng.normal(0, 0.3, 3))
        u[0:6] = rng.normal(0, 1.0, 6)
        t = rng.uniform(0, 60)
        ga, ra = sim.system.clearance(t, q, u, compiled=False)
        gb, rb = sim.system.clearance(t, q, u, compiled=True)
        assert np.array_equal(np.isinf(ga), np.isinf(gb))
        fin = np.isfinite(ga)
        assert np.allclose(ga[fin], gb[fin], rtol=0, atol=1e-12)
        assert np.allclose(ra, rb, rtol=1e-12, atol=1e-12)
        near += int(np.any(ga[fin] < 1.0))
    assert near > 5                   # the check saw spheres close to the side


def test_numba_cache_follows_every_compiled_source():
    # numba does not recompile a cached caller when a jitted callee in another file changes;
    # the cache folder is keyed on all compiled sources, so each must be listed.
    from pathlib import Path
    from rescue_sim.model import kernels
    model = Path(kernels.__file__).resolve().parent
    jitted = {p.name for p in model.glob('*.py') if '@njit' in p.read_text()}
    assert jitted == set(kernels.COMPILED_SOURCES)
    folder = kernels.cache_dir()
    assert folder.parent.name == '__pycache__' and folder.name.startswith('numba-')
