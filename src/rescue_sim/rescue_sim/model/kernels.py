"""
Compiled twins (numba) of the numpy physics the fast path needs, one function each.

- fast forces (:func:`fast_forces` from :func:`boom_forces`, :func:`wire_force`,
  :func:`boat_torque`): the same equations as :mod:`.boom`, :mod:`.sling` and
  :meth:`LaunchSystem.evaluate`: boom strain and dissipation, node gravity, the wire on the
  tip and on the hook, the boat's weight and gyroscopic term;
- the imposed root motion over an outer step (:func:`root_at`);
- the ship's RAO sums (:func:`ship_state_kernel`, twin of ShipMotion._state);
- the sphere-to-side gaps (:func:`sphere_gaps`, twin of ShipSide.geometry);
- the air and water loads (:func:`hydro_kernel`, twin of boat.hydro_loads).

The numpy code stays the reference: the tests hold every twin to it. The implicit chain
steps and the whole outer step are in :mod:`.implicit_chain` and :mod:`.multirate_kernel`.
The ship's imposed motion over one outer step is the cubic Hermite between its exact states
at the two ends (continuous in position and velocity from step to step; error
O(dt^4 d4x/dt4), about 1e-9 m for dt = 20 ms).

State layout (as in kane_assembly): rg (3), quat (4), x (N, 3); vg (3), wb (3), v (N, 3).
"""
from __future__ import annotations

import math

import numpy as np

from ._jit import cache_dir, COMPILED_SOURCES, HAVE_NUMBA, njit  # noqa: F401
from .contact import section_distance


@njit(cache=True)
def _cross(a, b, out):
    out[0] = a[1] * b[2] - a[2] * b[1]
    out[1] = a[2] * b[0] - a[0] * b[2]
    out[2] = a[0] * b[1] - a[1] * b[0]


@njit(cache=True)
def _quat_matrix(q, r):
    w, x, y, z = q[0], q[1], q[2], q[3]
    r[0, 0] = 1 - 2 * (y * y + z * z)
    r[0, 1] = 2 * (x * y - w * z)
    r[0, 2] = 2 * (x * z + w * y)
    r[1, 0] = 2 * (x * y + w * z)
    r[1, 1] = 1 - 2 * (x * x + z * z)
    r[1, 2] = 2 * (y * z - w * x)
    r[2, 0] = 2 * (x * z - w * y)
    r[2, 1] = 2 * (y * z + w * x)
    r[2, 2] = 1 - 2 * (x * x + y * y)


@njit(cache=True)
def _quat_step(q, w, dt):
    ang = math.sqrt(w[0] ** 2 + w[1] ** 2 + w[2] ** 2) * dt
    if ang < 1e-12:
        dw, dx, dy, dz = 1.0, 0.5 * dt * w[0], 0.5 * dt * w[1], 0.5 * dt * w[2]
    else:
        s = math.sin(ang / 2) / (ang / dt)
        dw, dx, dy, dz = math.cos(ang / 2), s * w[0], s * w[1], s * w[2]
    a0, a1, a2, a3 = q[0], q[1], q[2], q[3]
    q[0] = a0 * dw - a1 * dx - a2 * dy - a3 * dz
    q[1] = a0 * dx + a1 * dw + a2 * dz - a3 * dy
    q[2] = a0 * dy - a1 * dz + a2 * dw + a3 * dx
    q[3] = a0 * dz + a1 * dy - a2 * dx + a3 * dw
    n = math.sqrt(q[0] ** 2 + q[1] ** 2 + q[2] ** 2 + q[3] ** 2)
    for i in range(4):
        q[i] /= n


