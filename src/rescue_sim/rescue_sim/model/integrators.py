"""
Time-stepping schemes, one class each, picked by name (:func:`create_scheme`).

The physics never knows which scheme runs: a scheme sees a system with ``evaluate(t, q, u, r)``
(returning an Evaluation whose ``udot`` is u'), ``qdot`` and ``drift``.

- ``verlet``: kick-drift-kick leapfrog (velocity Verlet). Symplectic and second order, so the
  undamped boom and wire keep their energy over long runs with no secular drift; one force
  evaluation per step, which is what the stiff boom's small step needs. Velocity-dependent
  forces are evaluated with the predicted end-of-step velocity. This is the default.
- ``rk4``: classical Runge-Kutta, fourth order, four evaluations per step; the reference
  for accuracy checks.
- ``multirate``: :class:`MultiRate`, the default with a flexible boom: slow water loads at
  the outer step, compiled implicit boom steps inside (the fast path; ``verlet`` is the pure-numpy
  path it is checked against).
"""
from __future__ import annotations

import numpy as np

from .multirate_kernel import Carry


class _CachedScheme:
    """A scheme that keeps the evaluation at the end of its last step for the next one."""

    def __init__(self, system):
        self.system = system
        self.last = None

    def reset(self) -> None:
        """Forget the cached evaluation (after the state or the inputs changed)."""
        self.last = None


class Leapfrog(_CachedScheme):
    """Velocity Verlet with a cached end-of-step acceleration."""

    name = 'verlet'
    evaluations_per_step = 1

    def step(self, t: float, q: np.ndarray, u: np.ndarray, dt: float, r):
        """Advance (q, u) from t to t + dt; return (q, u, evaluation at t + dt)."""
        sys = self.system
        if self.last is None:
            self.last = sys.evaluate(t, q, u, r)
        a0 = self.last.udot
        u_half = u + 0.5 * dt * a0
        q1 = sys.drift(q, u_half, dt)
        ev = sys.evaluate(t + dt, q1, u_half + 0.5 * dt * a0, r)
        u1 = u_half + 0.5 * dt * ev.udot
        self.last = ev
        return q1, u1, ev


class RungeKutta4(_CachedScheme):
    """Classical RK4 on x = [q, u]; the quaternion is renormalized after each step."""

    name = 'rk4'
    evaluations_per_step = 4

    def step(self, t: float, q: np.ndarray, u: np.ndarray, dt: float, r):
        """Advance (q, u) from t to t + dt; return (q, u, evaluation at t + dt)."""
        sys = self.system
        if self.last is None:
            self.last = sys.evaluate(t, q, u, r)
        k1q, k1u = sys.qdot(q, u), self.last.udot
        h = 0.5 * dt
        q2, u2 = q + h * k1q, u + h * k1u
        k2q, k2u = sys.qdot(q2, u2), sys.evaluate(t + h, q2, u2, r).udot
        q3, u3 = q + h * k2q, u + h * k2u
        k3q, k3u = sys.qdot(q3, u3), sys.evaluate(t + h, q3, u3, r).udot
        q4, u4 = q + dt * k3q, u + dt * k3u
        k4q, k4u = sys.qdot(q4, u4), sys.evaluate(t + dt, q4, u4, r).udot
        q1 = sys.normalize(q + dt / 6 * (k1q + 2 * k2q + 2 * k3q + k4q))
        u1 = u + dt / 6 * (k1u + 2 * k2u + 2 * k3u + k4u)
        self.last = sys.evaluate(t + dt, q1, u1, r)
        return q1, u1, self.last


class MultiRate(_CachedScheme):
    """
    Impulse multiple time stepping (r-RESPA; Tuckerman, Berne & Martyna 1992).

    Slow forces (air and water on the boat) kick the boat over half an outer step at each
    end; in between, compiled implicit-midpoint steps of the boom-wire-boat chain
    (:mod:`.implicit_chain`) integrate everything under the fast forces (boom strain and
    damping, the wire, gravity, the boat's gyroscopic term). Symplectic like Verlet; the
    costly water loads are evaluated once per outer step, and the boom's stiff modes do not
    limit the step. Speed-dependent loads (drag) take the predicted end-of-step speeds, as in
    :class:`Leapfrog`, which keeps a floating boat's drift second-order accurate. The whole
    outer step is one compiled call (:func:`.multirate_kernel.multirate_step`). Needs a
    flexible boom; contact is stepped by the single-rate Verlet scheme.
    """

    name = 'multirate'
    evaluations_per_step = 1

    def __init__(self, system, substep: float):
        super().__init__(system)
        self.substep = substep
        self.carry = Carry(system.n_nodes)

    def reset(self) -> None:
        """Forget the carried slow loads and the chain's Jacobian."""
        super().reset()
        self.carry.invalidate()

    def step(self, t: float, q: np.ndarray, u: np.ndarray, dt: float, r):
        """Advance (q, u) over the outer step dt; return (q, u, the carry of the step)."""
        n_sub = max(1, int(np.ceil(dt / self.substep - 1e-9)))
        q, u = self.system.multirate_step(t, q, u, dt, n_sub, r, self.carry)
        return q, u, self.carry


SCHEMES = {'verlet': Leapfrog, 'rk4': RungeKutta4}


def create_scheme(name: str, system):
    """Return the scheme called ``name`` (``verlet`` or ``rk4``) for ``system``."""
    try:
        return SCHEMES[name](system)
    except KeyError:
        raise ValueError(f'integrator: unknown scheme {name!r} (choose from '
                         f'{", ".join(SCHEMES)})') from None


__all__ = ['Leapfrog', 'RungeKutta4', 'create_scheme', 'SCHEMES']
