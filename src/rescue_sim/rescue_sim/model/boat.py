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
The rescue boat in air and water: hull geometry, buoyancy, drag, lift, added mass, wave loads.

The hull is a box L x B x H (Table 1) split into Gauss-Legendre columns (``boat.hull_columns``).
Each column is clipped against the local wave surface along the boat's z axis; its submerged
volume gives a buoyancy rho g V at the submerged centroid (strip hydrostatics and Froude-Krylov
on the local surface, shared/reference/physics.md section 5). Gauss points make the waterplane
area and its second moment exact, so the restoring stiffness of the box (GM = KB + BM - KG)
emerges from the geometry instead of being a constant.

Loads on the boat, all in this module, written once in :func:`hydro_kernel` (compiled):

- buoyancy: per column, rho g A s ez_world at the wet centroid;
- drag: per column and body axis, -1/2 rho C_D A_k f |v_k| v_k, water on the wet fraction,
  air on the dry one, v relative to the fluid at the column's centroid;
- lift: on the wet bottom, rho C_L A_z f (-v_z) |v_h| perpendicular to v (flat plate,
  1/2 rho C_L A |v|^2 sin 2 alpha);
- wave inertia (Morison): (rho V_h + A) a_fluid on the horizontal, A_33 a_z vertically (the
  vertical Froude-Krylov part is already in the local-surface buoyancy);
- water entry (von Karman): -dA/dt v_rel while the wetted added mass grows;
- propulsion: thrust T f_w (cos d, -sin d, 0) (boat frame) at the propeller, steering d > 0
  turning the bow to port; the wetted fraction f_w stands for the propeller's immersion.