@njit(cache=True)
def _rotate(v, w, s, out):
    """Rotate vector v by the rotation vector w s (Rodrigues)."""
    th = math.sqrt(w[0] ** 2 + w[1] ** 2 + w[2] ** 2) * s
    if th < 1e-14:
        out[:] = v
        return
    k0, k1, k2 = w[0] * s / th, w[1] * s / th, w[2] * s / th
    c, sn = math.cos(th), math.sin(th)
    kv = k0 * v[0] + k1 * v[1] + k2 * v[2]
    out[0] = v[0] * c + (k1 * v[2] - k2 * v[1]) * sn + k0 * kv * (1 - c)
    out[1] = v[1] * c + (k2 * v[0] - k0 * v[2]) * sn + k1 * kv * (1 - c)
    out[2] = v[2] * c + (k0 * v[1] - k1 * v[0]) * sn + k2 * kv * (1 - c)


@njit(cache=True)
def _hermite(s, dt, rows, i, out, rate):
    """Cubic Hermite between (rows[i], rows[i+1]) at s = 0 and (rows[i+2], rows[i+3]) at dt."""
    tau = s / dt
    t2, t3 = tau * tau, tau * tau * tau
    h00, h10, h01, h11 = 2 * t3 - 3 * t2 + 1, t3 - 2 * t2 + tau, -2 * t3 + 3 * t2, t3 - t2
    d00, d01 = 6 * t2 - 6 * tau, -6 * t2 + 6 * tau
    d10, d11 = 3 * t2 - 4 * tau + 1, 3 * t2 - 2 * tau
    for k in range(3):
        out[k] = (h00 * rows[i, k] + h10 * dt * rows[i + 1, k] + h01 * rows[i + 2, k]
                  + h11 * dt * rows[i + 3, k])
        rate[k] = (d00 * rows[i, k] + d01 * rows[i + 2, k]) / dt + d10 * rows[i + 1, k] \
            + d11 * rows[i + 3, k]


@njit(cache=True)
def root_at(s, root, kin):
    """
    Imposed kinematics at local time s in [0, dt] of the outer step.

    root (15, 3): position and velocity of the boom root at the start and the end of the
    step (rows 0-3), the root tangent and its rate (4-7), the ship origin's position and
    velocity (8-11), the ship's angular velocity at both ends (12, 13), and dt (row 14,
    first entry). Each pair is joined by a cubic Hermite, so the root moves continuously
    from one outer step into the next. kin (7, 3) receives root position, velocity,
    tangent (unit), tangent rate, ship origin position and velocity, angular velocity at s.
    """
    dt = root[14, 0]
    _hermite(s, dt, root, 0, kin[0], kin[1])
    _hermite(s, dt, root, 4, kin[2], kin[3])
    _hermite(s, dt, root, 8, kin[4], kin[5])
    # Unit tangent and the rate of the normalized vector: (I - t t^T) t' / |t|.
    norm = math.sqrt(kin[2, 0] ** 2 + kin[2, 1] ** 2 + kin[2, 2] ** 2)
    for k in range(3):
        kin[2, k] /= norm
    dot = kin[2, 0] * kin[3, 0] + kin[2, 1] * kin[3, 1] + kin[2, 2] * kin[3, 2]
    tau = s / dt
    for k in range(3):
        kin[3, k] = (kin[3, k] - dot * kin[2, k]) / norm
        kin[6, k] = (1 - tau) * root[12, k] + tau * root[13, k]


