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
Generalized forces: -dU/dr and -dD/dv, both formed in :meth:`Boom.internal_forces`.

Stability of an explicit step (MoorDyn Line.hpp): the highest axial mode is
omega_a = (2 / l0) sqrt(EA / mu) and the highest bending mode omega_b ~ (4 / l0^2) sqrt(EI / mu);
leapfrog needs dt < 2 / omega (less with damping), see :meth:`Boom.stable_step`.
"""
from __future__ import annotations

import math

import numpy as np

from .constants import G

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
    def internal_forces(self, x: np.ndarray, v: np.ndarray, t0: np.ndarray,
                        t0_rate: np.ndarray, *, damping: bool = True,
                        v_carried: np.ndarray | None = None) -> np.ndarray:
        """
        Elastic and dissipative forces (N+1, 3) on all nodes: -dU/dr - dD/dv.

        x, v: node positions and velocities (N+1, 3), world, node 0 the root;
        t0, t0_rate: root tangent (unit) and its time derivative, world; v_carried: the
        velocity (N+1, 3) the ship would give each node rigidly (for the alpha damping).
        The row of node 0 is the reaction the root takes from the boom.
        """
        d = np.diff(x, axis=0)                           # (N, 3)
        seg = np.sqrt(np.einsum('ij,ij->i', d, d))
        e = d / seg[:, None]
        dv = np.diff(v, axis=0)
        f = np.zeros_like(x)
        # Axial: T_i along e_i.
        tension = self.k_axial * (seg - self.l0)
        if damping and self.c_axial > 0:
            tension = tension + self.c_axial * np.einsum('ij,ij->i', e, dv)
        fe = tension[:, None] * e
        f[:-1] += fe
        f[1:] -= fe
        # Bending: joints j = 0..N-1 between e_{j-1} (t0 for j = 0) and e_j.
        ea = np.vstack([t0[None, :], e[:-1]])
        eb = e
        la = np.concatenate([[1.0], seg[:-1]])
        c = np.einsum('ij,ij->i', ea, eb)
        # dc/d(d_b) = (e_a - c e_b) / l_b ; dc/d(d_a) = (e_b - c e_a) / l_a (not for j = 0).
        gb = (ea - c[:, None] * eb) / seg[:, None]
        ga = (eb - c[:, None] * ea) / la[:, None]
        kb = self.k_bend
        # F = -dU/dr = k dc/dr; segment b of joint j spans nodes j..j+1, segment a nodes j-1..j.
        fb = kb[:, None] * gb
        fa = kb[:, None] * ga
        f[1:] += fb
        f[:-1] -= fb
        f[1:-1] += fa[1:]
        f[:-2] -= fa[1:]
        if damping and np.any(self.c_bend > 0):
            # w_j = de_b/dt - de_a/dt ; de/dt = (I - e e^T) dv / seg.
            edot = (dv - np.einsum('ij,ij->i', e, dv)[:, None] * e) / seg[:, None]
            ea_dot = np.vstack([t0_rate[None, :], edot[:-1]])
            w = self.c_bend[:, None] * (edot - ea_dot)
            # -dD/d(dv_b) = -P_b w / l_b ; -dD/d(dv_a) = +P_a w / l_a.
            pb = (w - np.einsum('ij,ij->i', eb, w)[:, None] * eb) / seg[:, None]
            pa = (w - np.einsum('ij,ij->i', ea, w)[:, None] * ea) / la[:, None]
            f[1:] -= pb
            f[:-1] += pb
            f[1:-1] += pa[1:]
            f[:-2] -= pa[1:]
        if damping and self.alpha > 0 and v_carried is not None:
            f[1:] -= (self.alpha * self.mass)[:, None] * (v[1:] - v_carried[1:])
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

    # ------------------------------------------------------------------------------
    def static_shape(self, root: np.ndarray, tangent: np.ndarray, tip_force: np.ndarray, *,
                     gravity: bool = True, g: float = G, load_steps: int | None = None
                     ) -> np.ndarray:
        """
        Return static equilibrium positions (N+1, 3) under a constant tip force [N], world.

        Solves sum of forces = 0 on the free nodes by Newton's method (central-difference
        Jacobian), loading in steps (continuation) so large deflections converge.
        """
        x = self.straight(root, tangent)
        zero = np.zeros_like(x)
        weight = np.zeros_like(x)
        if gravity:
            weight[1:, 2] = -self.mass * g
        tip_force = np.asarray(tip_force, dtype=float)
        scale = self.length ** 2 / self.ei * (np.linalg.norm(tip_force)
                                              + self.mass.sum() * g * gravity)
        steps = load_steps or max(1, int(math.ceil(scale * 4)))
        free = x[1:].ravel()
        fscale = self.ei / self.length ** 2
        for k in range(1, steps + 1):
            lam = k / steps
            ext = lam * weight
            ext[-1] += lam * tip_force

            def residual(z: np.ndarray) -> np.ndarray:
                xx = x.copy()
                xx[1:] = z.reshape(-1, 3)
                fi = self.internal_forces(xx, zero, tangent, np.zeros(3), damping=False)
                return (fi[1:] + ext[1:]).ravel() / fscale

            free = _newton(residual, free, h=1e-7 * self.length, tol=1e-9)
        out = x.copy()
        out[1:] = free.reshape(-1, 3)
        return out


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


__all__ = ['Boom', 'CANTILEVER_BETA_L']
