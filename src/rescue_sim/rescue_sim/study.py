"""
Safe-distance study: launches over initial distances and seeds of irregular beam seas.

For each sea state and each initial distance (in boat widths) the launch is run headless for
every seed; a run "touches" when any part of the boat's hull reaches the ship's side while
the boat hangs, is lowered, is waterborne on the hook, or within AFTER_RELEASE seconds of the
release. Later contacts are not the launch's: a released rescue boat motors away (and the
model's Morison drag drifts an idle boat toward the ship in beam seas from the boat's side).
The safe distance of a sea state is the smallest distance from which on no run touches (at
that distance and every larger one swept). Runs are independent and
deterministic, so a local process pool and a Dask cluster give identical results.
"""
from __future__ import annotations

from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
import math
import os

import numpy as np

from .model import (scenario_from_dict, scenario_to_dict, ScenarioError, Simulation,
                    SimulationFault, with_overrides)


#: Seconds after the release during which a contact still counts as the launch's.
AFTER_RELEASE = 2.0
#: The paper's safe initial distances [boat widths] by sea state.
PAPER_SAFE = {4: 2.0, 5: 2.5}


@dataclass(frozen=True)
class Task:
    """One launch of the sweep."""

    sea_state: int
    distance: float
    seed: int
    duration: float
    base: dict


def launch_outcome(task: Task) -> dict:
    """Run one launch; return contacts, minimum clearance [m] and the final phase."""
    sc = with_overrides(scenario_from_dict(task.base), {
        'seed': task.seed, 'duration': task.duration,
        'sea': {'spectrum': 'jonswap', 'sea_state': task.sea_state, 'height': None,
                'period': None},
        'initial': {'distance_boat_widths': task.distance}})
    sim = Simulation(sc)
    fault = ''
    released_at = None
    out = sim.output()
    try:
        for _ in range(int(round(task.duration * sc.output_rate))):
            out = sim.advance()
            if out.phase == 'released' and released_at is None:
                released_at = out.time
            if released_at is not None and out.time >= released_at + AFTER_RELEASE:
                break
    except SimulationFault as exc:
        out, fault = sim.output(), str(exc)
    return {'sea_state': task.sea_state, 'distance': task.distance, 'seed': task.seed,
            'contacts': int(out.contacts), 'min_clearance': float(out.min_clearance),
            'max_contact_force': float(out.max_contact_force), 'phase': out.phase,
            'released_at': released_at, 'fault': fault}


def make_tasks(sea_states: list[int], distances: list[float], seeds: list[int],
               duration: float, base: dict | None = None) -> list[Task]:
    """Return the sweep as a flat list, in a fixed order."""
    base = base if base is not None else scenario_to_dict(scenario_from_dict({}))
    # Validate once here (bad input fails before any work is sent out).
    for ss in sea_states:
        if not 0 <= ss <= 9:
            raise ScenarioError('sea.sea_state', ss, 'must be a WMO code 0-9')
    for d in distances:
        if not (math.isfinite(d) and d >= 0):
            raise ScenarioError('initial.distance_boat_widths', d, 'must be >= 0')
    return [Task(ss, float(d), int(s), float(duration), base)
            for ss in sea_states for d in distances for s in seeds]


def run_tasks(tasks: list[Task], *, dask: str | None = None, workers: int | None = None,
              progress=None) -> list[dict]:
    """Run every task on a process pool (default) or a Dask cluster at ``dask``."""
    if dask:
        from distributed import as_completed, Client
        with Client(dask) as client:
            futures = client.map(launch_outcome, tasks, pure=True)
            index = {f.key: i for i, f in enumerate(futures)}
            results: list[dict | None] = [None] * len(tasks)
            for fut in as_completed(futures):
                results[index[fut.key]] = fut.result()
                if progress:
                    progress()
        return results  # type: ignore[return-value]
    workers = workers or os.cpu_count() or 1
    if workers == 1:
        out = []
        for t in tasks:
            out.append(launch_outcome(t))
            if progress:
                progress()
        return out
    with ProcessPoolExecutor(max_workers=workers) as pool:
        out = []
        for res in pool.map(launch_outcome, tasks, chunksize=1):
            out.append(res)
            if progress:
                progress()
        return out


def summarize(results: list[dict], distances: list[float]) -> list[dict]:
    """Per sea state: contact probability per distance and the safe distance."""
    out = []
    for ss in sorted({r['sea_state'] for r in results}):
        rows = [r for r in results if r['sea_state'] == ss]
        by_d = {d: [r for r in rows if r['distance'] == d] for d in distances}
        safe = None
        for d in sorted(distances, reverse=True):
            if by_d[d] and all(r['contacts'] == 0 for r in by_d[d]):
                safe = d
            else:
                break
        out.append({
            'sea_state': ss, 'safe_distance_boat_widths': safe,
            'contact_probability': {dist_key(d): float(np.mean([r['contacts'] > 0
                                                                for r in runs]))
                                    for d, runs in by_d.items() if runs},
            'min_clearance': {dist_key(d): float(min(r['min_clearance'] for r in runs))
                              for d, runs in by_d.items() if runs},
            'runs': len(rows), 'faults': sum(1 for r in rows if r['fault'])})
    return out


def dist_key(d: float) -> str:
    """JSON key of a distance: '1.0', '1.25', '2.5'."""
    text = f'{d:.2f}'.rstrip('0')
    return text + '0' if text.endswith('.') else text


__all__ = ['Task', 'launch_outcome', 'make_tasks', 'run_tasks', 'summarize', 'dist_key']