@njit(cache=True)
def boom_forces(n, x, v, p, kin, f_nodes):
    """
    Boom strain, dissipation and node gravity on the free nodes 0..n-1 of x (boom.py).

    x, v: node positions and velocities (at least n rows, world); kin from :func:`root_at`.
    f_nodes (at least n rows) is overwritten.
    """
    k_axial, c_axial, alpha, g = p[0], p[1], p[2], p[3]
    damping = p[9] > 0.5
    l0 = p[16]
    p0, v0, t0, t0r = kin[0], kin[1], kin[2], kin[3]
    o_pos, o_vel, w_ship = kin[4], kin[5], kin[6]
    for i in range(n):
        for k in range(3):
            f_nodes[i, k] = 0.0
    # Segment vectors: segment j from node j-1 to j (node -1 = root).
    e = np.empty((n, 3))
    ln = np.empty(n)
    edot = np.empty((n, 3))
    for j in range(n):
        d0 = x[j, 0] - (p0[0] if j == 0 else x[j - 1, 0])
        d1 = x[j, 1] - (p0[1] if j == 0 else x[j - 1, 1])
        d2 = x[j, 2] - (p0[2] if j == 0 else x[j - 1, 2])
        lj = math.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
        ln[j] = lj
        e[j, 0], e[j, 1], e[j, 2] = d0 / lj, d1 / lj, d2 / lj
        dv0 = v[j, 0] - (v0[0] if j == 0 else v[j - 1, 0])
        dv1 = v[j, 1] - (v0[1] if j == 0 else v[j - 1, 1])
        dv2 = v[j, 2] - (v0[2] if j == 0 else v[j - 1, 2])
        rate = e[j, 0] * dv0 + e[j, 1] * dv1 + e[j, 2] * dv2
        ten = k_axial * (lj - l0)
        if damping:
            ten += c_axial * rate
        for k in range(3):
            fk = ten * e[j, k]
            f_nodes[j, k] -= fk
            if j > 0:
                f_nodes[j - 1, k] += fk
        edot[j, 0] = (dv0 - rate * e[j, 0]) / lj
        edot[j, 1] = (dv1 - rate * e[j, 1]) / lj
        edot[j, 2] = (dv2 - rate * e[j, 2]) / lj
    # Bending joints j = 0..n-1 between e_{j-1} (t0 for j = 0) and e_j.
    k_bend = p[20:20 + n]
    c_bend = p[20 + n:20 + 2 * n]
    mass = p[20 + 2 * n:20 + 3 * n]
    ea_ = np.empty(3)
    ead = np.empty(3)
    for j in range(n):
        if j == 0:
            ea_[:] = t0
            ead[:] = t0r
            la = 1.0
        else:
            ea_[:] = e[j - 1]
            ead[:] = edot[j - 1]
            la = ln[j - 1]
        lb = ln[j]
        c = ea_[0] * e[j, 0] + ea_[1] * e[j, 1] + ea_[2] * e[j, 2]
        kb = k_bend[j]
        for k in range(3):
            gb = kb * (ea_[k] - c * e[j, k]) / lb
            f_nodes[j, k] += gb
            if j > 0:
                f_nodes[j - 1, k] -= gb
                ga = kb * (e[j, k] - c * ea_[k]) / la
                f_nodes[j - 1, k] += ga
                if j > 1:
                    f_nodes[j - 2, k] -= ga
        if damping and c_bend[j] > 0:
            w0 = c_bend[j] * (edot[j, 0] - ead[0])
            w1 = c_bend[j] * (edot[j, 1] - ead[1])
            w2 = c_bend[j] * (edot[j, 2] - ead[2])
            eb_w = e[j, 0] * w0 + e[j, 1] * w1 + e[j, 2] * w2
            ea_w = ea_[0] * w0 + ea_[1] * w1 + ea_[2] * w2
            wv = (w0, w1, w2)
            for k in range(3):
                pb = (wv[k] - eb_w * e[j, k]) / lb
                f_nodes[j, k] -= pb
                if j > 0:
                    f_nodes[j - 1, k] += pb
                    pa = (wv[k] - ea_w * ea_[k]) / la
                    f_nodes[j - 1, k] += pa
                    if j > 1:
                        f_nodes[j - 2, k] -= pa
    # Gravity and damping relative to the ship-carried velocity.
    wr = np.empty(3)
    rel = np.empty(3)
    for i in range(n):
        f_nodes[i, 2] -= mass[i] * g
        if damping and alpha > 0:
            for k in range(3):
                rel[k] = x[i, k] - o_pos[k]
            _cross(w_ship, rel, wr)
            for k in range(3):
                f_nodes[i, k] -= alpha * mass[i] * (v[i, k] - o_vel[k] - wr[k])


