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

"""PNG figures of a recorded launch (matplotlib, no display needed)."""
from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .analysis import Run  # noqa: E402


def _ship_dims(run: Run) -> tuple[float, float, float, float]:
    ship = run.scenario.get('ship', {})
    boom = run.scenario.get('boom', {})
    side = 1.0 if boom.get('side', 'port') == 'port' else -1.0
    return (ship.get('beam', 20.8) / 2 * side, ship.get('draft', 4.4),
            ship.get('depth', 11.4), side)


def trajectory(run: Run, ax) -> None:
    """Boat CG in the ship's transverse plane, with the side plating and the waterline."""
    half, draft, depth, side = _ship_dims(run)
    y, z = run.boat_in_ship[:, 1], run.boat_in_ship[:, 2]
    ax.plot(y, z, lw=1.2, label='boat CG (ship frame)')
    ax.plot(y[0], z[0], 'go', label='start')
    ax.plot(y[-1], z[-1], 'rs', label='end')
    ax.plot([half, half], [-draft, depth - draft], 'k-', lw=3, label="ship's side")
    ax.axhline(0.0, color='tab:blue', lw=0.8, ls='--', label='still waterline')
    for c in run.contacts:
        if c.phase == 1:
            ax.plot(half, c.point.z, 'rx', ms=10)
    ax.set_xlabel('y, ship frame (port +) [m]')
    ax.set_ylabel('z, ship frame [m]')
    ax.set_title('Boat trajectory in the transverse plane')
    ax.set_aspect('equal', adjustable='datalim')
    ax.legend(loc='best', fontsize=8)
    ax.grid(alpha=0.3)


def sling(run: Run, ax) -> None:
    """Sling tension and payout over time."""
    ax.plot(run.sling_t, run.tension / 1e3, color='tab:red', label='tension')
    ax.set_xlabel('time [s]')
    ax.set_ylabel('tension [kN]', color='tab:red')
    ax2 = ax.twinx()
    ax2.plot(run.sling_t, run.payout, color='tab:blue', label='payout')
    ax2.set_ylabel('payout (unstretched wire) [m]', color='tab:blue')
    ax.set_title('Sling tension and payout')
    ax.grid(alpha=0.3)


def acceleration(run: Run, ax) -> None:
    """Boat acceleration magnitude with contact events marked."""
    if run.accel.size:
        ax.plot(run.accel_t, np.linalg.norm(run.accel, axis=1), lw=0.8,
                label='|a| boat CG')
    for c in run.contacts:
        if c.phase == 1:
            t = c.header.stamp.sec + 1e-9 * c.header.stamp.nanosec
            ax.axvline(t, color='r', lw=0.8, alpha=0.6)
    ax.set_xlabel('time [s]')
    ax.set_ylabel('acceleration [m/s^2]')
    ax.set_yscale('symlog', linthresh=10.0)
    ax.set_title('Boat acceleration (red: contacts)')
    ax.grid(alpha=0.3)


def ship(run: Run, ax) -> None:
    """Ship roll and heave."""
    ax.plot(run.ship_t, np.degrees(run.roll), label='roll')
    ax.set_xlabel('time [s]')
    ax.set_ylabel('roll [deg] (port up +)')
    ax2 = ax.twinx()
    ax2.plot(run.ship_t, run.ship_pos[:, 2], color='tab:green', label='heave')
    ax2.set_ylabel('heave [m]', color='tab:green')
    ax.set_title('Ship motion')
    ax.grid(alpha=0.3)


