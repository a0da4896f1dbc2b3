"""
Compiled outer step of the multi-rate scheme (integrators.MultiRate), in one call.

r-RESPA (Tuckerman, Berne & Martyna 1992): half a kick of the slow loads (air and water on
the boat), the implicit chain steps under the fast forces (:mod:`.implicit_chain`), the slow
loads at the new state, the closing half-kick; then the end-of-step fast forces that the
outputs need. The same equations as LaunchSystem.slow_accelerations and evaluate (the numpy
reference); only the Python between the pieces is gone.

Carried arrays (:class:`Carry`): slow accelerations a (6: CG world, body rates), the boat's
translational mass with added mass m_t and its inverse, the water loads ``hydro``
(the 16 outputs of kernels.hydro_kernel), and ``end``: boat acceleration (3, world), angular
acceleration (3, boat frame), wire tension, length, length rate, unit vector tip -> hook (3).
"""
from __future__ import annotations

import math

import numpy as np

from .implicit_chain import chain_steps
from .kernels import _cross, _quat_matrix, fast_forces, hydro_kernel, njit, ship_state_kernel


@njit(cache=True)
def mass_data(rot, added, mass, inertia, m_t, m_t_inv, i_tot):
    """m_t = m I + R diag(A_t) R^T, its inverse R diag(1 / (m + A_t)) R^T, I + A_r."""
    for r in range(3):
        for c in range(3):
            acc_t = 0.0
            acc_i = 0.0
            for k in range(3):
                acc_t += rot[r, k] * added[k] * rot[c, k]
                acc_i += rot[r, k] * rot[c, k] / (mass + added[k])
            m_t[r, c] = acc_t + (mass if r == c else 0.0)
            m_t_inv[r, c] = acc_i
    for k in range(3):
        i_tot[k] = inertia[k] + added[3 + k]


@njit(cache=True)
def slow_loads(rg, quat, vg, wb, cols, area, geo, coef, amp, omega, kx, ky, k, cb, sb, phase,
               depth, t, max_eta, mass, inertia, hydro, a, m_t, m_t_inv, i_tot):
    """Water loads at (t, q, u) into hydro, the mass data, and the slow accelerations a."""
    rot = np.empty((3, 3))
    _quat_matrix(quat, rot)
    hydro_kernel(rg, rot, vg, wb, cols, area, geo, coef, amp, omega, kx, ky, k, cb, sb, phase,
                 depth, t, max_eta, hydro)
    mass_data(rot, hydro[6:12], mass, inertia, m_t, m_t_inv, i_tot)
    for r in range(3):
        a[r] = m_t_inv[r, 0] * hydro[0] + m_t_inv[r, 1] * hydro[1] + m_t_inv[r, 2] * hydro[2]
        a[3 + r] = hydro[3 + r] / i_tot[r]


@njit(cache=True)
def root_rows(ship_a, rot_a, ship_b, rot_b, root_ship, tangent_ship, dt, out):
    """
    Root rows (15, 3) of kernels.root_at from the ship's states at both ends of the step.

    ship_a, ship_b (7, 3): rows of kernels.ship_state_kernel; root point p = O + R r, its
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
        _cross(ship[3], arm, wxa)
        for r in range(3):
            out[2 * i, r] = ship[0, r] + arm[r]
            out[2 * i + 1, r] = ship[1, r] + wxa[r]
            out[8 + 2 * i, r] = ship[0, r]
            out[9 + 2 * i, r] = ship[1, r]
            out[12 + i, r] = ship[3, r]
        _cross(ship[3], out[4 + 2 * i], wxa)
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

    p: kernel parameters; i_tot (3), and p[13:16] with it, receive the new added inertia;
    ship_a, rot_a: the ship at the start (kernels.ship_state_kernel rows); amp_re ... r2:
    its RAO arrays and the ramp at t1, the end of the step; root_ship, tangent_ship: the boom
    root and its tangent in the ship frame; the wave arrays are for t1; the rest as in
    :func:`slow_loads` and implicit_chain.chain_steps. Out: ship_b, rot_b (the ship at t1),
    root (15, 3) (kernels.root_at), f_end (N, 3) the fast node forces at the end, ``end`` (12)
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
        p[13 + r] = i_tot[r]
        vg[r] += 0.5 * dt * a[r]
        wb[r] += 0.5 * dt * a[3 + r]
    return end_outputs(dt, rg, quat, x, vg, wb, v, p, root, hydro, m_t_inv, f_end, end)


@njit(cache=True)
def end_outputs(s, rg, quat, x, vg, wb, v, p, root, hydro, m_t_inv, f_end, end):
    """
    Put the outputs at local time s of the step in end: fast forces plus the slow loads.

    hydro: at least force (3, world) and torque (3, boat frame) of the water and air;
    m_t_inv and p[13:16] (i_tot): the mass data. f_end (N, 3) receives the fast node forces,
    ``end`` (12) the outputs of the module doc. Returns False on a non-finite result.
    """
    fb = np.empty(8)
    fast_forces(s, rg, quat, x, vg, wb, v, p, root, f_end, fb)
    for r in range(3):
        end[r] = m_t_inv[r, 0] * (fb[0] + hydro[0]) + m_t_inv[r, 1] * (fb[1] + hydro[1]) \
            + m_t_inv[r, 2] * (fb[2] + hydro[2])
        end[3 + r] = (fb[3 + r] + hydro[3 + r]) / p[13 + r]
    end[6] = fb[6]
    end[7] = fb[7]
    # Wire direction and length rate (what the numpy Sling.force reports).
    rot = np.empty((3, 3))
    _quat_matrix(quat, rot)
    hb = p[10:13]
    wxh = np.empty(3)
    _cross(wb, hb, wxh)
    n = x.shape[0]
    rate = 0.0
    for r in range(3):
        d = rg[r] + rot[r, 0] * hb[0] + rot[r, 1] * hb[1] + rot[r, 2] * hb[2] - x[n - 1, r]
        e = d / fb[7]
        end[9 + r] = e
        vh = vg[r] + rot[r, 0] * wxh[0] + rot[r, 1] * wxh[1] + rot[r, 2] * wxh[2]
        rate += e * (vh - v[n - 1, r])
    end[8] = rate
    return math.isfinite(rate)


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

    def slow_evaluation(self):
        """Return the carried slow loads as a kane_assembly.SlowEvaluation (copies)."""
        from .boat import loads_from_array
        from .kane_assembly import SlowEvaluation
        a = np.zeros(6 + 3 * self.f_end.shape[0])
        a[0:6] = self.a
        return SlowEvaluation(a, self.m_t.copy(), self.m_t_inv.copy(), self.i_tot.copy(),
                              loads_from_array(self.hydro))


__all__ = ['multirate_step', 'slow_loads', 'mass_data', 'end_outputs', 'root_rows', 'Carry']