@njit(cache=True)
def wire_force(s, rg, rot, x_tip, vg, wb, v_tip, p, ev):
    """
    Wire tension [N] between the boom tip and the hook (sling.py); returns (tension, length).

    ev (3) receives the unit vector tip -> hook. The hook velocity is v_G + R (w_B x b).
    """
    ea, zc, payout, payout_rate = p[4], p[5], p[6], p[7]
    hooked, damping = p[8] > 0.5, p[9] > 0.5
    hb0, hb1, hb2 = p[10], p[11], p[12]
    d = np.empty(3)
    for r in range(3):
        d[r] = rg[r] + rot[r, 0] * hb0 + rot[r, 1] * hb1 + rot[r, 2] * hb2 - x_tip[r]
    length = math.sqrt(d[0] ** 2 + d[1] ** 2 + d[2] ** 2)
    for r in range(3):
        ev[r] = d[r] / length
    lp = payout + payout_rate * s
    if not hooked or length <= lp:
        return 0.0, length
    kw = ea / lp
    tension = kw * (length - lp)
    if damping and zc > 0:
        w0 = wb[1] * hb2 - wb[2] * hb1
        w1 = wb[2] * hb0 - wb[0] * hb2
        w2 = wb[0] * hb1 - wb[1] * hb0
        lrate = 0.0
        for r in range(3):
            vh = vg[r] + rot[r, 0] * w0 + rot[r, 1] * w1 + rot[r, 2] * w2
            lrate += ev[r] * (vh - v_tip[r])
        tension += zc * math.sqrt(kw) * (lrate - payout_rate)
    return max(tension, 0.0), length


@njit(cache=True)
def boat_torque(rot, wb, tension, ev, p, out):
    """Wire torque about the CG minus the gyroscopic term w x (I w), boat frame, into out (3)."""
    hb0, hb1, hb2 = p[10], p[11], p[12]
    f0 = -tension * (rot[0, 0] * ev[0] + rot[1, 0] * ev[1] + rot[2, 0] * ev[2])
    f1 = -tension * (rot[0, 1] * ev[0] + rot[1, 1] * ev[1] + rot[2, 1] * ev[2])
    f2 = -tension * (rot[0, 2] * ev[0] + rot[1, 2] * ev[1] + rot[2, 2] * ev[2])
    iw0, iw1, iw2 = p[13] * wb[0], p[14] * wb[1], p[15] * wb[2]
    out[0] = hb1 * f2 - hb2 * f1 - (wb[1] * iw2 - wb[2] * iw1)
    out[1] = hb2 * f0 - hb0 * f2 - (wb[2] * iw0 - wb[0] * iw2)
    out[2] = hb0 * f1 - hb1 * f0 - (wb[0] * iw1 - wb[1] * iw0)


@njit(cache=True)
def fast_forces(s, rg, quat, x, vg, wb, v, p, root, f_nodes, out_boat):
    """
    Fast forces at local time s in the outer step.

    p: float parameters (see :func:`pack_params`); root: (15, 3), see :func:`root_at`.
    f_nodes (N, 3) receives node forces; out_boat (8,) receives force (3, world),
    torque (3, boat frame), tension, wire length.
    """
    n = x.shape[0]
    kin = np.empty((7, 3))
    root_at(s, root, kin)
    boom_forces(n, x, v, p, kin, f_nodes)
    rot = np.empty((3, 3))
    _quat_matrix(quat, rot)
    ev = np.empty(3)
    tension, length = wire_force(s, rg, rot, x[n - 1], vg, wb, v[n - 1], p, ev)
    for k in range(3):
        f_nodes[n - 1, k] += tension * ev[k]
        out_boat[k] = -tension * ev[k]
    out_boat[2] -= p[17]
    boat_torque(rot, wb, tension, ev, p, out_boat[3:6])
    out_boat[6] = tension
    out_boat[7] = length


