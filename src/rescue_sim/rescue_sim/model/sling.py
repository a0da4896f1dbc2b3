r"""
Wire sling from the boom tip to the boat's hook: tension only, axial damping, winch payout.

.. math:: T = \max\big(0,\ \tfrac{EA}{l_0}(l - l_0) + c\,\dot l\big)\ \text{if}\ l > l_0,
          \ \text{else}\ 0, \qquad c = 2\zeta\sqrt{\tfrac{EA}{l_0} m}

with EA on the metallic area (fill factor times pi d^2 / 4), l0 the unstretched length paid
out by the winch and m the boat's mass, so zeta is the damping ratio of the boat bouncing on
the wire (shared/reference/physics.md section 6). The wire's own mass (about 1.2 kg/m for
18 mm, 0.5 % of the boat over 10 m) is lumped half at the boom tip; the half at the hook is
neglected. Stability of an explicit step: the bounce omega = sqrt(EA / (l0 m)) is slow; the
tip node of the boom, light and tied to the wire, is bounded by the boom's own axial mode.
"""
from __future__ import annotations

from dataclasses import dataclass
import math

import numpy as np


@dataclass
class SlingForce:
    """Tension [N], length l [m], rate dl/dt [m/s], unit vector tip -> hook, slack flag."""

    tension: float
    length: float
    rate: float
    direction: np.ndarray
    slack: bool


class Sling:
    """Elastic wire, tension only."""

    def __init__(self, cfg, boat_mass: float):
        self.ea = cfg.youngs_modulus * cfg.fill_factor * math.pi * cfg.diameter ** 2 / 4
        self.linear_density = cfg.density * cfg.fill_factor * math.pi * cfg.diameter ** 2 / 4
        self.zeta = cfg.damping_ratio
        self.boat_mass = boat_mass

    def stiffness(self, l0: float) -> float:
        """Axial stiffness EA / l0 [N/m]."""
        return self.ea / max(l0, 1e-3)

    def force(self, tip: np.ndarray, hook: np.ndarray, v_tip: np.ndarray, v_hook: np.ndarray,
              l0: float, l0_rate: float = 0.0, *, damping: bool = True) -> SlingForce:
        """Wire force between tip and hook (world); l0_rate is the payout speed [m/s]."""
        d = hook - tip
        length = float(math.sqrt(d @ d))
        e = d / length if length > 0 else np.array([0.0, 0.0, -1.0])
        rate = float(e @ (v_hook - v_tip))
        if length <= l0:
            return SlingForce(0.0, length, rate, e, True)
        k = self.stiffness(l0)
        tension = k * (length - l0)
        if damping and self.zeta > 0:
            # The damper acts on the strain rate: d/dt (l - l0).
            tension += 2 * self.zeta * math.sqrt(k * self.boat_mass) * (rate - l0_rate)
        return SlingForce(max(tension, 0.0), length, rate, e, False)

    def energy(self, length: float, l0: float) -> float:
        """Elastic energy [J] stored in the wire."""
        if length <= l0:
            return 0.0
        return 0.5 * self.stiffness(l0) * (length - l0) ** 2

    def static_stretch(self, l0: float, load: float) -> float:
        """Stretch [m] under a static load [N]."""
        return load / self.stiffness(l0)


__all__ = ['Sling', 'SlingForce']
