"""One self-contained HTML page for a recorded launch: scenario, phases, contacts, verdict."""
from __future__ import annotations

import base64
import html
import math
from pathlib import Path
import tempfile

from .analysis import Run
from .model.scenario import SafetyConfig


def verdict(run: Run) -> list[tuple[str, bool, str]]:
    """Safety checks (criterion, passed, detail) against the scenario's ``safety`` block."""
    cfg = run.scenario.get('safety') or {}
    d = SafetyConfig()
    min_clear = float(cfg.get('min_clearance', d.min_clearance))
    max_acc = float(cfg.get('max_acceleration', d.max_acceleration))
    need_release = bool(cfg.get('require_release', d.require_release))
    cs = run.contact_summary()
    clearance = run.min_clearance()
    acc = run.max_accel()
    phases = run.phase_times()
    checks = [
        ("no contact with the ship's side", cs['count'] == 0,
         f'{cs["count"]} contacts, peak force {cs["max_force"] / 1e3:.1f} kN'),
        (f'clearance >= {min_clear:.2f} m', clearance >= min_clear,
         f'minimum {clearance:.2f} m' if math.isfinite(clearance) else 'not measured'),
        (f'acceleration <= {max_acc:.1f} m/s^2', acc <= max_acc, f'maximum {acc:.1f} m/s^2'),
    ]
    if need_release:
        checks.append(('boat released', 'released' in phases,
                       f'released at {phases["released"]:.2f} s' if 'released' in phases
                       else 'not released'))
    if 'fault' in phases:
        checks.append(('no numerical fault', False, f'fault at {phases["fault"]:.2f} s'))
    return checks


def _img(path: Path) -> str:
    data = base64.b64encode(path.read_bytes()).decode()
    return f'<img alt="{path.stem}" src="data:image/png;base64,{data}" width="720">'


def write_report(run: Run, out: str | Path) -> Path:
    """Write the HTML report to ``out`` (a file path); return it."""
    from .plots import write_all
    out = Path(out)
    sc = run.scenario
    sea = sc.get('sea', {})
    init = sc.get('initial', {})
    checks = verdict(run)
    passed = all(ok for _, ok, _ in checks)
    with tempfile.TemporaryDirectory() as tmp:
        figs = [_img(p) for p in write_all(run, tmp)]
    rows = ''.join(f'<tr><td>{html.escape(k)}</td><td>{html.escape(str(v))}</td></tr>'
                   for k, v in [
                       ('bag', run.path), ('sea', f'{sea.get("spectrum")} sea state '
                                                  f'{sea.get("sea_state")}, H '
                                                  f'{sea.get("height")}, T {sea.get("period")}'),
                       ('wave direction [rad]', sea.get('direction')),
                       ('initial distance [boat widths]', init.get('distance_boat_widths')),
                       ('keel above water at start [m]', init.get('height_above_water')),
                       ('seed', sc.get('seed')), ('simulated [s]', f'{run.t[-1]:.2f}')])
    if run.sea is not None:
        rows += (f'<tr><td>sea (as simulated)</td><td>{html.escape(run.sea.spectrum)}, '
                 f'H {run.sea.height:.2f} m, T {run.sea.period:.2f} s, '
                 f'{len(run.sea.components)} components</td></tr>')
    phase_rows = ''.join(f'<tr><td>{html.escape(p)}</td><td>{t:.2f} s</td></tr>'
                         for p, t in run.phase_times().items())
    check_rows = ''.join(
        f'<tr><td>{html.escape(name)}</td><td class="{"ok" if ok else "bad"}">'
        f'{"pass" if ok else "FAIL"}</td><td>{html.escape(detail)}</td></tr>'
        for name, ok, detail in checks)
    cs = run.contact_summary()
    page = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>rescue_sim run report</title>
<style>body{{font-family:sans-serif;max-width:780px;margin:2em auto}}
table{{border-collapse:collapse;margin:1em 0}}td,th{{border:1px solid #bbb;padding:4px 8px}}
.ok{{color:#070;font-weight:bold}}.bad{{color:#b00;font-weight:bold}}</style></head><body>
<h1>Rescue-boat launch: <span class="{"ok" if passed else "bad"}">{"PASS" if passed else "FAIL"}
</span></h1>
<h2>Scenario</h2><table>{rows}</table>
<h2>Phases</h2><table><tr><th>phase</th><th>from</th></tr>{phase_rows}</table>
<h2>Contacts</h2><p>{cs["count"]} contacts; peak force {cs["max_force"] / 1e3:.1f} kN;
largest impact speed {cs["max_impact_speed"]:.2f} m/s; largest boat acceleration
{run.max_accel():.1f} m/s^2; minimum clearance to the ship's side
{run.min_clearance():.2f} m.</p>
<h2>Safety criteria</h2><table><tr><th>criterion</th><th>result</th><th>detail</th></tr>
{check_rows}</table>
<h2>Figures</h2>{"".join(figs)}
</body></html>
"""
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(page)
    return out


__all__ = ['write_report', 'verdict']