def pack_params(system, payout: float, payout_rate: float, hooked: bool,
                i_tot: np.ndarray) -> np.ndarray:
    """Float parameter vector of :func:`fast_forces` for a LaunchSystem with a flexible boom."""
    b, s = system.boom, system.sling
    n = b.n
    p = np.zeros(20 + 3 * n)
    zc = 2 * s.zeta * np.sqrt(s.boat_mass)
    p[0:10] = [b.k_axial, b.c_axial, b.alpha, system.g, s.ea, zc, payout, payout_rate,
               1.0 if hooked else 0.0, 1.0 if system.damping else 0.0]
    p[10:13] = system.hook_b
    p[13:16] = i_tot
    p[16] = b.l0
    p[17] = system.mass * system.g
    p[20:20 + n] = b.k_bend
    p[20 + n:20 + 2 * n] = b.c_bend
    p[20 + 2 * n:20 + 3 * n] = b.mass
    return p


@njit(cache=True)
def ship_state_kernel(t, amp_re, amp_im, omega, r, r1, r2, rows, rot):
    """
    Compiled ShipMotion._state: RAO sums, ramp, Euler kinematics (same equations).

    amp_re, amp_im (6, M): complex response amplitudes; r, r1, r2: ramp and its rates.
    rows (7, 3) receives position, velocity, acceleration, angular velocity, angular
    acceleration, Euler angles (roll, pitch, yaw); rot (3, 3) the rotation ship -> world.
    A ship without response (motion ``fixed``) has M = 0 columns whatever the sea.
    """
    m = amp_re.shape[1]
    x0 = np.zeros(6)
    x1 = np.zeros(6)
    x2 = np.zeros(6)
    for j in range(m):
        c, s = math.cos(omega[j] * t), math.sin(omega[j] * t)
        w = omega[j]
        for d in range(6):
            # Re(A e^{-i w t}), Re(-i w A e^{-i w t}), Re(-w^2 A e^{-i w t}).
            re = amp_re[d, j] * c + amp_im[d, j] * s
            im = amp_im[d, j] * c - amp_re[d, j] * s
            x0[d] += re
            x1[d] += w * im
            x2[d] -= w * w * re
    x = np.empty(6)
    xd = np.empty(6)
    xdd = np.empty(6)
    for d in range(6):
        x[d] = r * x0[d]
        xd[d] = r * x1[d] + r1 * x0[d]
        xdd[d] = r * x2[d] + 2 * r1 * x1[d] + r2 * x0[d]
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
    _cross(wzy, exzy, tmp)
    for k in range(3):
        rows[0, k] = x[k]
        rows[1, k] = xd[k]
        rows[2, k] = xdd[k]
        rows[3, k] = wzy[k] + rd * exzy[k]
        rows[4, k] = pdd * eyz[k] + pd * yd * ez_x_ey[k] + rdd * exzy[k] + rd * tmp[k]
        rows[5, k] = x[3 + k]
    rows[4, 2] += ydd


