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

r"""
Flexible davit boom as lumped masses: axial and bending strain energy, Rayleigh dissipation.

Nodes 0..N along the boom, l0 = L / N. Node 0 is the root, clamped to the moving ship (its
motion and the root tangent t0 are imposed); nodes 1..N are free, each a particle in inertial
Cartesian coordinates, so its partial velocity is the identity and its generalized inertia
force is -m_i a_i (Kane's method with J = I, shared/reference/physics.md section 1).

Strain energy (segment i from node i to i+1, unit vector e_i, length l_i):

.. math:: U = \sum_i \frac{EA}{2 l_0} (l_i - l_0)^2
            + \sum_{j} k_j (1 - e_{j-1}\cdot e_j),
   \qquad k_0 = 2EI/l_0 \ (e_{-1} = t_0),\ k_{j>0} = EI/l_0

(the 2EI/l0 clamp spring makes the chain converge to the elastica at O(1/N^2)).

Dissipation (Rayleigh): :math:`D = \tfrac12\sum c_a \dot l_i^2 + \tfrac12\sum c_{b,j}
|\dot e_j - \dot e_{j-1}|^2 + \tfrac12\sum \alpha m_i |v_i - v_{ship}(r_i)|^2`;
c_a = 2 zeta sqrt(EA mu / 2) per segment; c_b = beta k_j with beta = 2 zeta / omega_1
(ratio zeta in the first bending mode) capped at 1 / omega_b,max so no mode is over-damped
(an over-damped mode would set the explicit step); alpha makes up the first mode's ratio
with damping relative to the ship-carried velocity.
Generalized forces: -dU/dr and -dD/dv, both formed in :func:`boom_forces` (compiled), the
one law every scheme calls; :meth:`Boom.strain_energy` and :meth:`Boom.dissipation` state U
and D themselves, for the tests that hold the forces to their gradients.

Stability of an explicit step (MoorDyn Line.hpp): the highest axial mode is
omega_a = (2 / l0) sqrt(EA / mu) and the highest bending mode omega_b ~ (4 / l0^2) sqrt(EI / mu);
leapfrog needs dt < 2 / omega (less with damping), see :meth:`Boom.stable_step`.
"""
from __future__ import annotations

import math

import numpy as np

from . import params
from ._jit import njit
from .constants import G
from .params import ALPHA, C_AXIAL, DAMPING, G as G_, K_AXIAL, L0, NODES

#: Largest load parameter W = P L^2 / EI (tip load and boom weight) a static shape is sought
#: for: beyond it the boom folds under the boat, and the continuation's 4 W load steps would
#: take minutes (W = 200: about 2 s).
MAX_LOAD_PARAMETER = 200.0
#: First three cantilever eigenvalues beta_n L (Euler-Bernoulli, clamped-free).
CANTILEVER_BETA_L = (1.8751040687, 4.6940911330, 7.8547574382)


