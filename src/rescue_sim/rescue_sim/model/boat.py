"""
The rescue boat in air and water: hull geometry, buoyancy, drag, lift, added mass, wave loads.

The hull is a box L x B x H (Table 1) split into Gauss-Legendre columns (``boat.hull_columns``).
Each column is clipped against the local wave surface along the boat's z axis; its submerged
volume gives a buoyancy rho g V at the submerged centroid (strip hydrostatics and Froude-Krylov
on the local surface, shared/reference/physics.md section 5). Gauss points make the waterplane
area and its second moment exact, so the restoring stiffness of the box (GM = KB + BM - KG)
emerges from the geometry instead of being a constant.

Loads on the boat, all in this module (:func:`hydro_loads`):

- buoyancy: per column, rho g A s ez_world at the wet centroid;
- drag: per column and body axis, -1/2 rho C_D A_k f |v_k| v_k, water on the wet fraction,
  air on the dry one, v relative to the fluid at the column's centroid;
- lift: on the wet bottom, rho C_L A_z f (-v_z) |v_h| perpendicular to v (flat plate,
  1/2 rho C_L A |v|^2 sin 2 alpha);
- wave inertia (Morison): (rho V_h + A) a_fluid on the horizontal, A_33 a_z vertically (the
  vertical Froude-Krylov part is already in the local-surface buoyancy);
- water entry (von Karman): -dA/dt v_rel while the wetted added mass grows.

Added mass is diagonal in the boat frame and scales with the wetted fraction f_w of the design
draft (full at half the draft). Defaults (strip theory for a flat box of draft T): surge
0.05 m, sway rho pi T^2 L / 2, heave 0.8 rho B T L (Faltinsen), roll 0.1 I_xx, pitch and yaw
from heave and sway with L^2 / 12.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .constants import G, RHO_AIR, RHO_WATER
from .rotations import cross
from .waves import WaveField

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


#: Use the compiled twin of hydro_loads (kernels.hydro_kernel) where it applies.
USE_COMPILED = True


def hydro_loads(hull: Hull, boat, r_g: np.ndarray, rot: np.ndarray, v_g: np.ndarray,
                omega_b: np.ndarray, waves: WaveField, t: float, *, rho_w: float = RHO_WATER,
                rho_a: float = RHO_AIR, g: float = G, compiled: bool | None = None
                ) -> HydroLoads:
    """
    Return the loads of air and water on the boat at one instant.

    The numpy code below is the reference; with ``compiled`` (default USE_COMPILED) a plain
    WaveField is handed to the compiled twin kernels.hydro_kernel, which the tests hold to
    this code.

    Parameters
    ----------
    hull : Hull
        Hull discretization.
    boat : BoatConfig
        Coefficients (Table 1).
    r_g, v_g : ndarray, shape (3,)
        CG position [m] and velocity [m/s], world.
    rot : ndarray, shape (3, 3)
        Boat -> world rotation.
    omega_b : ndarray, shape (3,)
        Angular velocity [rad/s], boat frame.
    waves : WaveField
        The sea.
    t : float
        Time [s].
    rho_w, rho_a : float
        Water and air densities [kg/m^3].
    g : float
        Gravitational acceleration [m/s^2].
    compiled : bool, optional
        Use the compiled twin (default: USE_COMPILED).

    """
    if (USE_COMPILED if compiled is None else compiled) and isinstance(waves, WaveField):
        return _hydro_compiled(hull, boat, r_g, rot, v_g, omega_b, waves, t, rho_w, rho_a, g)
    ncol = hull.area.size
    ez = rot[:, 2]
    cosz = max(float(ez[2]), 0.1)
    bottom_b = np.column_stack([hull.columns, np.full(ncol, hull.keel_z)])
    bottom_w = r_g + bottom_b @ rot.T
    # Surface over each column; kinematics at the wet centroids are taken below. Above the
    # highest possible crest the water is skipped altogether (exact, and cheap in the air).
    low = int(np.argmin(bottom_w[:, 2]))
    if bottom_w[low, 2] > waves.max_elevation() + 1e-3:
        eta = np.full(ncol, -np.inf)
        keel_eta = float(waves.elevation(bottom_w[low:low + 1, 0], bottom_w[low:low + 1, 1],
                                         t)[0])
        keel_clearance = float(bottom_w[low, 2]) - keel_eta
    else:
        eta = waves.elevation(bottom_w[:, 0], bottom_w[:, 1], t)
        keel_clearance = float(np.min(bottom_w[:, 2] - eta))
    s = np.clip((eta - bottom_w[:, 2]) / cosz, 0.0, hull.height)
    vol = hull.area * s
    volume = float(vol.sum())

    force = np.zeros(3)
    torque_w = np.zeros(3)     # about the CG, world axes
    frac = hull.area / (hull.length * hull.beam)
    wet = s / hull.height
    # Wet centroid of each column (body frame), and the dry one.
    wet_c = bottom_b.copy()
    wet_c[:, 2] += s / 2
    dry_c = bottom_b.copy()
    dry_c[:, 2] += (s + hull.height) / 2

    # Buoyancy.
    fb = rho_w * g * vol
    buoy = fb.sum()
    force[2] += buoy
    arm_wet = wet_c @ rot.T
    torque_w += cross(arm_wet, np.outer(fb, [0.0, 0.0, 1.0])).sum(axis=0)

    # Water velocity at the wet centroids.
    wet_pts = r_g + arm_wet
    v_wet = v_g + cross(omega_b, wet_c) @ rot.T                      # relative, world
    if volume > 0:
        kin = waves.kinematics(wet_pts, t)
        v_wet = v_wet - kin.velocity
    vb = v_wet @ rot                                                      # boat axes
    a_x, a_y, a_z = hull.cross_section_areas
    plan_wet = np.clip(s / PLAN_WET_DEPTH, 0.0, 1.0)
    cdw = 0.5 * rho_w * boat.drag_coefficient_water
    fd_b = -cdw * np.column_stack([a_x * frac * wet, a_y * frac * wet, a_z * frac * plan_wet]) \
        * np.abs(vb) * vb
    # Lift on the wet bottom, perpendicular to the flow in the plane of the flow and boat z.
    vh = np.hypot(vb[:, 0], vb[:, 1])
    speed2 = np.einsum('ij,ij->i', vb, vb)
    lift_mag = -rho_w * boat.lift_coefficient * a_z * frac * plan_wet * vb[:, 2] * vh
    n_perp = np.zeros_like(vb)
    n_perp[:, 2] = 1.0
    moving = speed2 > 1e-12
    n_perp[moving] -= (vb[moving, 2] / speed2[moving])[:, None] * vb[moving]
    nn = np.linalg.norm(n_perp, axis=1)
    n_perp /= np.where(nn > 1e-12, nn, 1.0)[:, None]
    fd_b += lift_mag[:, None] * n_perp

    # Air drag on the dry parts (still air; wind is not modelled).
    v_dry = (v_g + cross(omega_b, dry_c) @ rot.T) @ rot
    cda = 0.5 * rho_a * boat.drag_coefficient_air
    fa_b = -cda * np.column_stack([a_x * frac * (1 - wet), a_y * frac * (1 - wet),
                                   a_z * frac * (1 - plan_wet)]) * np.abs(v_dry) * v_dry

    force += (fd_b.sum(axis=0) + fa_b.sum(axis=0)) @ rot.T
    torque_b = cross(wet_c, fd_b).sum(axis=0) + cross(dry_c, fa_b).sum(axis=0)

    # Added mass, wave inertia and water entry.
    mean_s = volume / (hull.length * hull.beam)
    f_w = float(np.clip(mean_s / (0.5 * hull.design_draft), 0.0, 1.0))
    added = hull.added_mass * f_w
    if volume > 0:
        wts = vol / volume
        a_fluid = wts @ kin.acceleration
        v_rel_mean = wts @ v_wet
        a_fb = rot.T @ a_fluid
        f_inertia_b = added[:3] * a_fb
        force += rot @ f_inertia_b
        force[:2] += rho_w * volume * a_fluid[:2]
        if 0.0 < f_w < 1.0:
            v_bottom = v_g + cross(omega_b, bottom_b) @ rot.T
            ds = (kin.eta_rate - v_bottom[:, 2]) / cosz
            ds = np.where((s > 0) & (s < hull.height), ds, 0.0)
            df_w = float(hull.area @ ds) / (hull.length * hull.beam) / (0.5 * hull.design_draft)
            if df_w > 0:
                force -= rot @ (hull.added_mass[:3] * df_w * (rot.T @ v_rel_mean))
    torque_b = torque_b + rot.T @ torque_w
    return HydroLoads(force, torque_b, added, float(buoy), volume, keel_clearance, f_w)


def kernel_inputs(hull, boat, waves, t, rho_w: float = RHO_WATER, rho_a: float = RHO_AIR,
                  g: float = G) -> tuple:
    """Hull and wave arguments of kernels.hydro_kernel after (r_g, rot, v_g, omega_b)."""
    key = (id(boat), rho_w, rho_a, g)
    if getattr(hull, '_kernel_key', None) != key:
        hull._geo = np.concatenate([[hull.keel_z, hull.height, hull.length, hull.beam,
                                     hull.design_draft], hull.cross_section_areas,
                                    hull.added_mass, [boat.hull_columns[1]]])
        hull._coef = np.array([0.5 * rho_w * boat.drag_coefficient_water,
                               0.5 * rho_a * boat.drag_coefficient_air,
                               rho_w * boat.lift_coefficient, rho_w, g, PLAN_WET_DEPTH])
        hull._kernel_key = key
    return (hull.columns, hull.area, hull._geo, hull._coef, *waves.kernel_arrays(t),
            waves.depth, t, waves.max_elevation())


def _hydro_compiled(hull, boat, r_g, rot, v_g, omega_b, waves, t, rho_w, rho_a, g):
    from .kernels import hydro_kernel
    out = np.empty(16)
    hydro_kernel(np.ascontiguousarray(r_g, dtype=float), np.ascontiguousarray(rot),
                 np.ascontiguousarray(v_g, dtype=float),
                 np.ascontiguousarray(omega_b, dtype=float),
                 *kernel_inputs(hull, boat, waves, t, rho_w, rho_a, g), out)
    return loads_from_array(out)


def loads_from_array(out: np.ndarray) -> HydroLoads:
    """Return the HydroLoads held in the 16 outputs of kernels.hydro_kernel."""
    return HydroLoads(out[0:3].copy(), out[3:6].copy(), out[6:12].copy(), float(out[12]),
                      float(out[13]), float(out[14]), float(out[15]))


__all__ = ['Hull', 'HydroLoads', 'hydro_loads', 'USE_COMPILED']