@njit(cache=True)
def sphere_gaps(points_b, radius, r_g, rot, v_g, w_b, ship_pos, ship_rot, ship_vel, ship_w,
                side, gap, rate):
    """
    Compiled ShipSide.geometry reduced to what scheduling needs: gap = -delta and its rate.

    points_b (P, 3): sphere centres in the boat frame; side: half beam, outboard sign,
    z_min (keel), z_max (deck), x_half of the side (ship frame). gap (P,) [m] from
    contact.section_distance, +inf where a sphere is below the keel or beyond the ship's
    ends; rate (P,) [m/s] is the closing speed along the section's normal.
    """
    half_beam, outboard, z_min, z_max, x_half = side[0], side[1], side[2], side[3], side[4]
    nw = np.empty(3)
    ww = np.empty(3)
    nrm = np.empty(2)
    for r in range(3):
        ww[r] = rot[r, 0] * w_b[0] + rot[r, 1] * w_b[1] + rot[r, 2] * w_b[2]
    c = np.empty(3)
    rel = np.empty(3)
    tmp = np.empty(3)
    vb = np.empty(3)
    for i in range(points_b.shape[0]):
        for r in range(3):
            c[r] = r_g[r] + rot[r, 0] * points_b[i, 0] + rot[r, 1] * points_b[i, 1] \
                + rot[r, 2] * points_b[i, 2]
        lx = ly = lz = 0.0
        for r in range(3):
            d = c[r] - ship_pos[r]
            lx += ship_rot[r, 0] * d
            ly += ship_rot[r, 1] * d
            lz += ship_rot[r, 2] * d
        dist = section_distance(outboard * ly - half_beam, lz - z_max, nrm)
        for r in range(3):
            nw[r] = outboard * nrm[0] * ship_rot[r, 1] + nrm[1] * ship_rot[r, 2]
        inside = z_min < lz and abs(lx) < x_half
        gap[i] = (dist - radius) if inside else np.inf
        # Relative velocity of the boat's surface point nearest the ship, along -normal.
        closing = 0.0
        for r in range(3):
            rel[r] = c[r] - radius * nw[r] - r_g[r]
        _cross(ww, rel, tmp)
        for r in range(3):
            vb[r] = v_g[r] + tmp[r]
            rel[r] = c[r] - radius * nw[r] - ship_pos[r]
        _cross(ship_w, rel, tmp)
        for r in range(3):
            closing -= (vb[r] - ship_vel[r] - tmp[r]) * nw[r]
        rate[i] = closing


def set_inputs(p: np.ndarray, payout: float, payout_rate: float, hooked: bool,
               i_tot: np.ndarray) -> None:
    """Update the per-step entries of a :func:`pack_params` vector in place."""
    p[6], p[7], p[8] = payout, payout_rate, 1.0 if hooked else 0.0
    p[13:16] = i_tot


__all__ = ['fast_forces', 'set_inputs', 'ship_state_kernel', 'sphere_gaps', 'boom_forces',
           'wire_force', 'boat_torque', 'root_at', 'pack_params', 'HAVE_NUMBA']


def warm_up() -> None:
    """Compile (or load from numba's cache) every kernel by running a short launch."""
    from .reference_models import isolated
    from .sea import Sea
    from .simulation import Simulation
    sc = isolated({'boom': {'model': 'flexible', 'nodes': 3},
                   'sea': {'spectrum': 'regular', 'height': 1.0, 'period': 6.0},
                   'output_rate': 20.0})
    sim = Simulation(sc)
    sim.run(0.2)
    sim.system.clearance(sim.time, sim.s.q, sim.s.u)
    sim.set_sea(Sea.from_scenario(sc), ramp_time=0.1)     # the Python-orchestrated path
    sim.run(0.2)


@njit(cache=True)
def _wave_eta(x, y, t, amp, omega, kx, ky, phase):
    """Surface elevation at one point (waves.py): sum a cos(k . x - w t + phase)."""
    eta = 0.0
    for j in range(amp.shape[0]):
        eta += amp[j] * math.cos(kx[j] * x + ky[j] * y - omega[j] * t + phase[j])
    return eta


@njit(cache=True)
def _small_sincos(d):
    """Return (cos d, sin d): a Taylor series below |d| = 0.05 (error < 1e-16), else libm."""
    if abs(d) >= 0.05:
        return math.cos(d), math.sin(d)
    d2 = d * d
    c = 1 - d2 / 2 * (1 - d2 / 12 * (1 - d2 / 30 * (1 - d2 / 56)))
    sn = d * (1 - d2 / 6 * (1 - d2 / 20 * (1 - d2 / 42 * (1 - d2 / 72))))
    return c, sn