Added mass is diagonal in the boat frame and scales with the wetted fraction f_w of the design
draft (full at half the draft). Defaults (strip theory for a flat box of draft T): surge
0.05 m, sway rho pi T^2 L / 2, heave 0.8 rho B T L (Faltinsen), roll 0.1 I_xx, pitch and yaw
from heave and sway with L^2 / 12.
"""
from __future__ import annotations

from dataclasses import dataclass
import math
from typing import NamedTuple

import numpy as np

from ._jit import njit
from .constants import G, RHO_AIR, RHO_WATER
from .rotations import cross_into
from .waves import (grid_phases, WAVE_COEF_ROWS, wave_coefficients, wave_eta, wave_points,
                    WaveField)

#: The propeller input of a boat without thrust (Water.propeller).
NO_THRUST = np.zeros(5)
#: Dry-to-wet smoothing depth of the plan area [m].
PLAN_WET_DEPTH = 0.05


@dataclass
class Hull:
    """
    Box-hull discretization in the boat frame (origin at the CG).

    columns: (C, 2) column x, y [m]; area: (C,) plan area of each column [m^2];
    keel_z: keel height relative to the CG [m] (negative); height: hull height [m];
    design_draft: draft that displaces the boat's mass in calm water [m].
    """

    columns: np.ndarray
    area: np.ndarray
    keel_z: float
    height: float
    length: float
    beam: float
    design_draft: float
    cross_section_areas: np.ndarray
    added_mass: np.ndarray

    @classmethod
    def from_config(cls, boat, kg: float, *, rho: float = RHO_WATER) -> 'Hull':
        """Build the hull of a scenario ``boat`` block; kg = CG above keel [m]."""
        nx, ny = boat.hull_columns
        gx, wx = np.polynomial.legendre.leggauss(nx)
        gy, wy = np.polynomial.legendre.leggauss(ny)
        xx, yy = np.meshgrid(gx * boat.length / 2, gy * boat.beam / 2, indexing='ij')
        area = np.outer(wx, wy).ravel() * boat.length * boat.beam / 4
        draft = boat.mass / (rho * boat.length * boat.beam)
        if boat.added_mass is not None:
            added = np.asarray(boat.added_mass, dtype=float)
        else:
            heave = 0.8 * rho * boat.beam * draft * boat.length
            sway = rho * np.pi * draft ** 2 * boat.length / 2
            added = np.array([0.05 * boat.mass, sway, heave, 0.1 * boat.inertia[0],
                              heave * boat.length ** 2 / 12, sway * boat.length ** 2 / 12])
        return cls(np.column_stack([xx.ravel(), yy.ravel()]), area, -kg, boat.height,
                   boat.length, boat.beam, draft, np.asarray(boat.cross_section_areas, float),
                   added)

    def hydrostatic_gm(self) -> float:
        """GM [m] of the box at its design draft: KB + BM - KG, BM = B^2 / (12 T)."""
        t = self.design_draft
        return t / 2 + self.beam ** 2 / (12 * t) + self.keel_z


@dataclass
class HydroLoads:
    """
    Loads of air and water on the boat.

    force: (3,) world [N] at the CG; torque: (3,) boat frame [N m] about the CG;
    added_mass: (6,) boat frame diagonal, already scaled by the wetted fraction;
    buoyancy: vertical buoyancy [N]; volume: submerged volume [m^3];
    keel_clearance: smallest keel height above the local surface [m] (< 0 when wet).
    """

    force: np.ndarray
    torque: np.ndarray
    added_mass: np.ndarray
    buoyancy: float
    volume: float
    keel_clearance: float
    wet_fraction: float


def hydro_loads(hull: Hull, boat, r_g: np.ndarray, rot: np.ndarray, v_g: np.ndarray,
                omega_b: np.ndarray, waves: WaveField, t: float, *, rho_w: float = RHO_WATER,
                rho_a: float = RHO_AIR, g: float = G) -> HydroLoads:
    """
    Return the loads of air and water on the boat at one instant (:func:`hydro_kernel`).

    r_g, v_g: CG position [m] and velocity [m/s], world; rot: boat -> world rotation;
    omega_b: body angular velocity [rad/s], boat frame; waves: the sea; t: time [s].
    """
    out = np.empty(16)
    hydro_kernel(np.ascontiguousarray(r_g, dtype=float), np.ascontiguousarray(rot, dtype=float),
                 np.ascontiguousarray(v_g, dtype=float),
                 np.ascontiguousarray(omega_b, dtype=float),
                 kernel_inputs(hull, boat, waves, t, rho_w, rho_a, g), out)
    return loads_from_array(out)


class Water(NamedTuple):
    """
    What :func:`hydro_kernel` reads besides the boat's state: hull, coefficients, the sea at t.

    The layout of the plain tuple :func:`kernel_inputs` hands the compiled code (numba types
    a plain tuple in half a namedtuple's time, every outer step). cols (C, 2), area (C,):
    Gauss columns (x, y, boat frame) and their plan areas; geo, coef:
    the layouts of :func:`hydro_kernel`'s doc; amp ... phase (M,): the components (amplitude
    already weighted, omega, kx, ky, k, cos and sin of the direction, phase); depth [m]; t [s];
    max_eta: a bound of the surface elevation [m].
    """

    cols: np.ndarray
    area: np.ndarray
    geo: np.ndarray
    coef: np.ndarray
    amp: np.ndarray
    omega: np.ndarray
    kx: np.ndarray
    ky: np.ndarray
    k: np.ndarray
    cb: np.ndarray
    sb: np.ndarray
    phase: np.ndarray
    depth: float
    t: float
    max_eta: float
    propeller: np.ndarray = np.zeros(5)   # thrust [N], steering [rad], position (3, boat)


def kernel_inputs(hull, boat, waves, t, rho_w: float = RHO_WATER, rho_a: float = RHO_AIR,
                  g: float = G, propeller: np.ndarray | None = None) -> tuple:
    """
    Return the :class:`Water` fields (a plain tuple) of :func:`hydro_kernel` at time t.

    propeller (5): thrust [N], steering [rad] and the propeller's position (boat frame, from
    the CG); None = no thrust.
    """
    key = (id(boat), rho_w, rho_a, g)
    if getattr(hull, '_kernel_key', None) != key:
        hull._geo = np.concatenate([[hull.keel_z, hull.height, hull.length, hull.beam,
                                     hull.design_draft], hull.cross_section_areas,
                                    hull.added_mass])
        hull._coef = np.array([0.5 * rho_w * boat.drag_coefficient_water,
                               0.5 * rho_a * boat.drag_coefficient_air,
                               rho_w * boat.lift_coefficient, rho_w, g, PLAN_WET_DEPTH])
        hull._kernel_key = key
    return (hull.columns, hull.area, hull._geo, hull._coef, *waves.kernel_arrays(t),
            float(waves.depth), float(t), float(waves.max_elevation()),
            NO_THRUST if propeller is None else propeller)


def loads_from_array(out: np.ndarray) -> HydroLoads:
    """Return the HydroLoads held in the 16 outputs of :func:`hydro_kernel`."""
    held = out[0:12].copy()               # force, torque, added mass: views of one copy
    b, v, k, f = out[12:16].tolist()
    return HydroLoads(held[0:3], held[3:6], held[6:12], b, v, k, f)


#: Where :func:`hydro_kernel`'s outputs hold the buoyancy and the keel clearance.
HYDRO_BUOYANCY, HYDRO_KEEL_CLEARANCE = 12, 14
#: Where Water's time is in the plain tuple.
WATER_TIME = Water._fields.index('t')


@njit(cache=True)
def water_views(buf, at, t, propeller):
    """
    Return the :class:`Water` tuple at time t of its other fields packed in ``buf``.

    buf, at: params.pack_fields of the Water fields without t and the propeller, in order
    (LaunchSystem.water_buffer); the arrays are views of buf, cols (C, 2).
    """
    return (buf[at[0]:at[1]].reshape(((at[1] - at[0]) // 2, 2)), buf[at[1]:at[2]],
            buf[at[2]:at[3]], buf[at[3]:at[4]], buf[at[4]:at[5]], buf[at[5]:at[6]],
            buf[at[6]:at[7]], buf[at[7]:at[8]], buf[at[8]:at[9]], buf[at[9]:at[10]],
            buf[at[10]:at[11]], buf[at[11]:at[12]], buf[at[12]], t, buf[at[13]], propeller)


@njit(cache=True)
def hydro_kernel(r_g, rot, v_g, w_b, water, out):
    """
    Compute the loads of the module doc on the boat at (r_g, rot, v_g, w_b) in ``water``.

    water: a :class:`Water` (its time is the instant of the loads).
    geo: keel_z, height, length, beam, design_draft, A_x, A_y, A_z, added (6);
    coef: 1/2 rho_w C_Dw, 1/2 rho_a C_Da, rho_w C_L, rho_w, g, plan_wet_depth.
    out (16): force (3, world), torque (3, boat), added mass (6), buoyancy, volume,
    keel clearance, wetted fraction. ``amp`` already carries the ramp.
    """
    cols, area, geo, coef, amp, omega, kx, ky, k, cb, sb, phase, depth, t, max_eta, prop = water
    nc = area.shape[0]
    keel_z, height, length, beam, draft = geo[0], geo[1], geo[2], geo[3], geo[4]
    a_x, a_y, a_z = geo[5], geo[6], geo[7]
    cdw, cda, clr, rho_w, g, pwd = coef[0], coef[1], coef[2], coef[3], coef[4], coef[5]
    cosz = max(rot[2, 2], 0.1)
    lb = length * beam
    bottom = np.empty((nc, 3))
    bw = np.empty((nc, 3))
    for i in range(nc):
        bottom[i, 0], bottom[i, 1], bottom[i, 2] = cols[i, 0], cols[i, 1], keel_z
        for r in range(3):
            bw[i, r] = r_g[r] + rot[r, 0] * bottom[i, 0] + rot[r, 1] * bottom[i, 1] \
                + rot[r, 2] * bottom[i, 2]
    low = 0
    for i in range(nc):
        if bw[i, 2] < bw[low, 2]:
            low = i
    eta = np.empty(nc)
    ec = np.empty((0, 0))
    es = np.empty((0, 0))
    gamma = np.empty(0)
    wcoef = np.empty((0, 0))
    if bw[low, 2] > max_eta + 1e-3:
        skip = True
        keel_clear = bw[low, 2] - wave_eta(bw[low, 0], bw[low, 1], t, amp, omega, kx, ky, phase)
        for i in range(nc):
            eta[i] = -np.inf
    else:
        skip = False
        keel_clear = np.inf
        m = amp.shape[0]
        ec = np.empty((m, nc))
        es = np.empty((m, nc))
        gamma = np.empty(m)
        grid_phases(r_g, rot, cols, keel_z, t, omega, kx, ky, phase, ec, es, gamma)
        wcoef = np.empty((WAVE_COEF_ROWS, m))
        wave_coefficients(amp, omega, k, cb, sb, depth, wcoef)
        for i in range(nc):
            eta[i] = 0.0
        for j in range(m):                # each column's sum in component order
            for i in range(nc):
                eta[i] += amp[j] * ec[j, i]
        for i in range(nc):
            keel_clear = min(keel_clear, bw[i, 2] - eta[i])
    s = np.empty(nc)
    volume = 0.0
    for i in range(nc):
        si = (eta[i] - bw[i, 2]) / cosz if not skip else 0.0
        s[i] = min(max(si, 0.0), height)
        volume += area[i] * s[i]
    force = np.zeros(3)
    torque_w = np.zeros(3)
    torque_b = np.zeros(3)
    buoy = 0.0
    wet_c = np.empty(3)
    dry_c = np.empty(3)
    arm = np.empty(3)
    v_wet_all = np.empty((nc, 3))
    acc_all = np.empty((nc, 3))
    rate_all = np.empty(nc)
    wxc = np.empty(3)
    fd = np.empty(3)
    fa = np.empty(3)
    tq = np.empty(3)
    vw = np.empty(3)
    vd = np.empty(3)
    wp = np.empty((nc, 8))
    if volume > 0:                        # the water at every column's wet centroid
        z_wet = np.empty(nc)
        shift = np.empty(nc)
        for i in range(nc):
            shift[i] = s[i] / 2
            z_wet[i] = r_g[2] + (rot[2, 0] * bottom[i, 0] + rot[2, 1] * bottom[i, 1]
                                 + rot[2, 2] * (bottom[i, 2] + s[i] / 2))
        wave_points(z_wet, ec, es, shift, gamma, amp, omega, k, wcoef, depth, wp)
    for i in range(nc):
        frac = area[i] / lb
        wet = s[i] / height
        wet_c[0], wet_c[1], wet_c[2] = bottom[i, 0], bottom[i, 1], bottom[i, 2] + s[i] / 2
        dry_c[0], dry_c[1], dry_c[2] = bottom[i, 0], bottom[i, 1], \
            bottom[i, 2] + (s[i] + height) / 2
        for r in range(3):
            arm[r] = rot[r, 0] * wet_c[0] + rot[r, 1] * wet_c[1] + rot[r, 2] * wet_c[2]
        fb = rho_w * g * area[i] * s[i]
        buoy += fb
        torque_w[0] += arm[1] * fb
        torque_w[1] -= arm[0] * fb
        # Relative water velocity at the wet centroid (world), then boat axes.
        cross_into(w_b, wet_c, wxc)
        for r in range(3):
            vw[r] = v_g[r] + rot[r, 0] * wxc[0] + rot[r, 1] * wxc[1] + rot[r, 2] * wxc[2]
        if volume > 0:
            vw[0] -= wp[i, 2]
            vw[1] -= wp[i, 3]
            vw[2] -= wp[i, 4]
            acc_all[i, 0], acc_all[i, 1], acc_all[i, 2] = wp[i, 5], wp[i, 6], wp[i, 7]
            rate_all[i] = wp[i, 1]
        for r in range(3):
            v_wet_all[i, r] = vw[r]
        vb0 = rot[0, 0] * vw[0] + rot[1, 0] * vw[1] + rot[2, 0] * vw[2]
        vb1 = rot[0, 1] * vw[0] + rot[1, 1] * vw[1] + rot[2, 1] * vw[2]
        vb2 = rot[0, 2] * vw[0] + rot[1, 2] * vw[1] + rot[2, 2] * vw[2]
        plan = min(max(s[i] / pwd, 0.0), 1.0)
        fd[0] = -cdw * a_x * frac * wet * abs(vb0) * vb0
        fd[1] = -cdw * a_y * frac * wet * abs(vb1) * vb1
        fd[2] = -cdw * a_z * frac * plan * abs(vb2) * vb2
        vh = math.hypot(vb0, vb1)
        sp2 = vb0 * vb0 + vb1 * vb1 + vb2 * vb2
        lift = -clr * a_z * frac * plan * vb2 * vh
        n0, n1, n2 = 0.0, 0.0, 1.0
        if sp2 > 1e-12:
            n0 -= vb2 / sp2 * vb0
            n1 -= vb2 / sp2 * vb1
            n2 -= vb2 / sp2 * vb2
        nn = math.sqrt(n0 * n0 + n1 * n1 + n2 * n2)
        if nn <= 1e-12:
            nn = 1.0
        fd[0] += lift * n0 / nn
        fd[1] += lift * n1 / nn
        fd[2] += lift * n2 / nn
        # Air on the dry part.
        cross_into(w_b, dry_c, wxc)
        for r in range(3):
            vd[r] = v_g[r] + rot[r, 0] * wxc[0] + rot[r, 1] * wxc[1] + rot[r, 2] * wxc[2]
        vd0 = rot[0, 0] * vd[0] + rot[1, 0] * vd[1] + rot[2, 0] * vd[2]
        vd1 = rot[0, 1] * vd[0] + rot[1, 1] * vd[1] + rot[2, 1] * vd[2]
        vd2 = rot[0, 2] * vd[0] + rot[1, 2] * vd[1] + rot[2, 2] * vd[2]
        fa[0] = -cda * a_x * frac * (1 - wet) * abs(vd0) * vd0
        fa[1] = -cda * a_y * frac * (1 - wet) * abs(vd1) * vd1
        fa[2] = -cda * a_z * frac * (1 - plan) * abs(vd2) * vd2
        for r in range(3):
            force[r] += rot[r, 0] * (fd[0] + fa[0]) + rot[r, 1] * (fd[1] + fa[1]) \
                + rot[r, 2] * (fd[2] + fa[2])
        cross_into(wet_c, fd, tq)
        for r in range(3):
            torque_b[r] += tq[r]
        cross_into(dry_c, fa, tq)
        for r in range(3):
            torque_b[r] += tq[r]
    force[2] += buoy
    mean_s = volume / lb
    f_w = min(max(mean_s / (0.5 * draft), 0.0), 1.0)
    for r in range(6):
        out[6 + r] = geo[8 + r] * f_w
    if volume > 0:
        af = np.zeros(3)
        vr = np.zeros(3)
        for i in range(nc):
            w = area[i] * s[i] / volume
            for r in range(3):
                af[r] += w * acc_all[i, r]
                vr[r] += w * v_wet_all[i, r]
        fib = np.empty(3)             # the added mass's share in boat axes: R^T a_f
        for r in range(3):
            fib[r] = out[6 + r] * (rot[0, r] * af[0] + rot[1, r] * af[1] + rot[2, r] * af[2])
        for r in range(3):
            force[r] += rot[r, 0] * fib[0] + rot[r, 1] * fib[1] + rot[r, 2] * fib[2]
        force[0] += rho_w * volume * af[0]
        force[1] += rho_w * volume * af[1]
        if 0.0 < f_w < 1.0:
            acc_ds = 0.0
            for i in range(nc):
                if s[i] > 0 and s[i] < height:
                    cross_into(w_b, bottom[i], wxc)
                    vbz = v_g[2] + rot[2, 0] * wxc[0] + rot[2, 1] * wxc[1] + rot[2, 2] * wxc[2]
                    acc_ds += area[i] * (rate_all[i] - vbz) / cosz
            df_w = acc_ds / lb / (0.5 * draft)
            if df_w > 0:
                ent = np.empty(3)
                for r in range(3):
                    ent[r] = geo[8 + r] * df_w * (rot[0, r] * vr[0] + rot[1, r] * vr[1]
                                                  + rot[2, r] * vr[2])
                for r in range(3):
                    force[r] -= rot[r, 0] * ent[0] + rot[r, 1] * ent[1] + rot[r, 2] * ent[2]
    if prop[0] != 0.0 and f_w > 0.0:
        fp = np.empty(3)
        fp[0] = prop[0] * f_w * math.cos(prop[1])
        fp[1] = -prop[0] * f_w * math.sin(prop[1])
        fp[2] = 0.0
        for r in range(3):
            force[r] += rot[r, 0] * fp[0] + rot[r, 1] * fp[1]
        cross_into(prop[2:5], fp, wxc)
        for r in range(3):
            torque_b[r] += wxc[r]
    for r in range(3):
        out[r] = force[r]
        out[3 + r] = torque_b[r] + (rot[0, r] * torque_w[0] + rot[1, r] * torque_w[1]
                                    + rot[2, r] * torque_w[2])
    out[12] = buoy
    out[13] = volume
    out[14] = keel_clear
    out[15] = f_w


__all__ = ['Hull', 'HydroLoads', 'hydro_loads', 'hydro_kernel', 'kernel_inputs', 'water_views',
           'loads_from_array', 'Water', 'WATER_TIME', 'HYDRO_BUOYANCY', 'HYDRO_KEEL_CLEARANCE']