class Boom:
    """
    Lumped-mass flexible boom.

    Parameters
    ----------
    cfg : BoomConfig
        Scenario ``boom`` block (E, I, A, density, damping ratio, nodes).
    length : float
        Boom length L [m].
    tip_mass : float
        Extra mass lumped at the tip node [kg] (hook block, half the sling wire).

    """

    def __init__(self, cfg, length: float, tip_mass: float = 0.0):
        self.n = int(cfg.nodes)
        self.length = float(length)
        self.l0 = self.length / self.n
        self.mu = cfg.density * cfg.area                       # [kg/m]
        self.ea = cfg.youngs_modulus * cfg.area                # [N]
        self.ei = cfg.youngs_modulus * cfg.second_moment       # [N m^2]
        self.k_axial = self.ea / self.l0
        self.k_bend = np.full(self.n, self.ei / self.l0)
        self.k_bend[0] = 2 * self.ei / self.l0
        zeta = cfg.damping_ratio
        self.c_axial = 2 * zeta * math.sqrt(self.ea * self.mu / 2)
        self.omega1 = CANTILEVER_BETA_L[0] ** 2 * math.sqrt(self.ei / (self.mu * self.length ** 4))
        # Stiffness-proportional bending damping, capped so the highest bending mode is at
        # most half-critical (otherwise it alone would set the explicit step); the first
        # mode's missing share comes from mass-proportional damping relative to the ship.
        self.omega_bend_max = 4.0 / self.l0 ** 2 * math.sqrt(2 * self.ei / self.mu)
        beta = min(2 * zeta / self.omega1, 1.0 / self.omega_bend_max)
        self.c_bend = beta * self.k_bend
        self.alpha = 2 * self.omega1 * max(zeta - beta * self.omega1 / 2, 0.0)
        m = np.full(self.n, self.mu * self.l0)
        m[-1] = self.mu * self.l0 / 2 + tip_mass
        self.mass = m                                           # free nodes 1..N [kg]

    # ------------------------------------------------------------------------------
    def stable_step(self) -> float:
        """Largest leapfrog step [s] the axial and bending modes allow (without margin)."""
        w_a = 2.0 / self.l0 * math.sqrt(self.ea / self.mu)
        w_b = 4.0 / self.l0 ** 2 * math.sqrt(2 * self.ei / self.mu)
        z_a = self.c_axial / (2 * math.sqrt(self.k_axial * self.mu * self.l0 / 2))
        z_b = self.c_bend[0] * w_b / (2 * self.k_bend[0])
        dt_a = 2.0 / w_a * (math.sqrt(1 + z_a ** 2) - z_a)
        dt_b = 2.0 / w_b * (math.sqrt(1 + z_b ** 2) - z_b)
        return min(dt_a, dt_b)

    def straight(self, root: np.ndarray, tangent: np.ndarray) -> np.ndarray:
        """Positions (N+1, 3) of the undeformed boom from ``root`` along unit ``tangent``."""
        s = np.arange(self.n + 1) * self.l0
        return root + np.outer(s, tangent)

    # ------------------------------------------------------------------------------
    def params(self, g: float = G, *, damping: bool = True) -> np.ndarray:
        """Return the boom's entries of the compiled laws' parameter vector (params module)."""
        p = np.zeros(params.size(self.n))
        p[K_AXIAL], p[C_AXIAL], p[ALPHA] = self.k_axial, self.c_axial, self.alpha
        p[G_], p[L0] = g, self.l0
        p[DAMPING] = 1.0 if damping else 0.0
        n, k = self.n, NODES
        p[k:k + n] = self.k_bend
        p[k + n:k + 2 * n] = self.c_bend
        p[k + 2 * n:k + 3 * n] = self.mass
        return p

    def forces(self, x: np.ndarray, v: np.ndarray, kin: np.ndarray, *, g: float = G,
               damping: bool = True) -> np.ndarray:
        """
        Return the force on each free node at positions x, velocities v (N, 3): -dU/dr - dD/dv.

        kin (7, 3): the imposed root (:func:`root_kinematics`). The compiled :func:`boom_forces`.
        """
        f = np.empty((self.n, 3))
        boom_forces(self.n, np.ascontiguousarray(x, dtype=float),
                    np.ascontiguousarray(v, dtype=float), self.params(g, damping=damping),
                    np.ascontiguousarray(kin, dtype=float), f)
        return f

    def strain_energy(self, x: np.ndarray, t0: np.ndarray) -> float:
        """Elastic energy U [J] of node positions x (N+1, 3) with root tangent t0."""
        d = np.diff(x, axis=0)
        seg = np.linalg.norm(d, axis=1)
        e = d / seg[:, None]
        ea = np.vstack([t0[None, :], e[:-1]])
        c = np.einsum('ij,ij->i', ea, e)
        return float(0.5 * self.k_axial * np.sum((seg - self.l0) ** 2)
                     + np.sum(self.k_bend * (1 - c)))

    def dissipation(self, x: np.ndarray, v: np.ndarray, kin: np.ndarray) -> float:
        """
        Return the Rayleigh dissipation function D [W] of free nodes x, v (N, 3).

        D as in the module doc, kin as in :meth:`forces`: the damping forces are -dD/dv.
        """
        xa = np.vstack([kin[0], x])
        va = np.vstack([kin[1], v])
        d = np.diff(xa, axis=0)
        seg = np.linalg.norm(d, axis=1)
        e = d / seg[:, None]
        dv = np.diff(va, axis=0)
        rate = np.einsum('ij,ij->i', e, dv)
        edot = (dv - rate[:, None] * e) / seg[:, None]
        ea_dot = np.vstack([kin[3][None, :], edot[:-1]])
        v_carried = kin[5] + np.cross(kin[6], x - kin[4])
        return float(0.5 * self.c_axial * np.sum(rate ** 2)
                     + 0.5 * np.sum(self.c_bend * np.sum((edot - ea_dot) ** 2, axis=1))
                     + 0.5 * self.alpha * np.sum(self.mass * np.sum((v - v_carried) ** 2,
                                                                    axis=1)))

    # ------------------------------------------------------------------------------
    def static_shape(self, root: np.ndarray, tangent: np.ndarray, tip_force: np.ndarray, *,
                     gravity: bool = True, g: float = G, load_steps: int | None = None
                     ) -> np.ndarray:
        """
        Return static equilibrium positions (N+1, 3) under a constant tip force [N], world.

        Solves sum of forces = 0 on the free nodes by Newton's method (central-difference
        Jacobian), loading in steps (continuation) so large deflections converge. Raises
        RuntimeError beyond :data:`MAX_LOAD_PARAMETER`.
        """
        x = self.straight(root, tangent)
        kin = root_kinematics(root, np.zeros(3), tangent, np.zeros(3))
        tip_force = np.asarray(tip_force, dtype=float)
        scale = self.length ** 2 / self.ei * (np.linalg.norm(tip_force)
                                              + self.mass.sum() * g * gravity)
        if scale > MAX_LOAD_PARAMETER:
            raise RuntimeError(f'W = P L^2 / EI = {scale:.3g} exceeds {MAX_LOAD_PARAMETER:.0f}: '
                               'the boom would fold under the load (stiffen it: '
                               'boom.second_moment or boom.youngs_modulus)')
        steps = load_steps or max(1, int(math.ceil(scale * 4)))
        free = x[1:].ravel()
        fscale = self.ei / self.length ** 2
        zero = np.zeros((self.n, 3))
        p = self.params(g if gravity else 0.0, damping=False)
        f = np.empty((self.n, 3))
        for k in range(1, steps + 1):
            lam = k / steps
            p[G_] = lam * g if gravity else 0.0

            def residual(z: np.ndarray, lam=lam) -> np.ndarray:
                boom_forces(self.n, z.reshape(-1, 3), zero, p, kin, f)
                f[-1] += lam * tip_force
                return f.ravel() / fscale

            free = _newton(residual, free, h=1e-7 * self.length, tol=1e-9)
        out = x.copy()
        out[1:] = free.reshape(-1, 3)
        return out