@njit(cache=True)
def _wave_point(z, ec, es, shift, gamma, amp, omega, k, cb, sb, depth, cs, out):
    """
    Elevation, its rate and Wheeler-stretched kinematics at one point (see waves.py).

    The phase of component j at the point is that of a nearby point, cos/sin in ec, es,
    advanced by shift * gamma[j] (small: the wet centroid above its column's bottom point).
    cs (2, M): scratch for the cosines and sines. out: eta, eta_rate, vx, vy, vz, ax, ay, az.
    """
    m = amp.shape[0]
    eta = 0.0
    rate = 0.0
    for j in range(m):
        cd, sd = _small_sincos(shift * gamma[j])
        c = ec[j] * cd - es[j] * sd
        s = es[j] * cd + ec[j] * sd
        cs[0, j] = c
        cs[1, j] = s
        eta += amp[j] * c
        rate += amp[j] * omega[j] * s
    out[0] = eta
    out[1] = rate
    if depth > 0:
        zs = (z - eta) * depth / max(depth + eta, 1e-6)
    else:
        zs = z - eta
    if zs > 0.0:
        zs = 0.0
    vx = vy = vz = ax = ay = az = 0.0
    for j in range(m):
        c, s = cs[0, j], cs[1, j]
        ekz = math.exp(k[j] * zs)
        if depth > 0:
            ebot = math.exp(-k[j] * (zs + 2 * depth))
            e2 = math.exp(-2 * k[j] * depth)
            fc = (ekz + ebot) / (1 - e2)
            fs = (ekz - ebot) / (1 - e2)
        else:
            fc = fs = ekz
        aw = amp[j] * omega[j]
        aw2 = aw * omega[j]
        vx += fc * c * aw * cb[j]
        vy += fc * c * aw * sb[j]
        vz += fs * s * aw
        ax += fc * s * aw2 * cb[j]
        ay += fc * s * aw2 * sb[j]
        az -= fs * c * aw2
    out[2], out[3], out[4], out[5], out[6], out[7] = vx, vy, vz, ax, ay, az


@njit(cache=True)
def _grid_phases(r_g, rot, cols, ny, keel_z, t, omega, kx, ky, phase, ec, es, gamma):
    """
    Put the cosine and sine of each component's phase at each column's bottom point in ec, es.

    The bottom points r_G + R (a_m, b_n, keel_z) form a tensor grid in the boat frame, so
    exp(i theta) = exp(i theta_0) exp(i a_m alpha) exp(i b_n beta) with alpha = k . R e_x,
    beta = k . R e_y (horizontal parts): 1 + nx + ny sines and cosines per component instead
    of nx ny. gamma (M) receives k . R e_z, the phase per metre along the boat's z axis.
    """
    nc = cols.shape[0]
    nx = nc // ny
    m = omega.shape[0]
    cy = np.empty(ny)
    sy = np.empty(ny)
    for j in range(m):
        th0 = kx[j] * (r_g[0] + rot[0, 2] * keel_z) + ky[j] * (r_g[1] + rot[1, 2] * keel_z) \
            - omega[j] * t + phase[j]
        c0, s0 = math.cos(th0), math.sin(th0)
        al = kx[j] * rot[0, 0] + ky[j] * rot[1, 0]
        be = kx[j] * rot[0, 1] + ky[j] * rot[1, 1]
        gamma[j] = kx[j] * rot[0, 2] + ky[j] * rot[1, 2]
        for n in range(ny):
            cy[n] = math.cos(cols[n, 1] * be)
            sy[n] = math.sin(cols[n, 1] * be)
        for mx in range(nx):
            ca, sa = math.cos(cols[mx * ny, 0] * al), math.sin(cols[mx * ny, 0] * al)
            c1, s1 = c0 * ca - s0 * sa, s0 * ca + c0 * sa
            for n in range(ny):
                i = mx * ny + n
                ec[i, j] = c1 * cy[n] - s1 * sy[n]
                es[i, j] = s1 * cy[n] + c1 * sy[n]


