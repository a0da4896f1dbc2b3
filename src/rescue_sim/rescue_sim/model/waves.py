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
Linear (Airy) waves: dispersion, spectra, seeded random-phase synthesis, vectorized kinematics.

Sign convention (world frame, z up, still water at z = 0): each component is

.. math::
    \eta = a \cos\theta, \quad
    \theta = k (x\cos\beta + y\sin\beta) - \omega t + \varphi

so it travels toward the direction ``beta``.

References
----------
DNV-RP-C205 (2021), sections 3.2 (Airy theory), 3.5 (spectra); Wheeler (1970) stretching.

"""
from __future__ import annotations

from dataclasses import dataclass
import math

import numpy as np

from ._jit import njit
from .constants import G, RHO_WATER
from .elementary import exp_into, sincos_into

#: The seas a scenario or a request may name (rescue_msgs/SeaState's spectrum: a test holds the
#: message's comment to this list).
SPECTRA = ('calm', 'regular', 'jonswap', 'pierson_moskowitz')
#: Range of synthesized frequencies around the peak, as multiples of omega_p.
SPECTRUM_RANGE = (0.5, 4.0)


def dispersion_k(omega: float | np.ndarray, depth: float, *, g: float = G) -> np.ndarray:
    """
    Wavenumber k [1/m] from omega^2 = g k tanh(k h) (deep water when depth = 0).

    Newton iteration from the Eckart guess; converges to machine precision in a few steps.
    """
    omega = np.asarray(omega, dtype=float)
    k_deep = omega ** 2 / g
    if depth <= 0:
        return k_deep
    k = np.where(k_deep * depth > 20.0, k_deep,
                 k_deep / np.sqrt(np.tanh(np.maximum(k_deep * depth, 1e-300))))
    for _ in range(50):
        th = np.tanh(k * depth)
        f = g * k * th - omega ** 2
        df = g * th + g * k * depth * (1.0 - th ** 2)
        step = f / df
        k = k - step
        if np.all(np.abs(step) <= 1e-15 * np.maximum(k, 1e-300)):
            break
    return k


def dispersion_omega(k: float | np.ndarray, depth: float, *, g: float = G) -> np.ndarray:
    """Angular frequency [rad/s] of wavenumber k: omega = sqrt(g k tanh(k h))."""
    k = np.asarray(k, dtype=float)
    if depth <= 0:
        return np.sqrt(g * k)
    return np.sqrt(g * k * np.tanh(k * depth))


def pierson_moskowitz(omega: np.ndarray, hs: float, tp: float) -> np.ndarray:
    """Pierson-Moskowitz spectrum [m^2 s]: S = (5/16) Hs^2 wp^4 w^-5 exp(-1.25 (wp/w)^4)."""
    omega = np.asarray(omega, dtype=float)
    wp = 2 * math.pi / tp
    with np.errstate(divide='ignore', over='ignore', invalid='ignore'):
        s = 5.0 / 16.0 * hs ** 2 * wp ** 4 * omega ** -5 * np.exp(-1.25 * (wp / omega) ** 4)
    return np.where(omega > 0, s, 0.0)


def jonswap(omega: np.ndarray, hs: float, tp: float, gamma: float = 3.3) -> np.ndarray:
    """JONSWAP [m^2 s]: A_gamma S_PM gamma^exp(-(w-wp)^2 / (2 s^2 wp^2)), DNV-RP-C205 3.5.5."""
    omega = np.asarray(omega, dtype=float)
    wp = 2 * math.pi / tp
    sigma = np.where(omega <= wp, 0.07, 0.09)
    a_gamma = 1.0 - 0.287 * math.log(gamma)
    peak = gamma ** np.exp(-((omega - wp) ** 2) / (2 * sigma ** 2 * wp ** 2))
    return a_gamma * pierson_moskowitz(omega, hs, tp) * peak


@dataclass
class WaveComponents:
    """Arrays (M,): amplitude [m], omega [rad/s], k [1/m], phase [rad], direction [rad]."""

    amplitude: np.ndarray
    omega: np.ndarray
    k: np.ndarray
    phase: np.ndarray
    direction: np.ndarray

    def __len__(self) -> int:
        return int(self.amplitude.size)

    def m0(self) -> float:
        """Zeroth spectral moment [m^2] = sum a^2 / 2."""
        return float(np.sum(self.amplitude ** 2) / 2)


def calm() -> WaveComponents:
    """No waves."""
    e = np.zeros(0)
    return WaveComponents(e, e.copy(), e.copy(), e.copy(), e.copy())


def regular(height: float, period: float, direction: float, depth: float,
            phase: float = 0.0) -> WaveComponents:
    """One Airy component of height H [m] and period T [s]."""
    omega = 2 * math.pi / period
    k = float(dispersion_k(omega, depth))
    return WaveComponents(np.array([height / 2]), np.array([omega]), np.array([k]),
                          np.array([phase]), np.array([direction]))


def irregular(spectrum: str, hs: float, tp: float, *, direction: float, depth: float,
              n: int, seed: int, gamma: float = 3.3) -> WaveComponents:
    """
    Random-phase components of a PM or JONSWAP sea: a_i = sqrt(2 S(w_i) dw).

    Frequencies are equal bins over SPECTRUM_RANGE * omega_p, each jittered uniformly
    inside its bin so the record does not repeat after 2 pi / dw; phases are uniform.
    The same seed gives the same components bit for bit (numpy PCG64).
    """
    rng = np.random.Generator(np.random.PCG64(seed))
    wp = 2 * math.pi / tp
    lo, hi = SPECTRUM_RANGE[0] * wp, SPECTRUM_RANGE[1] * wp
    dw = (hi - lo) / n
    omega = lo + (np.arange(n) + rng.uniform(0.0, 1.0, n)) * dw
    phase = rng.uniform(0.0, 2 * math.pi, n)
    if spectrum == 'jonswap':
        s = jonswap(omega, hs, tp, gamma)
    elif spectrum == 'pierson_moskowitz':
        s = pierson_moskowitz(omega, hs, tp)
    else:
        raise ValueError(f'sea.spectrum: not an irregular spectrum: {spectrum!r}')
    amp = np.sqrt(2 * s * dw)
    return WaveComponents(amp, omega, dispersion_k(omega, depth), phase,
                          np.full(n, float(direction)))


def components_from_sea(sea, height: float, period: float, seed: int) -> WaveComponents:
    """Build the component list of a scenario's ``sea`` block (H/Hs and T/Tp resolved)."""
    if sea.spectrum == 'calm' or height <= 0:
        return calm()
    if sea.spectrum == 'regular':
        return regular(height, period, sea.direction, sea.depth)
    return irregular(sea.spectrum, height, period, direction=sea.direction, depth=sea.depth,
                     n=sea.components, seed=seed, gamma=sea.gamma)