def root_kinematics(p0, v0, t0, t0_rate, origin=(0.0, 0.0, 0.0), v_origin=(0.0, 0.0, 0.0),
                    omega=(0.0, 0.0, 0.0)) -> np.ndarray:
    """
    Return the imposed root rows (7, 3) of :func:`boom_forces`.

    Root position and velocity, unit root tangent and its rate, and the ship's origin, its
    velocity and angular velocity (the boom's mass-proportional damping acts relative to the
    ship-carried velocity).
    """
    return np.array([p0, v0, t0, t0_rate, origin, v_origin, omega], dtype=float)


def _newton(fun, x0: np.ndarray, *, h: float, tol: float, max_iter: int = 50,
            colours: int = 5) -> np.ndarray:
    """
    Solve fun(x) = 0 by Newton's method with a coloured central-difference Jacobian.

    x holds 3 coordinates a node; a node's residual depends on nodes within two of it (a
    bending joint spans three nodes), so nodes ``colours`` apart are perturbed together
    (Curtis, Powell & Reid 1974): 15 residual pairs a Jacobian whatever the length.
    """
    x = x0.copy()
    r = fun(x)
    n_nodes = x.size // 3
    norm = float(np.linalg.norm(r))
    for _ in range(max_iter):
        if norm < tol:
            break
        jac = np.zeros((r.size, x.size))
        for c in range(min(colours, n_nodes)):
            for k in range(3):
                cols = np.arange(c, n_nodes, colours) * 3 + k
                xp = x.copy()
                xm = x.copy()
                xp[cols] += h
                xm[cols] -= h
                d = (fun(xp) - fun(xm)) / (2 * h)
                for col in cols:
                    node = col // 3
                    lo, hi = 3 * max(0, node - 2), 3 * min(n_nodes, node + 3)
                    jac[lo:hi, col] = d[lo:hi]
        dx = np.linalg.solve(jac, -r)
        x = x + dx
        r = fun(x)
        norm = float(np.linalg.norm(r))
        if np.max(np.abs(dx)) < 1e-13 * h / 1e-7:
            return x
    else:
        raise RuntimeError(f'boom static solve did not converge (residual {norm:.3g})')
    return x


