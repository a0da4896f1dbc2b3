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
The assembled Kane equations against sympy.physics.mechanics.KanesMethod.

Reduced system: the boat (6-DOF rigid body) on the elastic sling from a fixed point, in
gravity (rigid boom, still ship, no air, no contact). sympy derives Fr + Fr* = 0 with
body-fixed XYZ angles; our assembly uses a quaternion, so u' is compared at the same
physical states (u = CG velocity in the world, angular velocity in the boat frame).
"""
import numpy as np
import pytest
from rescue_sim.model import Simulation
from rescue_sim.model.kane_assembly import Inputs
from rescue_sim.model.reference_models import isolated
from rescue_sim.model.rotations import quat_from_matrix
import sympy as sm
import sympy.physics.mechanics as me


def _sympy_boat_on_spring():
    q = me.dynamicsymbols('q1:7')
    u = me.dynamicsymbols('u1:7')
    m, g, k, l0, h, ixx, iyy, izz, px, py, pz = sm.symbols('m g k l0 h ixx iyy izz px py pz')
    n_frame = me.ReferenceFrame('N')
    b_frame = n_frame.orientnew('B', 'Body', q[3:6], 'XYZ')
    o = me.Point('O')
    o.set_vel(n_frame, 0)
    cg = o.locatenew('G', q[0] * n_frame.x + q[1] * n_frame.y + q[2] * n_frame.z)
    cg.set_vel(n_frame, u[0] * n_frame.x + u[1] * n_frame.y + u[2] * n_frame.z)
    b_frame.set_ang_vel(n_frame, u[3] * b_frame.x + u[4] * b_frame.y + u[5] * b_frame.z)
    hook = cg.locatenew('H', h * b_frame.z)
    hook.v2pt_theory(cg, n_frame, b_frame)
    tip = o.locatenew('P', px * n_frame.x + py * n_frame.y + pz * n_frame.z)
    tip.set_vel(n_frame, 0)
    r = hook.pos_from(tip)
    length = sm.sqrt(r.dot(r))
    spring = -k * (length - l0) * r / length
    body = me.RigidBody('boat', cg, b_frame, m, (me.inertia(b_frame, ixx, iyy, izz), cg))
    # Kinematic differential equations: q' of the translations, and the body rates.
    b_kin = n_frame.orientnew('Bk', 'Body', q[3:6], 'XYZ')
    w_q = b_kin.ang_vel_in(n_frame)
    kd = [q[i].diff() - u[i] for i in range(3)]
    kd += [w_q.dot(b_kin.x) - u[3], w_q.dot(b_kin.y) - u[4], w_q.dot(b_kin.z) - u[5]]
    km = me.KanesMethod(n_frame, q_ind=q, u_ind=u, kd_eqs=kd)
    loads = [(cg, -m * g * n_frame.z), (hook, spring)]
    fr, frstar = km.kanes_equations([body], loads)
    consts = [m, g, k, l0, h, ixx, iyy, izz, px, py, pz]
    mm = sm.lambdify([q, u, consts], km.mass_matrix, cse=True)
    ff = sm.lambdify([q, u, consts], km.forcing, cse=True)
    dcm = sm.lambdify([q], n_frame.dcm(b_frame), cse=True)
    return mm, ff, dcm


@pytest.fixture(scope='module')
def sympy_model():
    return _sympy_boat_on_spring()


def test_kane_assembly_matches_sympy(sympy_model):
    mm, ff, dcm = sympy_model
    sc = isolated({'sling': {'damping_ratio': 0.0}})
    sim = Simulation(sc)
    sysm = sim.system
    sysm.damping = False
    tip = sysm.tip_ship
    payout = sim.winch.payout
    k = sysm.sling.stiffness(payout)
    consts = [sysm.mass, sysm.g, k, payout, sc.boat.hook_offset, *sysm.inertia, *tip]
    rng = np.random.default_rng(42)
    r_hang = sim.s.q[0:3]
    for _ in range(20):
        ang = rng.normal(0, 0.3, 3)
        pos = r_hang + rng.normal(0, 0.2, 3) + np.array([0.0, 0.0, -0.3])
        vel = rng.normal(0, 1.0, 3)
        w_b = rng.normal(0, 0.5, 3)
        qs, us = [*pos, *ang], [*vel, *w_b]
        udot_ref = np.linalg.solve(np.array(mm(qs, us, consts), float),
                                   np.array(ff(qs, us, consts), float).ravel())
        rot = np.array(dcm(qs), float)
        q = np.concatenate([pos, quat_from_matrix(rot)])
        u = np.concatenate([vel, w_b])
        ev = sysm.evaluate(0.0, q, u, Inputs(payout, 0.0, True, np.zeros(3)))
        assert not ev.sling.slack
        assert np.allclose(ev.udot, udot_ref, rtol=1e-9, atol=1e-9 * np.abs(udot_ref).max())


def test_mass_matrix_is_symmetric_positive_definite():
    sc = isolated({'boom': {'model': 'flexible', 'nodes': 4}})
    sim = Simulation(sc)
    m = sim.system.mass_matrix(sim.s.q, np.array([100.0, 300.0, 1700.0, 200.0, 3000.0, 500.0]),
                               check=True)
    assert m.shape == (6 + 12, 6 + 12)
