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

"""Lumped-mass boom against the Euler-Bernoulli and large-deflection (elastica) cantilever."""
import math

import numpy as np
import pytest
from rescue_sim.model.boom import Boom, CANTILEVER_BETA_L, root_kinematics
from rescue_sim.model.reference_models import bisshopp_drucker
from rescue_sim.model.scenario import BoomConfig
from scipy import linalg


def _beam(n, e=2.0e11, i=1.0e-6, a=1.0e-2, rho=7850.0, zeta=0.0):
    cfg = BoomConfig(nodes=n, youngs_modulus=e, second_moment=i, area=a, density=rho,
                     damping_ratio=zeta)
    return Boom(cfg, 1.0)


def test_bisshopp_drucker_oracle_matches_reference_table():
    # Spot values of the reference table (shared/reference/physics.md section 2).
    for w, delta, x in [(1.0, 0.30172, 0.94357), (10.0, 0.81061, 0.44500)]:
        _, d, xx = bisshopp_drucker(w)
        assert d == pytest.approx(delta, abs=2e-5) and xx == pytest.approx(x, abs=2e-5)


@pytest.mark.parametrize('w', [0.1, 0.5, 1.0, 2.0, 3.0, 5.0, 10.0])
def test_tip_deflection_large_deflection(w):
    boom = _beam(16, a=1.0)       # axially stiff, as the elastica assumes
    p = w * boom.ei / boom.length ** 2
    x = boom.static_shape(np.zeros(3), np.array([1.0, 0.0, 0.0]), np.array([0.0, 0.0, -p]),
                          gravity=False)
    _, delta, xl = bisshopp_drucker(w)
    assert -x[-1, 2] == pytest.approx(delta, rel=0.01)
    assert x[-1, 0] == pytest.approx(xl, rel=0.01)


def test_tip_deflection_small_limit():
    boom = _beam(16, a=1.0)
    p = 1e-3 * boom.ei
    x = boom.static_shape(np.zeros(3), np.array([1.0, 0.0, 0.0]), np.array([0.0, 0.0, -p]),
                          gravity=False)
    assert -x[-1, 2] == pytest.approx(p / (3 * boom.ei), rel=0.005)


def _kin(t0, t0_rate=(0.0, 0.0, 0.0), omega=(0.0, 0.0, 0.0)):
    return root_kinematics(np.zeros(3), np.zeros(3), np.asarray(t0, float),
                           np.asarray(t0_rate, float), omega=omega)


