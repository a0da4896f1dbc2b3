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
Ship motion in waves from closed-form response amplitude operators (RAOs), any heading.

Why RAOs and not a time-domain ship model: the ship is 3,800 times heavier than the boat,
so the boat's loads do not move it; its motion is prescribed (Kane's rheonomic terms). A
linear RAO per component is exact for a linear sea, cheap (one complex sum per degree of
freedom), deterministic, and lets any node rebuild the same motion from the component list.

Degrees of freedom about the origin of the ``world`` frame (midship on the waterline):

- surge, sway: the water particle's horizontal excursion at half draft,
  :math:`X = i a e^{-kT/2}` along the wave direction (the ship follows long waves);
- heave: box-hull strip estimate, Froude-Krylov on the bottom over a 1-DOF oscillator,
  :math:`H_3 = C_{33} e^{-kT} s(k_x L/2) s(k_y B/2)
  / (C_{33} - \omega^2 M_{33} + i\omega B_{33})`
  with s(x) = sin x / x, so H_3 -> 1 as omega -> 0 (Jensen, Mansour & Olsen 2004, simplified);
- roll: effective-slope model :math:`\ddot\phi + 2\zeta\omega_4\dot\phi + \omega_4^2\phi
  = \omega_4^2 \gamma\, \partial\eta/\partial y` (positive roll lifts the port side);
- pitch: the same with the longitudinal slope, weighted over the length
  (3 (sin s - s cos s) / s^3, s = k_x L / 2), natural frequency that of heave;
- yaw: not modelled (zero): there is no closed form of the same standing, and it is small
  in beam seas, the paper's case.

Static list and trim (``ship.list``, heel to port positive, so roll = -list; ``ship.trim``,
by the head positive, so pitch = +trim) are added to the wave-induced angles, and headway
``ship.speed`` U moves the origin ahead, x = U t. The ship meets each component at the
encounter frequency w_e = w - k U cos(beta) (beta the direction the waves travel, from +x):
the RAOs' dynamics are evaluated at w_e and the kernel's phases run at w_e, which is the
phase of the wave at the moving origin.