def boom(run: Run, ax, times: list[float] | None = None) -> None:
    """Boom deflection from its undeformed line (root tangent, ship frame) at chosen times."""
    if run.boom.size == 0:
        ax.text(0.5, 0.5, 'no /boom/nodes in the bag', ha='center')
        return
    cfg = run.scenario.get('boom', {})
    el = float(cfg.get('elevation', np.radians(15.0)))
    side = 1.0 if cfg.get('side', 'port') == 'port' else -1.0
    tangent = np.array([0.0, side * np.cos(el), np.sin(el)])
    normal = np.array([0.0, -side * np.sin(el), np.cos(el)])     # up, in the boom's plane
    times = times or [run.boom_t[0], run.boom_t[len(run.boom_t) // 2], run.boom_t[-1]]
    for tt in times:
        i = int(np.argmin(np.abs(run.boom_t - tt)))
        j = int(np.argmin(np.abs(run.ship_t - run.boom_t[i])))
        rel = (run.boom[i] - run.boom[i][0]) @ run.ship_rot[j]       # ship frame
        ax.plot(rel @ tangent, (rel @ normal) * 1e3, marker='o', ms=3,
                label=f't = {run.boom_t[i]:.1f} s')
    ax.set_xlabel('distance along the undeformed boom [m]')
    ax.set_ylabel('deflection, + up [mm]')
    ax.set_title('Boom deflected shape (ship frame)')
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)


def study_figure(summary: list[dict], distances: list[float], path: str | Path) -> Path:
    """Contact probability against initial distance, one line per sea state."""
    from .study import dist_key
    fig, ax = plt.subplots(figsize=(8, 5), dpi=100)
    for s in summary:
        p = np.array([s['contact_probability'][dist_key(d)] for d in distances])
        line, = ax.plot(distances, p, marker='o', label=f'sea state {s["sea_state"]}')
        ci = s.get('contact_probability_ci')
        if ci:
            lo = np.array([ci[dist_key(d)][0] for d in distances])
            hi = np.array([ci[dist_key(d)][1] for d in distances])
            ax.fill_between(distances, lo, hi, color=line.get_color(), alpha=0.15, lw=0)
        safe = s.get('safe_distance', s['safe_distance_boat_widths'])
        if safe is not None:
            ax.axvline(safe, ls=':', color=line.get_color())
    if summary and 'target' in summary[0]:
        ax.axhline(summary[0]['target'], color='0.4', lw=0.8, ls='--')
        ax.annotate(f'target {summary[0]["target"]:.0%} (upper 95 % bound below it: safe)',
                    (distances[0], summary[0]['target']), textcoords='offset points',
                    xytext=(2, 4), fontsize=8, color='0.3')
    for d, ss in ((2.0, 4), (2.5, 5)):
        ax.plot(d, 0, 'k^', ms=9)
        ax.annotate(f'paper SS{ss}', (d, 0), textcoords='offset points', xytext=(4, 8))
    ax.set_xlabel('initial distance boat side to ship side [boat widths]')
    ax.set_ylabel('probability of touching the ship [-]')
    ax.set_ylim(-0.05, 1.05)
    ax.set_title('Safe-distance study, irregular beam seas')
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return Path(path)


def tornado_figure(res: dict, path: str | Path) -> Path:
    """Safe distance at each open input's low and high, against the baseline, per sea state."""
    from .study import PAPER_SAFE
    sss = sorted({c['sea_state'] for c in res['cases']})
    beyond = max(res['distances']) + 0.25          # where "none in the sweep" is drawn
    fig, axes = plt.subplots(1, len(sss), figsize=(6 * len(sss), 5), dpi=100, squeeze=False)
    for ax, ss in zip(axes[0], sss):
        cases = [c for c in res['cases'] if c['sea_state'] == ss]
        base = next(c['safe_distance'] for c in cases if c['level'] is None)
        b = beyond if base is None else base
        names = [c['input'] for c in cases if c['level'] == 'low']

        def at(name, level):
            d = next(c['safe_distance'] for c in cases
                     if c['input'] == name and c['level'] == level)
            return beyond if d is None else d
        spans = sorted(names, key=lambda n: abs(at(n, 'high') - at(n, 'low')))
        for i, name in enumerate(spans):
            lo, hi = at(name, 'low'), at(name, 'high')
            ax.barh(i, lo - b, left=b, color='tab:blue', alpha=0.7,
                    label='low value' if i == 0 else None)
            ax.barh(i, hi - b, left=b, color='tab:orange', alpha=0.7,
                    label='high value' if i == 0 else None)
        ax.set_yticks(range(len(spans)), spans)
        ax.axvline(b, color='k', lw=1)
        if ss in PAPER_SAFE:
            ax.axvline(PAPER_SAFE[ss], color='tab:green', ls='--', label=f'paper {PAPER_SAFE[ss]}')
        ax.axvline(beyond, color='0.6', ls=':', lw=1)
        ax.set_xlabel('safe distance [boat widths] (dotted: none in the sweep)')
        ax.set_title(f'sea state {ss}: baseline {"none" if base is None else base}')
        ax.legend(loc='lower right', fontsize=8)
        ax.grid(alpha=0.3, axis='x')
    fig.suptitle(f'Sensitivity of the safe distance ({res["seeds"]} seeds a distance, observed '
                 f'p <= {res["target"]:.0%})')
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return Path(path)


def envelope_figure(res: dict, path: str | Path) -> Path:
    """Draw the launch-limit diagram: contact probability over Hs x Tp, the paper's points."""
    from ..model.scenario import SEA_STATE_TABLE
    from .study import PAPER_SAFE
    p = np.array([[np.nan if c['contact_probability'] is None else c['contact_probability']
                   for c in row] for row in res['grid']], dtype=float)
    fig, ax = plt.subplots(figsize=(7.5, 5.5), dpi=100)
    hs, tp = res['heights'], res['periods']
    im = ax.pcolormesh(tp, hs, p, shading='nearest', cmap='RdYlGn_r', vmin=0.0,
                       vmax=max(0.3, float(np.nanmax(p)) if np.isfinite(p).any() else 0.3))
    for i, h in enumerate(hs):
        for j, t in enumerate(tp):
            c = res['grid'][i][j]
            text = 'refused' if c['contact_probability'] is None else \
                f'{c["contact_probability"]:.2f}\n[{c["ci"][0]:.2f}, {c["ci"][1]:.2f}]'
            ax.text(t, h, text, ha='center', va='center', fontsize=7)
    for ss in PAPER_SAFE:
        h, t = SEA_STATE_TABLE[ss]
        ax.plot(t, h, 'k*', ms=12)
        ax.annotate(f'SS{ss} (paper safe {PAPER_SAFE[ss]} bw)', (t, h), textcoords='offset '
                    'points', xytext=(6, 6), fontsize=8)
    fig.colorbar(im, ax=ax, label='probability of touching the ship [-]')
    ax.set_xlabel('peak period Tp [s]')
    ax.set_ylabel('significant wave height Hs [m]')
    ax.set_title(f'Launch limit: contact probability from {res["distance"]} boat widths '
                 f'({res["seeds"]} seas a cell, 95 % intervals)')
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return Path(path)


FIGURES = {'trajectory': trajectory, 'sling': sling, 'acceleration': acceleration,
           'ship': ship, 'boom': boom}


def write_all(run: Run, out: str | Path) -> list[Path]:
    """Write one PNG per figure into ``out``; return the paths."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, fn in FIGURES.items():
        fig, ax = plt.subplots(figsize=(8, 5), dpi=100)
        fn(run, ax)
        fig.tight_layout()
        p = out / f'{name}.png'
        fig.savefig(p)
        plt.close(fig)
        paths.append(p)
    return paths


__all__ = ['write_all', 'FIGURES']