def _stiffness(boom, x0):
    """Finite-difference stiffness matrix of the free nodes around x0 (root row first)."""
    zero = np.zeros((boom.n, 3))
    kin = _kin([1.0, 0.0, 0.0])
    n = 3 * boom.n
    k = np.zeros((n, n))
    h = 1e-7
    for j in range(n):
        xp, xm = x0[1:].copy(), x0[1:].copy()
        xp[j // 3, j % 3] += h
        xm[j // 3, j % 3] -= h
        fp = boom.forces(xp, zero, kin, g=0.0, damping=False).ravel()
        fm = boom.forces(xm, zero, kin, g=0.0, damping=False).ravel()
        k[:, j] = -(fp - fm) / (2 * h)
    return k


@pytest.mark.parametrize('n, tol', [(10, 0.01), (20, 0.005)])
def test_first_bending_frequency(n, tol):
    boom = _beam(n)
    x0 = boom.straight(np.zeros(3), np.array([1.0, 0.0, 0.0]))
    k = _stiffness(boom, x0)
    m = np.repeat(boom.mass, 3)
    w2 = linalg.eigh(k, np.diag(m), eigvals_only=True)
    omega = np.sqrt(np.sort(w2[w2 > 1e-6]))
    exact = CANTILEVER_BETA_L[0] ** 2 * math.sqrt(boom.ei / (boom.mu * boom.length ** 4))
    assert omega[0] == pytest.approx(exact, rel=tol)      # bending in y and z are a pair
    assert omega[1] == pytest.approx(exact, rel=tol)


def test_boom_forces_are_the_energy_gradient():
    # boom_forces (the one compiled law) against -dU/dr of the strain energy U.
    boom = _beam(6)
    rng = np.random.default_rng(1)
    t0 = np.array([0.0, 0.9, 0.3]) / math.hypot(0.9, 0.3)
    x = boom.straight(np.zeros(3), t0) + np.vstack([np.zeros(3), rng.normal(0, 0.01, (6, 3))])
    f = boom.forces(x[1:], np.zeros((6, 3)), _kin(t0), g=0.0, damping=False)
    num = np.zeros((6, 3))
    h = 1e-7
    for i in range(1, 7):
        for j in range(3):
            xp, xm = x.copy(), x.copy()
            xp[i, j] += h
            xm[i, j] -= h
            num[i - 1, j] = -(boom.strain_energy(xp, t0) - boom.strain_energy(xm, t0)) / (2 * h)
    assert np.allclose(f, num, rtol=1e-5, atol=1e-6 * np.abs(f).max())
    # Gravity is -m g on each free node.
    fg = boom.forces(x[1:], np.zeros((6, 3)), _kin(t0), g=9.81, damping=False)
    assert np.allclose(fg - f, np.column_stack([np.zeros(6), np.zeros(6), -9.81 * boom.mass]))


def test_damping_forces_are_the_dissipation_gradient():
    # -dD/dv of the Rayleigh dissipation function D, with a turning ship (alpha term relative
    # to the ship-carried velocity) and a turning root tangent.
    boom = _beam(6, zeta=0.05)
    rng = np.random.default_rng(3)
    t0 = np.array([0.0, 0.9, 0.3]) / math.hypot(0.9, 0.3)
    w = np.array([0.02, -0.01, 0.03])
    kin = root_kinematics(np.zeros(3), np.zeros(3), t0, np.cross(w, t0), origin=np.zeros(3),
                          v_origin=np.array([0.1, 0.0, 0.0]), omega=w)
    x = boom.straight(np.zeros(3), t0)[1:] + rng.normal(0, 0.01, (6, 3))
    v = rng.normal(0, 0.2, (6, 3))
    f_d = boom.forces(x, v, kin, g=0.0) - boom.forces(x, v, kin, g=0.0, damping=False)
    num = np.zeros_like(v)
    h = 1e-6
    for i in range(6):
        for j in range(3):
            vp, vm = v.copy(), v.copy()
            vp[i, j] += h
            vm[i, j] -= h
            num[i, j] = -(boom.dissipation(x, vp, kin) - boom.dissipation(x, vm, kin)) / (2 * h)
    assert np.abs(f_d).max() > 1.0
    assert np.allclose(f_d, num, rtol=1e-5, atol=1e-6 * np.abs(f_d).max())


def test_damping_dissipates_and_ignores_rigid_motion():
    boom = _beam(6, zeta=0.05)
    t0 = np.array([1.0, 0.0, 0.0])
    x = boom.straight(np.zeros(3), t0)[1:]
    rng = np.random.default_rng(2)
    v = rng.normal(0, 0.1, x.shape)
    kin = _kin(t0)
    f_d = boom.forces(x, v, kin, g=0.0) - boom.forces(x, np.zeros_like(v), kin, g=0.0)
    assert np.sum(f_d * v) < 0                       # power of damping < 0
    # Rigid rotation about z with the root (carried by a ship turning at w): no damping.
    w = np.array([0.0, 0.0, 0.3])
    v_rigid = np.cross(w, x)
    f_r = boom.forces(x, v_rigid, _kin(t0, np.cross(w, t0), omega=w), g=0.0)
    f_0 = boom.forces(x, np.zeros_like(x), kin, g=0.0)
    assert np.allclose(f_r, f_0, atol=1e-6 * np.abs(f_0).max() + 1e-9)