@njit(cache=True)
def hydro_kernel(r_g, rot, v_g, w_b, cols, area, geo, coef, amp, omega, kx, ky, k, cb, sb,
                 phase, depth, t, max_eta, out):
    """
    Compiled boat.hydro_loads (same equations, same order); see that function's doc.

    geo: keel_z, height, length, beam, design_draft, A_x, A_y, A_z, added (6), and the
    number of columns across the beam (the columns are a tensor grid, x-major);
    coef: 1/2 rho_w C_Dw, 1/2 rho_a C_Da, rho_w C_L, rho_w, g, plan_wet_depth.
    out (16): force (3, world), torque (3, boat), added mass (6), buoyancy, volume,
    keel clearance, wetted fraction. ``amp`` already carries the ramp.
    """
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
    wp = np.empty(8)
    cs = np.empty((2, amp.shape[0]))
    eta = np.empty(nc)
    ec = np.empty((0, 0))
    es = np.empty((0, 0))
    gamma = np.empty(0)
    if bw[low, 2] > max_eta + 1e-3:
        skip = True
        keel_clear = bw[low, 2] - _wave_eta(bw[low, 0], bw[low, 1], t, amp, omega, kx, ky, phase)
        for i in range(nc):
            eta[i] = -np.inf
    else:
        skip = False
        keel_clear = np.inf
        m = amp.shape[0]
        ec = np.empty((nc, m))
        es = np.empty((nc, m))
        gamma = np.empty(m)
        _grid_phases(r_g, rot, cols, int(geo[14]), keel_z, t, omega, kx, ky, phase, ec, es,
                     gamma)
        for i in range(nc):
            e = 0.0
            for j in range(m):
                e += amp[j] * ec[i, j]
            eta[i] = e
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
        _cross(w_b, wet_c, wxc)
        vw = np.empty(3)
        for r in range(3):
            vw[r] = v_g[r] + rot[r, 0] * wxc[0] + rot[r, 1] * wxc[1] + rot[r, 2] * wxc[2]
        if volume > 0:
            _wave_point(r_g[2] + arm[2], ec[i], es[i], s[i] / 2, gamma, amp, omega, k, cb, sb,
                        depth, cs, wp)
            vw[0] -= wp[2]
            vw[1] -= wp[3]
            vw[2] -= wp[4]
            acc_all[i, 0], acc_all[i, 1], acc_all[i, 2] = wp[5], wp[6], wp[7]
            rate_all[i] = wp[1]
        v_wet_all[i] = vw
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
        _cross(w_b, dry_c, wxc)
        vd = np.empty(3)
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
        _cross(wet_c, fd, tq)
        for r in range(3):
            torque_b[r] += tq[r]
        _cross(dry_c, fa, tq)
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
        afb = rot.T @ af
        fib = np.empty(3)
        for r in range(3):
            fib[r] = out[6 + r] * afb[r]
        force += rot @ fib
        force[0] += rho_w * volume * af[0]
        force[1] += rho_w * volume * af[1]
        if 0.0 < f_w < 1.0:
            acc_ds = 0.0
            for i in range(nc):
                if s[i] > 0 and s[i] < height:
                    _cross(w_b, bottom[i], wxc)
                    vbz = v_g[2] + rot[2, 0] * wxc[0] + rot[2, 1] * wxc[1] + rot[2, 2] * wxc[2]
                    acc_ds += area[i] * (rate_all[i] - vbz) / cosz
            df_w = acc_ds / lb / (0.5 * draft)
            if df_w > 0:
                vrb = rot.T @ vr
                ent = np.empty(3)
                for r in range(3):
                    ent[r] = geo[8 + r] * df_w * vrb[r]
                force -= rot @ ent
    tw = rot.T @ torque_w
    for r in range(3):
        out[r] = force[r]
        out[3 + r] = torque_b[r] + tw[r]
    out[12] = buoy
    out[13] = volume
    out[14] = keel_clear
    out[15] = f_w