@dataclass
class WaveKinematics:
    """Water kinematics at N points: eta (N,), velocity (N, 3), acceleration (N, 3), eta' (N,)."""

    eta: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    eta_rate: np.ndarray


def half_cosine_ramp(t: float, t0: float, duration: float) -> tuple[float, float, float]:
    """
    Half-cosine ramp r = (1 - cos(pi x)) / 2, x = (t - t0) / duration, and dr/dt, d2r/dt2.

    0 before t0, 1 from t0 + duration on (and for a duration <= 0).
    """
    if duration <= 0:
        return 1.0, 0.0, 0.0
    x = (t - t0) / duration
    if x >= 1:
        return 1.0, 0.0, 0.0
    if x <= 0:
        return 0.0, 0.0, 0.0
    w = math.pi / duration
    return (0.5 * (1 - math.cos(math.pi * x)), 0.5 * w * math.sin(math.pi * x),
            0.5 * w * w * math.cos(math.pi * x))


class WaveField:
    """
    A linear sea: a component list, a depth and each component's weight in time.

    The weight of every component is the start-up ramp (1 - cos(pi t / T_r)) / 2 over
    ``ramp_time``; a field made by :meth:`blend` fades one sea's components out and another's
    in. Everything downstream sees only amplitude x weight (and the weight's rates), so a
    blended sea runs through the same compiled code as any other.

    Parameters
    ----------
    components : WaveComponents
        The component list (what rescue_msgs/SeaState carries).
    depth : float
        Water depth [m], 0 = deep water.
    ramp_time : float
        Amplitudes ramp in as (1 - cos(pi t / T_r)) / 2 over ``ramp_time`` [s].

    """

    def __init__(self, components: WaveComponents, depth: float = 0.0, ramp_time: float = 0.0,
                 *, rho: float = RHO_WATER, g: float = G):
        self.components = components
        self.depth = float(depth)
        self.ramp_time = float(ramp_time)
        self.rho = rho
        self.g = g
        c = components
        self._kx = c.k * np.cos(c.direction)
        self._ky = c.k * np.sin(c.direction)
        self._max_eta = float(np.sum(np.abs(c.amplitude)))
        self._cos = np.cos(c.direction)
        self._sin = np.sin(c.direction)
        self._blend: tuple | None = None      # (old field, new field, t0, duration)
        m = len(c)
        self._full = (np.ones(m), np.zeros(m), np.zeros(m))

    @classmethod
    def blend(cls, old: 'WaveField', new: 'WaveField', t0: float,
              duration: float) -> 'WaveField':
        """
        Return (1 - r) old + r new, r the half-cosine ramp from t0 over ``duration`` [s].

        The components of both seas, in that order, each weighted by its own sea's weight
        times (1 - r) or r: a blend is linear in its components. The depth is the new sea's.
        """
        a, b = old.components, new.components
        comps = WaveComponents(*(np.concatenate([getattr(a, f), getattr(b, f)])
                                 for f in ('amplitude', 'omega', 'k', 'phase', 'direction')))
        field = cls(comps, new.depth, 0.0, rho=new.rho, g=new.g)
        field._blend = (old, new, float(t0), float(duration))
        return field

    def weights(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Return each component's weight at t and its first two time derivatives, (M,) each."""
        if self._blend is None:
            if t >= self.ramp_time:           # ramped in: the same arrays every time
                return self._full
            r, r1, r2 = half_cosine_ramp(t, 0.0, self.ramp_time)
            m = len(self.components)
            return np.full(m, r), np.full(m, r1), np.full(m, r2)
        old, new, t0, duration = self._blend
        r, r1, r2 = half_cosine_ramp(t, t0, duration)
        wa, wa1, wa2 = old.weights(t)
        wb, wb1, wb2 = new.weights(t)
        # Product rule for (1 - r) w_old and r w_new.
        return (np.concatenate([(1 - r) * wa, r * wb]),
                np.concatenate([(1 - r) * wa1 - r1 * wa, r * wb1 + r1 * wb]),
                np.concatenate([(1 - r) * wa2 - 2 * r1 * wa1 - r2 * wa,
                                r * wb2 + 2 * r1 * wb1 + r2 * wb]))

    def amplitudes(self, t: float) -> np.ndarray:
        """Return amplitude * weight at t: the components' own array once ramped in."""
        w = self.weights(t)
        return self.components.amplitude if w is self._full else self.components.amplitude * w[0]

    def kernel_arrays(self, t: float) -> tuple:
        """(amplitude * weight, omega, kx, ky, k, cos dir, sin dir, phase) for compiled code."""
        c = self.components
        return (self.amplitudes(t), c.omega, self._kx, self._ky, c.k, self._cos, self._sin,
                c.phase)

    def max_elevation(self) -> float:
        """Upper bound of the surface elevation [m]: the sum of the amplitudes."""
        return self._max_eta

    def elevation(self, x: np.ndarray, y: np.ndarray, t: float) -> np.ndarray:
        """Surface elevation eta [m] at world (x, y) arrays, shape of x (:func:`wave_eta`)."""
        x = np.asarray(x, dtype=float)
        yb = np.broadcast_to(np.asarray(y, dtype=float), x.shape)
        amp, omega, kx, ky, _, _, _, phase = self.kernel_arrays(t)
        out = np.empty(x.shape)
        for i in np.ndindex(x.shape):
            out[i] = wave_eta(float(x[i]), float(yb[i]), t, amp, omega, kx, ky, phase)
        return out

    def kinematics(self, points: np.ndarray, t: float) -> WaveKinematics:
        """
        Water velocity and acceleration, elevation and its rate at world points (N, 3).

        The compiled law the boat's loads use (:func:`wave_points`): points above the local
        surface get the surface values (Wheeler stretching maps the instantaneous surface to
        z = 0: z' = (z - eta) h / (h + eta), deep: z' = z - eta).
        """
        pts = np.atleast_2d(np.asarray(points, dtype=float))
        n = pts.shape[0]
        amp, omega, kx, ky, k, cb, sb, phase = self.kernel_arrays(t)
        m = amp.size
        res = np.empty((n, 8))
        coef = np.empty((WAVE_COEF_ROWS, m))
        wave_coefficients(amp, omega, k, cb, sb, self.depth, coef)
        theta = (kx[:, None] * pts[None, :, 0] + ky[:, None] * pts[None, :, 1]
                 - omega[:, None] * t + phase[:, None])
        wave_points(np.ascontiguousarray(pts[:, 2]), np.cos(theta), np.sin(theta), np.zeros(n),
                    np.zeros(m), amp, omega, k, coef, self.depth, res)
        return WaveKinematics(res[:, 0].copy(), res[:, 2:5].copy(), res[:, 5:8].copy(),
                              res[:, 1].copy())


@njit(cache=True)
def wave_eta(x, y, t, amp, omega, kx, ky, phase):
    """Surface elevation at one point (waves.py): sum a cos(k . x - w t + phase)."""
    eta = 0.0
    for j in range(amp.shape[0]):
        eta += amp[j] * math.cos(kx[j] * x + ky[j] * y - omega[j] * t + phase[j])
    return eta


#: Below this phase shift [rad] cos and sin are their Taylor series to d^8, d^9 (error
#: below 1e-16), in :func:`wave_points`.
SMALL_ANGLE = 0.05
_C6, _C12, _C20, _C30, _C42, _C56, _C72 = (1 / 6, 1 / 12, 1 / 20, 1 / 30, 1 / 42, 1 / 56,
                                           1 / 72)


#: Rows of :func:`wave_coefficients`: a w cos(dir), a w sin(dir), a w, a w^2 cos(dir),
#: a w^2 sin(dir), a w^2, exp(-2 k h) (0 in deep water), 1 / (1 - exp(-2 k h)).
WAVE_COEF_ROWS = 8
#: Beyond this k h a component counts as in deep water (exp(-2 k h) below 1e-300).
DEEP_KH = 345.0


@njit(cache=True)
def wave_coefficients(amp, omega, k, cb, sb, depth, out):
    """
    Fill out (WAVE_COEF_ROWS, M) with each component's factors of :func:`wave_points`.

    Amplitude x omega (x direction cosines) for the velocities, x omega^2 for the
    accelerations, and the finite-depth factors: cosh k(z+h) / sinh kh =
    (e^{kz} + e^{-2kh} e^{-kz}) / (1 - e^{-2kh}) (DNV-RP-C205 3.2.2).
    """
    for j in range(amp.shape[0]):
        aw = amp[j] * omega[j]
        aw2 = aw * omega[j]
        out[0, j] = aw * cb[j]
        out[1, j] = aw * sb[j]
        out[2, j] = aw
        out[3, j] = aw2 * cb[j]
        out[4, j] = aw2 * sb[j]
        out[5, j] = aw2
        kh = k[j] * depth
        e2 = math.exp(-2 * kh) if depth > 0 and kh < DEEP_KH else 0.0
        out[6, j] = e2
        out[7, j] = 1.0 / (1.0 - e2)


@njit(cache=True)
def wave_points(z, ec, es, shift, gamma, amp, omega, k, coef, depth, out):
    """
    Elevation, its rate and Wheeler-stretched kinematics at n points (see waves.py).

    The phase of component j at point i is that of a nearby point, its cosine and sine in
    ec[j, i], es[j, i] (M, n), advanced by shift[i] * gamma[j] (small: a wet centroid above
    its column's bottom point). coef: :func:`wave_coefficients`. out (n, 8): eta, eta_rate,
    vx, vy, vz, ax, ay, az. The loops run over the points innermost: each point's sums add the
    components in order (the same numbers as one point at a time) and the compiler
    vectorizes across the points.
    """
    n = z.shape[0]
    m = amp.shape[0]
    c, s = np.empty(m * n), np.empty(m * n)      # cosine and sine at the point (j-major)
    kz, ekz = np.empty(m * n), np.empty(m * n)
    acc = np.empty(8 * n)                         # the sums, out's columns one after another
    g_max = 0.0
    for j in range(m):
        g_max = max(g_max, abs(gamma[j]))
    for j in range(m):                            # branch-free, so it vectorizes
        for i in range(n):
            d = shift[i] * gamma[j]
            d2 = d * d
            cd = 1 - d2 * 0.5 * (1 - d2 * _C12 * (1 - d2 * _C30 * (1 - d2 * _C56)))
            sd = d * (1 - d2 * _C6 * (1 - d2 * _C20 * (1 - d2 * _C42 * (1 - d2 * _C72))))
            p = j * n + i
            c[p] = ec[j, i] * cd - es[j, i] * sd
            s[p] = es[j, i] * cd + ec[j, i] * sd
    for i in range(n):                            # shifts beyond the series: libm
        if not abs(shift[i]) * g_max < SMALL_ANGLE:
            for j in range(m):
                d = shift[i] * gamma[j]
                cd, sd = math.cos(d), math.sin(d)
                p = j * n + i
                c[p] = ec[j, i] * cd - es[j, i] * sd
                s[p] = es[j, i] * cd + ec[j, i] * sd
    for r in range(8 * n):
        acc[r] = 0.0
    for j in range(m):
        aj, rj = amp[j], coef[2, j]
        for i in range(n):
            acc[i] += aj * c[j * n + i]
            acc[n + i] += rj * s[j * n + i]
    zs = np.empty(n)
    for i in range(n):
        eta = acc[i]
        if depth > 0:
            zi = (z[i] - eta) * depth / max(depth + eta, 1e-6)
        else:
            zi = z[i] - eta
        zs[i] = zi if zi < 0.0 else 0.0
    for j in range(m):
        for i in range(n):
            kz[j * n + i] = k[j] * zs[i]
    exp_into(kz, ekz)
    for j in range(m):
        c0, c1, c2, c3, c4, c5 = coef[0, j], coef[1, j], coef[2, j], coef[3, j], coef[4, j], \
            coef[5, j]
        e2, inv = coef[6, j], coef[7, j]
        # Deep water (coef row 6 is 0): the numbers of the general loop below with ebot = 0,
        # without its division (1.6 x faster).
        if e2 == 0.0:
            for i in range(n):
                p = j * n + i
                ez = ekz[p]
                fcc = ez * c[p]
                fcs = ez * s[p]
                acc[2 * n + i] += fcc * c0
                acc[3 * n + i] += fcc * c1
                acc[4 * n + i] += fcs * c2
                acc[5 * n + i] += fcs * c3
                acc[6 * n + i] += fcs * c4
                acc[7 * n + i] -= fcc * c5
        else:
            for i in range(n):                    # e^{-k(z+2h)} = e^{-2kh} / e^{kz}
                p = j * n + i
                ez = ekz[p]
                ebot = e2 / ez
                fc = (ez + ebot) * inv
                fs = (ez - ebot) * inv
                fcc = fc * c[p]
                fcs = fc * s[p]
                acc[2 * n + i] += fcc * c0
                acc[3 * n + i] += fcc * c1
                acc[4 * n + i] += fs * s[p] * c2
                acc[5 * n + i] += fcs * c3
                acc[6 * n + i] += fcs * c4
                acc[7 * n + i] -= fs * c[p] * c5
    for i in range(n):
        for r in range(8):
            out[i, r] = acc[r * n + i]


@njit(cache=True)
def grid_phases(r_g, rot, cols, keel_z, t, omega, kx, ky, phase, ec, es, gamma):
    """
    Put the cosine and sine of each component's phase at each column's bottom point in ec, es.

    ec, es: (M, columns), component-major. The bottom point of column i is
    r_G + R (a_i, b_i, keel_z), so its phase is theta_0 + a_i alpha + b_i beta with
    alpha = k . R e_x and beta = k . R e_y (horizontal parts): theta_0 once per component,
    then two multiply-adds a column, and one vectorized sincos of all of them
    (elementary.sincos_into). gamma (M) receives k . R e_z, the phase per metre along the
    boat's z axis.
    """
    nc = cols.shape[0]
    m = omega.shape[0]
    bx = r_g[0] + rot[0, 2] * keel_z
    by = r_g[1] + rot[1, 2] * keel_z
    theta = np.empty(m * nc)
    for j in range(m):
        t0 = kx[j] * bx + ky[j] * by - omega[j] * t + phase[j]
        al = kx[j] * rot[0, 0] + ky[j] * rot[1, 0]
        be = kx[j] * rot[0, 1] + ky[j] * rot[1, 1]
        gamma[j] = kx[j] * rot[0, 2] + ky[j] * rot[1, 2]
        for i in range(nc):
            theta[j * nc + i] = t0 + cols[i, 0] * al + cols[i, 1] * be
    sincos_into(theta, ec.reshape(m * nc), es.reshape(m * nc))


__all__ = ['SPECTRA', 'dispersion_k', 'dispersion_omega', 'pierson_moskowitz', 'jonswap',
           'wave_eta',
           'wave_points', 'wave_coefficients', 'grid_phases', 'WAVE_COEF_ROWS',
           'WaveComponents', 'WaveField', 'WaveKinematics', 'calm', 'regular', 'irregular',
           'components_from_sea', 'half_cosine_ramp']
