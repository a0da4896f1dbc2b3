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
The painter: a tension-only line from a point on the ship to the boat's bow.

.. math:: T = \max\big(0,\ \tfrac{EA}{L}(d - L) + c\,\dot d\big)\ \text{if}\ d > L,
          \ \text{else}\ 0, \qquad c = 2\zeta\sqrt{\tfrac{EA}{L} m}

d the distance from the ship point (``painter.ship_point``, ship frame, carried by the ship's
motion, list, trim and headway) to the boat point (``painter.boat_point``, boat frame), L the
line's length, EA on the rope's nominal area, m the boat's mass. The line is slow next to the
wire (a 24 mm rope of 30 m: omega = 4 rad/s on the boat), so it acts with the water loads, in
:func:`forces.slow_loads`. Released by /painter/release or the fault ``painter_parted``.

Layout of the float vector ``pp`` :func:`painter_force` reads, written here once:

=====  =========  ======  ===============================================
index  name       unit    meaning
=====  =========  ======  ===============================================
0      ATTACHED   1 / 0   the line is made fast at both ends
1      LENGTH     m       unstretched length L
2      EA         N       axial stiffness
3      DAMPER     N s/m   c
4-6    SHIP_PT    m       ship point, ship frame
7-9    BOAT_PT    m       boat point, boat frame (from the CG)
=====  =========  ======  ===============================================
"""
from __future__ import annotations

import math

import numpy as np

from ._jit import njit
from .ship_motion import ship_point_kernel

ATTACHED, LENGTH, EA, DAMPER, SHIP_PT, BOAT_PT = 0, 1, 2, 3, 4, 7
#: Length of the vector.
SIZE = 10
#: The vector of a boat without a painter.
NO_PAINTER = np.zeros(SIZE)


@njit(cache=True)
def painter_force(rg, rot, vg, wb, ship_rows, ship_rot, pp, force, torque, out):
    """
    Add the painter's force (world) and torque (boat frame) on the boat to force, torque.

    rg, rot, vg, wb: the boat's CG, attitude, CG velocity, body rates; ship_rows (7, 3),
    ship_rot: the ship's state (ship_motion.ship_state_kernel); pp: the module's layout.
    out (3) receives tension [N], distance d [m], rate [m/s].
    """
    out[0] = 0.0
    out[1] = 0.0
    out[2] = 0.0
    if pp[ATTACHED] < 0.5:
        return
    a = np.empty(3)
    va = np.empty(3)
    d = np.empty(3)
    ship_point_kernel(ship_rows, ship_rot, pp[SHIP_PT:SHIP_PT + 3], a, va)
    b0, b1, b2 = pp[BOAT_PT], pp[BOAT_PT + 1], pp[BOAT_PT + 2]
    for r in range(3):
        d[r] = rg[r] + rot[r, 0] * b0 + rot[r, 1] * b1 + rot[r, 2] * b2 - a[r]
    dist = math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])
    out[1] = dist
    if dist < 1e-9:
        return
    wxb0 = wb[1] * b2 - wb[2] * b1
    wxb1 = wb[2] * b0 - wb[0] * b2
    wxb2 = wb[0] * b1 - wb[1] * b0
    rate = 0.0
    for r in range(3):
        vrel = vg[r] + rot[r, 0] * wxb0 + rot[r, 1] * wxb1 + rot[r, 2] * wxb2 - va[r]
        rate += vrel * d[r] / dist
    out[2] = rate
    length = pp[LENGTH]
    if dist <= length:
        return
    tension = max(pp[EA] / length * (dist - length) + pp[DAMPER] * rate, 0.0)
    out[0] = tension
    f = np.empty(3)
    for r in range(3):
        f[r] = -tension * d[r] / dist
        force[r] += f[r]
    fb0 = rot[0, 0] * f[0] + rot[1, 0] * f[1] + rot[2, 0] * f[2]
    fb1 = rot[0, 1] * f[0] + rot[1, 1] * f[1] + rot[2, 1] * f[2]
    fb2 = rot[0, 2] * f[0] + rot[1, 2] * f[1] + rot[2, 2] * f[2]
    torque[0] += b1 * fb2 - b2 * fb1
    torque[1] += b2 * fb0 - b0 * fb2
    torque[2] += b0 * fb1 - b1 * fb0


class Painter:
    """The painter of a scenario: its packed vector and its state (module doc)."""

    def __init__(self, sc, boat_mass: float):
        cfg = sc.painter
        self.cfg = cfg
        self.pp = np.zeros(SIZE)
        area = math.pi * cfg.diameter ** 2 / 4
        self.pp[EA] = cfg.youngs_modulus * area
        self.pp[SHIP_PT:SHIP_PT + 3] = self.ship_point(sc)
        self.pp[BOAT_PT:BOAT_PT + 3] = self.boat_point(sc)
        self.boat_mass = boat_mass
        self.pp[ATTACHED] = 1.0 if cfg.enabled else 0.0
        self.set_length(cfg.length if cfg.length is not None else 1.0)

    @staticmethod
    def ship_point(sc) -> list:
        """Return the ship point [m, ship frame]: given, or 15 m ahead of the davit, deck edge."""
        if sc.painter.ship_point is not None:
            return list(sc.painter.ship_point)
        root = sc.boom_root()
        return [root[0] + 15.0, sc.outboard() * sc.ship.beam / 2, sc.ship.depth - sc.ship.draft]

    @staticmethod
    def boat_point(sc) -> list:
        """Return the boat point [m, boat frame]: given, or the stem at the gunwale."""
        if sc.painter.boat_point is not None:
            return list(sc.painter.boat_point)
        return [sc.boat.length / 2, 0.0, sc.boat.height / 2 + sc.boat.cg_offset]

    def set_length(self, length: float) -> None:
        """Set the unstretched length [m] and the damper that goes with it."""
        self.pp[LENGTH] = length
        k = self.pp[EA] / length
        self.pp[DAMPER] = 2 * self.cfg.damping_ratio * math.sqrt(k * self.boat_mass)

    @property
    def length(self) -> float:
        """Return the unstretched length L [m]."""
        return self.pp.item(LENGTH)

    @property
    def attached(self) -> bool:
        """Return True while the line is made fast at both ends."""
        return self.pp.item(ATTACHED) > 0.5

    def release(self) -> None:
        """Let the painter go (or part it)."""
        self.pp[ATTACHED] = 0.0


__all__ = ['painter_force', 'Painter', 'NO_PAINTER', 'SIZE', 'ATTACHED', 'LENGTH', 'EA',
           'DAMPER', 'SHIP_PT', 'BOAT_PT']
