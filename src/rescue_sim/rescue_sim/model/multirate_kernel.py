"""
Compiled outer step of the multi-rate scheme (integrators.MultiRate), in one call.

r-RESPA (Tuckerman, Berne & Martyna 1992): half a kick of the slow loads (air and water on
the boat), the implicit chain steps under the fast forces (:mod:`.implicit_chain`), the slow
loads at the new state, the closing half-kick; then the end-of-step fast forces that the
outputs need: the same compiled laws (forces module) the single-rate LaunchSystem.evaluate
calls.

Carried arrays (:class:`Carry`): slow accelerations a (6: CG world, body rates), the boat's
translational mass with added mass m_t and its inverse, the water loads ``hydro``
(the 16 outputs of boat.hydro_kernel), and ``end``: boat acceleration (3, world), angular
acceleration (3, boat frame), wire tension, length, length rate, unit vector tip -> hook (3).
"""
from __future__ import annotations

import math

import numpy as np

from ._jit import njit
from .forces import end_outputs, slow_loads
from .implicit_chain import chain_steps
from .params import I_TOT
from .rotations import cross_into
from .ship_motion import ship_state_kernel


@njit(cache=True)
def root_rows(ship_a, rot_a, ship_b, rot_b, root_ship, tangent_ship, dt, out):
    """
    Root rows (15, 3) of forces.root_at from the ship's states at both ends of the step.

    ship_a, ship_b (7, 3): rows of ship_motion.ship_state_kernel; root point p = O + R r, its
    velocity v_O + w x (R r), tangent t = R t_s and its rate w x t (LaunchSystem.root_kinematics).
    """
    arm = np.empty(3)
    wxa = np.empty(3)
    for i in range(2):
        ship = ship_a if i == 0 else ship_b
        rot = rot_a if i == 0 else rot_b
        for r in range(3):
            arm[r] = rot[r, 0] * root_ship[0] + rot[r, 1] * root_ship[1] + rot[r, 2] * root_ship[2]
            out[4 + 2 * i, r] = rot[r, 0] * tangent_ship[0] + rot[r, 1] * tangent_ship[1] \
                + rot[r, 2] * tangent_ship[2]
        cross_into(ship[3], arm, wxa)
        for r in range(3):
            out[2 * i, r] = ship[0, r] + arm[r]
            out[2 * i + 1, r] = ship[1, r] + wxa[r]
            out[8 + 2 * i, r] = ship[0, r]
            out[9 + 2 * i, r] = ship[1, r]
            out[12 + i, r] = ship[3, r]
        cross_into(ship[3], out[4 + 2 * i], wxa)
        for r in range(3):
            out[5 + 2 * i, r] = wxa[r]
    out[14, 0] = dt
    out[14, 1] = 0.0
    out[14, 2] = 0.0


@njit(cache=True)
def multirate_step(dt, n_fast, rg, quat, x, vg, wb, v, p, jac, info, ship_a, rot_a, amp_re,
                   amp_im, omega_s, r0, r1, r2, root_ship, tangent_ship, cols, area, geo, coef,
                   amp, omega, kx, ky, k, cb, sb, phase, depth, t1, max_eta, mass, inertia,
                   hydro, a, m_t, m_t_inv, i_tot, ship_b, rot_b, root, f_end, end):
    """
    One outer step of dt (state in place); False when the chain's Newton failed.

    p: kernel parameters; i_tot (3), and p[I_TOT:I_TOT + 3] with it, receive the new added inertia;
    ship_a, rot_a: the ship at the start (ship_motion.ship_state_kernel rows); amp_re ... r2:
    its RAO arrays and the ramp at t1, the end of the step; root_ship, tangent_ship: the boom
    root and its tangent in the ship frame; the wave arrays are for t1; the rest as in
    :func:`slow_loads` and implicit_chain.chain_steps. Out: ship_b, rot_b (the ship at t1),
    root (15, 3) (forces.root_at), f_end (N, 3) the fast node forces at the end, ``end`` (12)
    the end-of-step outputs (module doc).
    """
    ship_state_kernel(t1, amp_re, amp_im, omega_s, r0, r1, r2, ship_b, rot_b)
    root_rows(ship_a, rot_a, ship_b, rot_b, root_ship, tangent_ship, dt, root)
    for r in range(3):
        vg[r] += 0.5 * dt * a[r]
        wb[r] += 0.5 * dt * a[3 + r]
    if not chain_steps(n_fast, dt / n_fast, rg, quat, x, vg, wb, v, p, root, m_t, jac, info):
        return False
    # Speed-dependent loads (drag) at the predicted end-of-step speeds, as in Leapfrog.
    vp = np.empty(3)
    wp = np.empty(3)
    for r in range(3):
        vp[r] = vg[r] + 0.5 * dt * a[r]
        wp[r] = wb[r] + 0.5 * dt * a[3 + r]
    slow_loads(rg, quat, vp, wp, cols, area, geo, coef, amp, omega, kx, ky, k, cb, sb, phase,
               depth, t1, max_eta, mass, inertia, hydro, a, m_t, m_t_inv, i_tot)
    for r in range(3):
        p[I_TOT + r] = i_tot[r]
        vg[r] += 0.5 * dt * a[r]
        wb[r] += 0.5 * dt * a[3 + r]
    return end_outputs(dt, rg, quat, x, vg, wb, v, p, root, hydro, m_t_inv, f_end, end)


class Carry:
    """Arrays the compiled outer step keeps from one step to the next (module doc)."""

    def __init__(self, n_nodes: int):
        nc = n_nodes + 1
        self.jac = np.zeros((3 * nc, 3 * nc))
        # [valid, worst Newton iterations, Jacobian builds, tension, step halvings]
        self.info = np.zeros(5)
        self.a = np.zeros(6)
        self.m_t = np.eye(3)
        self.m_t_inv = np.eye(3)
        self.i_tot = np.ones(3)
        self.hydro = np.zeros(16)
        self.f_end = np.zeros((n_nodes, 3))
        self.end = np.zeros(12)
        self.end_t = math.nan       # the time the end-of-step outputs belong to
        self.slow_valid = False
        self.ship = np.zeros((2, 7, 3))     # ship rows at the start and (out) the end
        self.ship_rot = np.zeros((2, 3, 3))
        self.root = np.zeros((15, 3))

    def invalidate(self) -> None:
        """Forget the Jacobian and the slow loads (after a jump in the state or the inputs)."""
        self.info[0] = 0.0
        self.slow_valid = False
        self.end_t = math.nan

    @property
    def buoyancy(self) -> float:
        """Vertical buoyancy [N] at the end of the last step."""
        return float(self.hydro[12])


__all__ = ['multirate_step', 'root_rows', 'Carry']