The roll natural period is the IMO IS Code's :math:`T_\phi = 2 C B / \sqrt{GM}`,
:math:`C = 0.373 + 0.023 B/d - 0.043 L_{wl}/100`, unless the scenario gives it.
"""
from __future__ import annotations

from dataclasses import dataclass
import math
from typing import NamedTuple

import numpy as np

from ._jit import njit
from .constants import G, RHO_WATER
from .elementary import sincos_into
from .params import pack_fields
from .rotations import cross, cross_into
from .waves import WaveField


def imo_roll_period(beam: float, draft: float, length_waterline: float, gm: float) -> float:
    """IMO IS Code 2008 roll period [s]: T = 2 C B / sqrt(GM)."""
    c = 0.373 + 0.023 * beam / draft - 0.043 * length_waterline / 100.0
    return 2 * c * beam / math.sqrt(gm)


def _sinc(x: np.ndarray) -> np.ndarray:
    return np.sinc(np.asarray(x) / math.pi)


def _pitch_weight(s: np.ndarray) -> np.ndarray:
    s = np.asarray(s, dtype=float)
    out = np.ones_like(s)
    big = np.abs(s) > 1e-3
    sb = s[big]
    out[big] = 3 * (np.sin(sb) - sb * np.cos(sb)) / sb ** 3
    out[~big] = 1 - s[~big] ** 2 / 10
    return out


def rotation_zyx(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """Rotation matrix R = Rz(yaw) Ry(pitch) Rx(roll), ship frame -> world."""
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    return np.array([
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ])


#: Where :func:`ship_state_kernel`'s rows (7, 3) hold the ship's Euler angles (module doc).
EULER_ROW = 5


@dataclass
class ShipState:
    """
    Ship pose and motion at one instant, all in the world frame.

    position, velocity, acceleration: of the ship origin [m, m/s, m/s^2];
    rotation: (3, 3) ship -> world; omega, alpha: angular velocity and acceleration
    [rad/s, rad/s^2]; euler: (roll, pitch, yaw) [rad].
    """

    position: np.ndarray
    rotation: np.ndarray
    velocity: np.ndarray
    omega: np.ndarray
    acceleration: np.ndarray
    alpha: np.ndarray
    euler: np.ndarray
    packed: np.ndarray | None = None      # the rows the fields are views of (from_rows)

    @classmethod
    def from_rows(cls, rows: np.ndarray, rotation: np.ndarray) -> 'ShipState':
        """Build the state held in :func:`ship_state_kernel`'s rows (7, 3), as views of them."""
        return cls(rows[0], rotation, rows[1], rows[3], rows[2], rows[4], rows[EULER_ROW], rows)

    def rows(self) -> np.ndarray:
        """Return the state laid out as :func:`ship_state_kernel`'s 7 x 3 (last one unused)."""
        if self.packed is not None:
            return self.packed
        return np.array([self.position, self.velocity, self.acceleration, self.omega,
                         self.alpha, self.euler, np.zeros(3)])

    def points(self, r_ship: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """
        Position, velocity, acceleration (world) of ship-fixed points r_ship (N, 3).

        v = v_O + w x r, a = a_O + alpha x r + w x (w x r) with r = R r_ship.
        """
        r = np.atleast_2d(r_ship) @ self.rotation.T
        w = self.omega
        v = self.velocity + cross(w, r)
        a = self.acceleration + cross(self.alpha, r) + cross(w, cross(w, r))
        return self.position + r, v, a


class ShipRao(NamedTuple):
    """
    What :func:`ship_state_kernel` reads: response amplitudes and component weights at t.

    The layout of the plain tuple ShipMotion.kernel_arrays hands the compiled code (numba
    types a plain tuple in half a namedtuple's time).

    amp_re, amp_im (6, M): complex response amplitudes (surge, sway, heave [m], roll, pitch,
    yaw [rad]); omega (M,) [rad/s]: the encounter frequencies; r, r1, r2 (M,): each
    component's weight and its rates; static (3,): roll and pitch offsets [rad] (list, trim)
    and the headway [m/s].
    """

    amp_re: np.ndarray
    amp_im: np.ndarray
    omega: np.ndarray
    r: np.ndarray
    r1: np.ndarray
    r2: np.ndarray
    static: np.ndarray


class ShipMotion:
    """
    Prescribed ship motion: RAOs applied to a wave field's components.

    Parameters
    ----------
    ship : ShipConfig
        Table 2 of the paper plus GM and damping (scenario ``ship`` block).
    displacement : float
        Mass [kg].
    waves : WaveField
        The sea; its ramp applies to the ship too.

    """

    def __init__(self, ship, displacement: float, waves: WaveField, *,
                 rho: float = RHO_WATER, g: float = G):
        self.cfg = ship
        self.waves = waves
        self.fixed = ship.motion == 'fixed'
        self.roll_period = (ship.roll_period if ship.roll_period is not None else
                            imo_roll_period(ship.beam, ship.draft, ship.length_waterline,
                                            ship.gm))
        self.omega_roll = 2 * math.pi / self.roll_period
        awp = ship.waterplane_coefficient * ship.length_waterline * ship.beam
        self.c33 = rho * g * awp
        self.m33 = 2.0 * displacement        # displacement plus heave added mass of about 1x
        self.omega_heave = math.sqrt(self.c33 / self.m33)
        self.speed = ship.speed
        self.static = np.array([-ship.list, ship.trim, ship.speed])
        self._amplitudes = self._response_amplitudes()
        self._amp_re = np.ascontiguousarray(self._amplitudes.real)
        self._amp_im = np.ascontiguousarray(self._amplitudes.imag)
        self._cache: tuple | None = None       # (t, ShipState) or (t, None, rows, rotation)
        self._rao_held: tuple | None = None    # (the weights, their ShipRao)
        self._buffer_held: tuple | None = None  # (a ShipRao, it packed: buffer, starts)

    def raos(self, omega: np.ndarray, k: np.ndarray, direction: np.ndarray) -> np.ndarray:
        """
        Complex RAOs (6, M) per unit wave amplitude at the origin (rotations per metre).

        Rows: surge, sway, heave [m/m], roll, pitch, yaw [rad/m].
        """
        s = self.cfg
        k = np.asarray(k, dtype=float)
        cb, sb = np.cos(direction), np.sin(direction)
        omega = self.encounter(np.asarray(omega, dtype=float), k, direction)
        kx, ky = k * cb, k * sb
        out = np.zeros((6,) + omega.shape, dtype=complex)
        horiz = 1j * np.exp(-k * s.draft / 2)
        out[0] = horiz * cb * _sinc(kx * s.length_waterline / 2)
        out[1] = horiz * sb * _sinc(kx * s.length_waterline / 2)
        b33 = 2 * s.heave_damping * math.sqrt(self.c33 * self.m33)
        exc = (self.c33 * np.exp(-k * s.draft) * _sinc(kx * s.length_waterline / 2)
               * _sinc(ky * s.beam / 2))
        out[2] = exc / (self.c33 - omega ** 2 * self.m33 + 1j * omega * b33)
        w4 = self.omega_roll
        dyn4 = w4 ** 2 / (w4 ** 2 - omega ** 2 + 2j * s.roll_damping * w4 * omega)
        out[3] = s.roll_slope_factor * 1j * ky * _sinc(ky * s.beam / 2) * dyn4
        w5 = self.omega_heave
        dyn5 = w5 ** 2 / (w5 ** 2 - omega ** 2 + 2j * s.pitch_damping * w5 * omega)
        out[4] = -1j * kx * _pitch_weight(kx * s.length_waterline / 2) * dyn5
        return out

    def encounter(self, omega: np.ndarray, k: np.ndarray, direction: np.ndarray) -> np.ndarray:
        """Return the encounter frequencies w_e = w - k U cos(beta) [rad/s] (module doc)."""
        return omega - k * self.speed * np.cos(direction)

    def _response_amplitudes(self) -> np.ndarray:
        c = self.waves.components
        if self.fixed or len(c) == 0:
            self._columns = np.zeros(0, dtype=np.int64)
            self._omega_e = np.zeros(0)
            return np.zeros((6, 0), dtype=complex)
        self._columns = np.arange(len(c))
        self._omega_e = self.encounter(c.omega, c.k, c.direction)
        return self.raos(c.omega, c.k, c.direction) * (c.amplitude * np.exp(1j * c.phase))

    @classmethod
    def blend(cls, old: 'ShipMotion', new: 'ShipMotion', field: WaveField) -> 'ShipMotion':
        """
        Return the motion in the blended sea ``field`` (WaveField.blend of old's and new's seas).

        Each ship's response to its own components, weighted as the field weights them: the
        RAO sum is linear, so this is the blend of the two motions, and its rates carry the
        blend's (the boom root is stiff and feels any mismatch).
        """
        ship = cls.__new__(cls)
        ship.__dict__.update(new.__dict__)
        ship.waves = field
        n_old = len(old.waves.components)
        ship._amplitudes = np.concatenate([old._amplitudes, new._amplitudes], axis=1)
        ship._columns = np.concatenate([old._columns, n_old + new._columns])
        ship._omega_e = np.concatenate([old._omega_e, new._omega_e])
        ship._amp_re = np.ascontiguousarray(ship._amplitudes.real)
        ship._amp_im = np.ascontiguousarray(ship._amplitudes.imag)
        ship._cache = None
        ship._rao_held = None
        ship._buffer_held = None
        return ship

    def state(self, t: float) -> ShipState:
        """Return the ship's pose and motion at time t [s] (the last one is cached)."""
        cache = self._cache
        if cache is not None and cache[0] == t:
            if cache[1] is None:               # remembered rows, not yet a ShipState
                self._cache = cache = (t, ShipState.from_rows(cache[2].copy(),
                                                              cache[3].copy()))
            return cache[1]
        rows = np.empty((7, 3))
        rot = np.empty((3, 3))
        ship_state_kernel(t, self.kernel_arrays(t), rows, rot)
        st = ShipState.from_rows(rows, rot)
        self._cache = (t, st)
        return st

    def kernel_arrays(self, t: float) -> tuple:
        """Return the :class:`ShipRao` fields (a plain tuple) of :func:`ship_state_kernel` at t."""
        cols = self._columns
        weights = self.waves.weights(t)
        held = self._rao_held
        if held is not None and held[0] is weights:  # a ramped-in sea: the same arrays
            return held[1]
        w, w1, w2 = weights
        if cols.size == w.size:               # this ship responds to every component
            rao = (self._amp_re, self._amp_im, self._omega_e, w, w1, w2, self.static)
        else:
            rao = (self._amp_re, self._amp_im, self._omega_e, w[cols], w1[cols], w2[cols],
                   self.static)
        self._rao_held = (weights, rao)
        return rao

    def kernel_buffer(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Return the :class:`ShipRao` fields at t packed (params.pack_fields; rao_views)."""
        rao = self.kernel_arrays(t)
        held = self._buffer_held
        if held is None or held[0] is not rao:
            self._buffer_held = held = (rao, *pack_fields(rao))
        return held[1], held[2]

    def remember(self, t: float, rows: np.ndarray, rot: np.ndarray) -> None:
        """
        Cache the state at t that compiled code found with ship_state_kernel in rows, rot.

        They are that code's own arrays, held as they are (copied only if the state is asked
        for): the caller :meth:`forget` s before it writes them again.
        """
        self._cache = (t, None, rows, rot)

    def forget(self) -> None:
        """Drop the cached state (compiled code is about to write the arrays remembered)."""
        self._cache = None


@njit(cache=True)
def rao_views(buf, at):
    """Return the :class:`ShipRao` tuple packed in ``buf`` (ShipMotion.kernel_buffer), as views."""
    m = at[3] - at[2]
    return (buf[at[0]:at[1]].reshape((6, m)), buf[at[1]:at[2]].reshape((6, m)),
            buf[at[2]:at[3]], buf[at[3]:at[4]], buf[at[4]:at[5]], buf[at[5]:at[6]],
            buf[at[6]:at[7]])


@njit(cache=True)
def ship_point_kernel(ship_rows, ship_rot, r_ship, pos, vel):
    """
    Put the world position and velocity of the ship-fixed point r_ship into pos, vel (3).

    p = O + R r, v = v_O + w x (R r) (ShipState.points, compiled); ship_rows, ship_rot: the
    ship's state as :func:`ship_state_kernel` gives it.
    """
    arm = np.empty(3)
    for r in range(3):
        arm[r] = ship_rot[r, 0] * r_ship[0] + ship_rot[r, 1] * r_ship[1] \
            + ship_rot[r, 2] * r_ship[2]
    cross_into(ship_rows[3], arm, vel)
    for r in range(3):
        pos[r] = ship_rows[0, r] + arm[r]
        vel[r] += ship_rows[1, r]


@njit(cache=True)
def ship_state_kernel(t, rao, rows, rot):
    """
    Put the ship's pose and motion at t from its RAO sums (module doc) into rows, rot.

    rao: a :class:`ShipRao`: response amplitudes and each component's weight (start-up ramp,
    sea blend) with its rates: x = sum r_j x_j, so x' = sum r_j x_j' +
    r_j' x_j and x'' = sum r_j x_j'' + 2 r_j' x_j' + r_j'' x_j. rows (7, 3) receives position,
    velocity, acceleration, angular velocity, angular acceleration, Euler angles (roll, pitch,
    yaw); rot (3, 3) the rotation ship -> world. A ship without response (motion ``fixed``)
    has M = 0 columns. The static list, trim and headway (rao.static) are added last.
    """
    amp_re, amp_im, omega, r, r1, r2, static = rao
    m = amp_re.shape[1]
    x = np.zeros(6)
    xd = np.zeros(6)
    xdd = np.zeros(6)
    wt = np.empty(m)
    cwt = np.empty(m)
    swt = np.empty(m)
    for j in range(m):
        wt[j] = omega[j] * t
    sincos_into(wt, cwt, swt)
    for j in range(m):
        c, s = cwt[j], swt[j]
        w = omega[j]
        for d in range(6):
            # Re(A e^{-i w t}), Re(-i w A e^{-i w t}), Re(-w^2 A e^{-i w t}).
            re = amp_re[d, j] * c + amp_im[d, j] * s
            im = amp_im[d, j] * c - amp_re[d, j] * s
            x[d] += r[j] * re
            xd[d] += r[j] * w * im + r1[j] * re
            xdd[d] += -r[j] * w * w * re + 2 * r1[j] * w * im + r2[j] * re
    x[0] += static[2] * t
    xd[0] += static[2]
    x[3] += static[0]
    x[4] += static[1]
    roll, pitch, yaw = x[3], x[4], x[5]
    rd, pd, yd = xd[3], xd[4], xd[5]
    rdd, pdd, ydd = xdd[3], xdd[4], xdd[5]
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    rot[0, 0], rot[0, 1], rot[0, 2] = cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr
    rot[1, 0], rot[1, 1], rot[1, 2] = sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr
    rot[2, 0], rot[2, 1], rot[2, 2] = -sp, cp * sr, cp * cr
    # omega = yd e_z + pd e_y' + rd e_x'' (e_y' = Rz e_y, e_x'' = Rz Ry e_x).
    eyz = np.array([-sy, cy, 0.0])
    exzy = np.array([cy * cp, sy * cp, -sp])
    wzy = np.array([pd * eyz[0], pd * eyz[1], yd])
    ez_x_ey = np.array([-cy, -sy, 0.0])            # e_z x e_y'
    tmp = np.empty(3)
    cross_into(wzy, exzy, tmp)
    for k in range(3):
        rows[0, k] = x[k]
        rows[1, k] = xd[k]
        rows[2, k] = xdd[k]
        rows[3, k] = wzy[k] + rd * exzy[k]
        rows[4, k] = pdd * eyz[k] + pd * yd * ez_x_ey[k] + rdd * exzy[k] + rd * tmp[k]
        rows[5, k] = x[3 + k]
    rows[4, 2] += ydd


__all__ = ['ShipMotion', 'ShipState', 'imo_roll_period', 'rotation_zyx', 'ship_state_kernel',
           'ship_point_kernel', 'ShipRao', 'EULER_ROW', 'rao_views']