@njit(cache=True)
def boom_forces(n, x, v, p, kin, f_nodes):
    """
    Boom strain, dissipation and node gravity on the free nodes 0..n-1 of x (boom.py).

    x, v: node positions and velocities (at least n rows, world); kin (7, 3): the imposed
    root (:func:`root_kinematics`, or forces.root_at within a step).
    f_nodes (at least n rows) is overwritten.
    """
    k_axial, c_axial, alpha, g = p[K_AXIAL], p[C_AXIAL], p[ALPHA], p[G_]
    damping = p[DAMPING] > 0.5
    l0 = p[L0]
    p0, v0, t0, t0r = kin[0], kin[1], kin[2], kin[3]
    o_pos, o_vel, w_ship = kin[4], kin[5], kin[6]
    for i in range(n):
        for k in range(3):
            f_nodes[i, k] = 0.0
    # Segment vectors: segment j from node j-1 to j (node -1 = root). One scratch array
    # (no allocation in the loops: this runs at every chain residual): seg[j] = unit vector
    # e_j (0:3), its rate de_j/dt (3:6), the length l_j (6).
    seg = np.empty((n, 7))
    for j in range(n):
        d0 = x[j, 0] - (p0[0] if j == 0 else x[j - 1, 0])
        d1 = x[j, 1] - (p0[1] if j == 0 else x[j - 1, 1])
        d2 = x[j, 2] - (p0[2] if j == 0 else x[j - 1, 2])
        lj = math.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
        seg[j, 6] = lj
        seg[j, 0], seg[j, 1], seg[j, 2] = d0 / lj, d1 / lj, d2 / lj
        dv0 = v[j, 0] - (v0[0] if j == 0 else v[j - 1, 0])
        dv1 = v[j, 1] - (v0[1] if j == 0 else v[j - 1, 1])
        dv2 = v[j, 2] - (v0[2] if j == 0 else v[j - 1, 2])
        rate = seg[j, 0] * dv0 + seg[j, 1] * dv1 + seg[j, 2] * dv2
        ten = k_axial * (lj - l0)
        if damping:
            ten += c_axial * rate
        for k in range(3):
            fk = ten * seg[j, k]
            f_nodes[j, k] -= fk
            if j > 0:
                f_nodes[j - 1, k] += fk
        seg[j, 3] = (dv0 - rate * seg[j, 0]) / lj
        seg[j, 4] = (dv1 - rate * seg[j, 1]) / lj
        seg[j, 5] = (dv2 - rate * seg[j, 2]) / lj
    # Bending joints j = 0..n-1 between e_{j-1} (t0 for j = 0) and e_j.
    k_bend = p[NODES:NODES + n]
    c_bend = p[NODES + n:NODES + 2 * n]
    mass = p[NODES + 2 * n:NODES + 3 * n]
    for j in range(n):
        if j == 0:
            ea_ = (t0[0], t0[1], t0[2])
            ead = (t0r[0], t0r[1], t0r[2])
            la = 1.0
        else:
            ea_ = (seg[j - 1, 0], seg[j - 1, 1], seg[j - 1, 2])
            ead = (seg[j - 1, 3], seg[j - 1, 4], seg[j - 1, 5])
            la = seg[j - 1, 6]
        lb = seg[j, 6]
        c = ea_[0] * seg[j, 0] + ea_[1] * seg[j, 1] + ea_[2] * seg[j, 2]
        kb = k_bend[j]
        for k in range(3):
            gb = kb * (ea_[k] - c * seg[j, k]) / lb
            f_nodes[j, k] += gb
            if j > 0:
                f_nodes[j - 1, k] -= gb
                ga = kb * (seg[j, k] - c * ea_[k]) / la
                f_nodes[j - 1, k] += ga
                if j > 1:
                    f_nodes[j - 2, k] -= ga
        if damping and c_bend[j] > 0:
            w0 = c_bend[j] * (seg[j, 3] - ead[0])
            w1 = c_bend[j] * (seg[j, 4] - ead[1])
            w2 = c_bend[j] * (seg[j, 5] - ead[2])
            eb_w = seg[j, 0] * w0 + seg[j, 1] * w1 + seg[j, 2] * w2
            ea_w = ea_[0] * w0 + ea_[1] * w1 + ea_[2] * w2
            wv = (w0, w1, w2)
            for k in range(3):
                pb = (wv[k] - eb_w * seg[j, k]) / lb
                f_nodes[j, k] -= pb
                if j > 0:
                    f_nodes[j - 1, k] += pb
                    pa = (wv[k] - ea_w * ea_[k]) / la
                    f_nodes[j - 1, k] += pa
                    if j > 1:
                        f_nodes[j - 2, k] -= pa
    # Gravity and damping relative to the ship-carried velocity: w_ship x (x_i - O) inline
    # (rotations.cross_into's arithmetic).
    for i in range(n):
        f_nodes[i, 2] -= mass[i] * g
        if damping and alpha > 0:
            r0, r1, r2 = x[i, 0] - o_pos[0], x[i, 1] - o_pos[1], x[i, 2] - o_pos[2]
            wr = (w_ship[1] * r2 - w_ship[2] * r1, w_ship[2] * r0 - w_ship[0] * r2,
                  w_ship[0] * r1 - w_ship[1] * r0)
            for k in range(3):
                f_nodes[i, k] -= alpha * mass[i] * (v[i, k] - o_vel[k] - wr[k])


__all__ = ['Boom', 'CANTILEVER_BETA_L', 'boom_forces', 'root_kinematics']
