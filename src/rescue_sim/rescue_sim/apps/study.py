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
Safe-distance study: launches over initial distances and seeds of irregular beam seas.

For each sea state and each initial distance (in boat widths) the launch is run headless for
every seed; a run "touches" when any part of the boat's hull reaches the ship's side while
the boat hangs, is lowered, is waterborne on the hook, or within AFTER_RELEASE seconds of the
release. Later contacts are not the launch's: a released rescue boat motors away (and the
model's Morison drag drifts an idle boat toward the ship in beam seas from the boat's side).
Each distance's contact probability carries its 95 % Wilson score interval (Wilson 1927:
centre (p + z^2/2n) / (1 + z^2/n), half-width z sqrt(p (1 - p)/n + z^2/4n^2) / (1 + z^2/n)).
The safe distance follows a stated rule: the smallest distance from which the interval's
upper bound stays below ``target`` at that distance and every larger one swept; its interval
runs from the same rule on the lower bound (the most optimistic reading of the runs) to the
rule itself. With ``adaptive`` seeds are added where an interval straddles the target, so the
runs go where the answer is decided. ``safe_distance_boat_widths`` keeps the first rule of
this study, the smallest distance from which no run touches. Runs are independent and
deterministic, so a local process pool and a Dask cluster give identical results; each
result can be streamed to a JSON-lines file as it arrives, and a study resumes from it.
"""
from __future__ import annotations

from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
import hashlib
import json
import math
import os
from pathlib import Path

import numpy as np

from ..model import (scenario_from_dict, scenario_to_dict, ScenarioError, Simulation,
                     SimulationFault, with_overrides)


#: Seconds after the release during which a contact still counts as the launch's.
AFTER_RELEASE = 2.0
#: The paper's safe initial distances [boat widths] by sea state.
PAPER_SAFE = {4: 2.0, 5: 2.5}
#: Two-sided 95 % normal quantile.
Z95 = 1.959963984540054
#: Default target contact probability of the safe-distance rule.
TARGET = 0.05


class WorkerDied(RuntimeError):
    """A pool process ended mid-run (killed, or out of memory); ``finished`` runs had come."""

    def __init__(self, finished: int, total: int):
        super().__init__(f'a worker process died (killed, or out of memory) after {finished} '
                         f'of {total} runs')
        self.finished, self.total = finished, total


@dataclass(frozen=True)
class Task:
    """One launch of the sweep."""

    sea_state: int
    distance: float
    seed: int
    duration: float
    base: dict
    height: float | None = None     # Hs [m]; None = the sea state's (WMO/Bales table)
    period: float | None = None     # Tp [s]; None = the sea state's


def launch_outcome(task: Task) -> dict:
    """Run one launch; return contacts, minimum clearance [m] and the final phase."""
    sc = with_overrides(scenario_from_dict(task.base), {
        'seed': task.seed, 'duration': task.duration,
        'sea': {'spectrum': 'jonswap',
                'sea_state': task.sea_state if task.height is None else None,
                'height': task.height, 'period': task.period},
        'initial': {'distance_boat_widths': task.distance}})
    fault = ''
    released_at = None
    try:
        sim = Simulation(sc)
    except ScenarioError as exc:              # this case cannot start: recorded, not raised
        return {'sea_state': task.sea_state, 'distance': task.distance, 'seed': task.seed,
                'duration': task.duration, 'height': task.height, 'period': task.period,
                'contacts': 0, 'min_clearance': None, 'max_contact_force': 0.0,
                'phase': 'refused', 'released_at': None, 'fault': f'refused: {exc}'}
    out = sim.output()
    try:
        for _ in range(int(round(task.duration * sc.output_rate))):
            out = sim.advance()
            if out.phase == 'released' and released_at is None:
                released_at = out.time
            if released_at is not None and out.time >= released_at + AFTER_RELEASE:
                break
    except (SimulationFault, ScenarioError) as exc:
        out, fault = sim.output(), str(exc)
    return {'sea_state': task.sea_state, 'distance': task.distance, 'seed': task.seed,
            'duration': task.duration, 'height': task.height, 'period': task.period,
            'contacts': int(out.contacts),
            'min_clearance': float(out.min_clearance),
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
              progress=None, on_result=None) -> list[dict]:
    """
    Run every task on a process pool (default) or Dask; return the results in task order.

    ``dask``: a scheduler address, or ``local`` for a LocalCluster of ``workers`` processes
    on 127.0.0.1. ``progress()`` is called and ``on_result(result)`` given each result as it
    arrives (the stream a study resumes from). A pool process that dies raises
    :class:`WorkerDied` once the results that came before it have been handed on.
    """
    def done(res: dict) -> None:
        if on_result:
            on_result(res)
        if progress:
            progress()
    if dask:
        from distributed import as_completed, Client, LocalCluster
        cluster = None
        if dask == 'local':
            cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1,
                                   threads_per_worker=1, processes=True, host='127.0.0.1',
                                   dashboard_address=None)
        try:
            with Client(cluster if cluster is not None else dask) as client:
                futures = client.map(launch_outcome, tasks, pure=True)
                index = {f.key: i for i, f in enumerate(futures)}
                results: list[dict | None] = [None] * len(tasks)
                for fut in as_completed(futures):
                    results[index[fut.key]] = res = fut.result()
                    done(res)
        finally:
            if cluster is not None:
                cluster.close()
        return results  # type: ignore[return-value]
    workers = workers or os.cpu_count() or 1
    if workers == 1:
        out = []
        for t in tasks:
            out.append(launch_outcome(t))
            done(out[-1])
        return out
    out = []
    try:
        with ProcessPoolExecutor(max_workers=workers) as pool:
            for res in pool.map(launch_outcome, tasks, chunksize=1):
                out.append(res)
                done(res)
    except BrokenProcessPool:
        raise WorkerDied(len(out), len(tasks)) from None
    return out


def counted(runs: list[dict]) -> list[dict]:
    """Return the runs that ran: a case refused at set-up is neither a touch nor a miss."""
    return [r for r in runs if r.get('phase') != 'refused']


def wilson_interval(k: int, n: int, z: float = Z95) -> tuple[float, float]:
    """Return the Wilson score interval of k successes in n trials (module doc)."""
    if n <= 0:
        return 0.0, 1.0
    p = k / n
    d = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / d
    half = z * math.sqrt(p * (1.0 - p) / n + z * z / (4.0 * n * n)) / d
    return max(0.0, centre - half), min(1.0, centre + half)


def _smallest_from(distances: list[float], ok: dict[float, bool]) -> float | None:
    """Return the smallest distance from which ``ok`` holds at it and every larger one."""
    best = None
    for d in sorted(distances, reverse=True):
        if ok[d]:
            best = d
        else:
            break
    return best


def safe_distance(counts: dict[float, tuple[int, int]], target: float = TARGET) -> dict:
    """
    Return the safe distance by the module's rule from {distance: (touching runs, runs)}.

    ``safe``: the smallest distance from which the upper 95 % bound stays below ``target``;
    ``interval``: [the same rule on the lower bound, safe] (None where no swept distance
    qualifies).
    """
    ds = sorted(counts)
    ci = {d: wilson_interval(*counts[d]) for d in ds}
    safe = _smallest_from(ds, {d: ci[d][1] < target for d in ds})
    optimistic = _smallest_from(ds, {d: ci[d][0] < target for d in ds})
    return {'safe': safe, 'interval': [optimistic, safe], 'target': target}


def straddling(counts: dict[float, tuple[int, int]], target: float = TARGET) -> list[float]:
    """Return the distances whose 95 % interval contains ``target`` (undecided)."""
    return [d for d, (k, n) in sorted(counts.items())
            if wilson_interval(k, n)[0] <= target <= wilson_interval(k, n)[1]]


def task_key(t: Task) -> tuple:
    """Return the identity of a run inside a study file (the base scenario is the file's)."""
    return (t.sea_state, float(t.distance), t.seed, float(t.duration))


def base_digest(base: dict) -> str:
    """Return a short digest of a base scenario (a study file names the base it ran)."""
    return hashlib.sha256(json.dumps(base, sort_keys=True, default=str).encode()
                          ).hexdigest()[:16]


class RunStream:
    """
    A JSON-lines file of a study's runs: the base's digest, then one result a line.

    Opened for resuming, it reads the results already there (refusing a file of another
    base); every new result is appended and flushed at once, so an interrupted study loses at
    most the runs in flight.
    """

    def __init__(self, path: str | Path, base: dict, resume: bool):
        self.path = Path(path)
        digest = base_digest(base)
        self.done: dict[tuple, dict] = {}
        if resume and self.path.exists():
            lines = self.path.read_text().splitlines()
            head = json.loads(lines[0]) if lines else {}
            if head.get('base') != digest:
                raise ValueError(f'{self.path}: a study of another base scenario '
                                 f'(digest {head.get("base")} != {digest}); not resumed')
            for line in lines[1:]:
                try:
                    r = json.loads(line)
                except ValueError:
                    continue                  # a line cut by the interruption
                self.done[(r['sea_state'], float(r['distance']), r['seed'],
                           float(r['duration']))] = r
            self.fh = open(self.path, 'a')
        else:
            self.fh = open(self.path, 'w')
            self.fh.write(json.dumps({'base': digest}) + '\n')
            self.fh.flush()

    def add(self, result: dict) -> None:
        self.fh.write(json.dumps(result) + '\n')
        self.fh.flush()

    def close(self) -> None:
        self.fh.close()


def run_study(sea_states: list[int], distances: list[float], seeds: list[int],
              duration: float, base: dict | None = None, *, target: float = TARGET,
              adaptive: bool = False, batch: int = 20, max_seeds: int = 200,
              dask: str | None = None, workers: int | None = None,
              stream: RunStream | None = None, bar=None) -> list[dict]:
    """
    Run the sweep (and, with ``adaptive``, more seeds where an interval straddles target).

    Every (sea state, distance) starts with ``seeds``; while adaptive, each undecided one gets
    ``batch`` more (the next seed numbers) up to ``max_seeds``. Runs already in ``stream``
    (a resumed study) are not run again. ``bar``: a tqdm bar whose total grows with the runs.
    """
    first = make_tasks(sea_states, distances, seeds, duration, base)
    base = first[0].base if first else base
    seeds_at = {(ss, float(d)): list(seeds) for ss in sea_states for d in distances}
    results: dict[tuple, dict] = dict(stream.done) if stream is not None else {}
    while True:
        todo = [Task(ss, d, sd, float(duration), base) for (ss, d), sl in seeds_at.items()
                for sd in sl if (ss, d, sd, float(duration)) not in results]
        if bar is not None:
            bar.total = sum(len(sl) for sl in seeds_at.values())
            bar.n = sum(1 for k in results if (k[0], k[1]) in seeds_at)
            bar.refresh()
        if todo:
            new = run_tasks(todo, dask=dask, workers=workers,
                            progress=bar.update if bar is not None else None,
                            on_result=stream.add if stream is not None else None)
            results.update({task_key(t): r for t, r in zip(todo, new)})
        if not adaptive:
            break
        grew = False
        for ss in sea_states:
            counts = {}
            for d in distances:
                runs = counted([results[(ss, float(d), sd, float(duration))]
                                for sd in seeds_at[(ss, float(d))]])
                counts[float(d)] = (sum(r['contacts'] > 0 for r in runs), len(runs))
            for d in straddling(counts, target):
                sl = seeds_at[(ss, d)]
                room = max_seeds - len(sl)
                if room > 0:
                    sl.extend(range(max(sl) + 1, max(sl) + 1 + min(batch, room)))
                    grew = True
        if not grew:
            break
    return [results[(ss, float(d), sd, float(duration))] for (ss, d), sl in seeds_at.items()
            for sd in sl]


def summarize(results: list[dict], distances: list[float], target: float = TARGET
              ) -> list[dict]:
    """Per sea state: contact probability per distance with its interval; safe distances."""
    out = []
    for ss in sorted({r['sea_state'] for r in results}):
        rows = [r for r in results if r['sea_state'] == ss]
        by_d = {d: counted([r for r in rows if r['distance'] == d]) for d in distances}
        safe = None
        for d in sorted(distances, reverse=True):
            if by_d[d] and all(r['contacts'] == 0 for r in by_d[d]):
                safe = d
            else:
                break
        counts = {d: (sum(r['contacts'] > 0 for r in runs), len(runs))
                  for d, runs in by_d.items() if runs}
        rule = safe_distance(counts, target)
        out.append({
            'sea_state': ss, 'safe_distance_boat_widths': safe,
            'safe_distance': rule['safe'], 'safe_distance_interval': rule['interval'],
            'target': target,
            'contact_probability': {dist_key(d): float(np.mean([r['contacts'] > 0
                                                                for r in runs]))
                                    for d, runs in by_d.items() if runs},
            'contact_probability_ci': {dist_key(d): list(wilson_interval(*counts[d]))
                                       for d in counts},
            'seeds': {dist_key(d): counts[d][1] for d in counts},
            'min_clearance': {dist_key(d): float(min(r['min_clearance'] for r in runs))
                              for d, runs in by_d.items() if runs},
            'runs': len(rows), 'faults': sum(1 for r in rows if r['fault'])})
    return out


#: Inputs the paper leaves open: name -> (scenario path, low, high, unit). The davit's x
#: moves the boom root along the ship (its y and z stay at the deck edge).
SENSITIVITY_INPUTS: dict[str, tuple[str, float, float, str]] = {
    'ship GM': ('ship.gm', 1.0, 2.5, 'm'),
    'roll damping': ('ship.roll_damping', 0.04, 0.16, '-'),
    'davit position x': ('boom.root.x', -35.0, -5.0, 'm'),
    'boom elevation': ('boom.elevation', math.radians(5.0), math.radians(25.0), 'rad'),
    'lowering speed': ('winch.speed', 0.4, 1.0, 'm/s'),
    'boat mass': ('boat.mass', 1800.0, 2500.0, 'kg'),
    'JONSWAP gamma': ('sea.gamma', 1.0, 7.0, '-'),
    'wave heading': ('sea.direction', -math.pi / 2 - math.radians(15.0),
                     -math.pi / 2 + math.radians(15.0), 'rad'),
}


def with_input(base: dict, path: str, value: float) -> dict:
    """Return a copy of a base scenario dict with one input of SENSITIVITY_INPUTS set."""
    import copy
    out = copy.deepcopy(base)
    if path == 'boom.root.x':
        root = scenario_from_dict(base).boom_root()
        out.setdefault('boom', {})['root'] = [float(value), root[1], root[2]]
        return out
    block, key = path.split('.')
    out.setdefault(block, {})[key] = float(value)
    return out


def point_safe_distance(counts: dict[float, tuple[int, int]], target: float = TARGET
                        ) -> float | None:
    """Return the smallest distance from which the observed probability stays <= target."""
    return _smallest_from(sorted(counts), {d: k / n <= target if n else False
                                           for d, (k, n) in counts.items()})


def sensitivity(sea_states: list[int], distances: list[float], seeds: list[int],
                duration: float, base: dict | None = None, *, target: float = TARGET,
                inputs: dict | None = None, dask: str | None = None,
                workers: int | None = None, bar=None) -> dict:
    """
    Return the safe distance per sea state at the baseline and at each input's low and high.

    The rule here is the observed probability's (<= target from that distance on), since a
    sensitivity sweep cannot afford the seeds the upper-bound rule needs; each case also
    reports its contact probability per distance. All cases run as one task list.
    """
    base = base if base is not None else scenario_to_dict(scenario_from_dict({}))
    inputs = SENSITIVITY_INPUTS if inputs is None else inputs
    cases = [('baseline', None, None)] + [(name, 'low', lo) for name, (_, lo, _, _)
                                          in inputs.items()] \
        + [(name, 'high', hi) for name, (_, _, hi, _) in inputs.items()]
    tasks, owner = [], []
    for name, level, value in cases:
        b = base if level is None else with_input(base, inputs[name][0], value)
        scenario_from_dict(b)                       # refuse a bad case before any work
        for t in make_tasks(sea_states, distances, seeds, duration, b):
            tasks.append(t)
            owner.append((name, level))
    if bar is not None:
        bar.total = len(tasks)
        bar.refresh()
    results = run_tasks(tasks, dask=dask, workers=workers,
                        progress=bar.update if bar is not None else None)
    out: dict = {'target': target, 'seeds': len(seeds), 'distances': list(distances),
                 'rule': 'observed contact probability <= target from that distance on',
                 'cases': []}
    for name, level, value in cases:
        for ss in sea_states:
            runs = counted([r for r, o in zip(results, owner) if o == (name, level)
                            and r['sea_state'] == ss])
            counts = {float(d): (sum(r['contacts'] > 0 for r in runs if r['distance'] == d),
                                 sum(1 for r in runs if r['distance'] == d))
                      for d in distances}
            out['cases'].append({
                'input': name, 'level': level, 'value': value,
                'path': None if level is None else inputs[name][0],
                'unit': None if level is None else inputs[name][3], 'sea_state': ss,
                'safe_distance': point_safe_distance(counts, target),
                'refused': sum(1 for r, o in zip(results, owner) if o == (name, level)
                               and r['sea_state'] == ss and r.get('phase') == 'refused'),
                'contact_probability': {dist_key(d): k / n if n else None
                                        for d, (k, n) in counts.items()}})
    return out


def envelope(heights: list[float], periods: list[float], distance: float, seeds: list[int],
             duration: float, base: dict | None = None, *, dask: str | None = None,
             workers: int | None = None, bar=None) -> dict:
    """
    Return the contact probability (with its 95 % interval) over Hs x Tp at one distance.

    The launch-limit diagram an operator reads: JONSWAP beam seas of each significant height
    and peak period, ``seeds`` random seas each, the boat starting ``distance`` boat widths off.
    """
    base = base if base is not None else scenario_to_dict(scenario_from_dict({}))
    for name, values in (('sea.height', heights), ('sea.period', periods)):
        for v in values:
            if not (math.isfinite(v) and v > 0):
                raise ScenarioError(name, v, 'must be > 0')
    if not (math.isfinite(distance) and distance >= 0):
        raise ScenarioError('initial.distance_boat_widths', distance, 'must be >= 0')
    tasks = [Task(4, float(distance), int(sd), float(duration), base, float(h), float(tp))
             for h in heights for tp in periods for sd in seeds]
    if bar is not None:
        bar.total = len(tasks)
        bar.refresh()
    results = run_tasks(tasks, dask=dask, workers=workers,
                        progress=bar.update if bar is not None else None)
    grid = []
    for h in heights:
        row = []
        for tp in periods:
            runs = counted([r for r in results if r['height'] == h and r['period'] == tp])
            k, n = sum(r['contacts'] > 0 for r in runs), len(runs)
            row.append({'height': h, 'period': tp,
                        'contact_probability': k / n if n else None,
                        'ci': list(wilson_interval(k, n)), 'runs': n,
                        'faults': sum(1 for r in runs if r['fault'])})
        grid.append(row)
    return {'distance': distance, 'seeds': len(seeds), 'heights': list(heights),
            'periods': list(periods), 'grid': grid}


def dist_key(d: float) -> str:
    """JSON key of a distance: '1.0', '1.25', '2.5'."""
    text = f'{d:.2f}'.rstrip('0')
    return text + '0' if text.endswith('.') else text


__all__ = ['Task', 'launch_outcome', 'make_tasks', 'run_tasks', 'summarize', 'dist_key',
           'wilson_interval', 'safe_distance', 'straddling', 'RunStream', 'task_key', 'TARGET',
           'run_study', 'sensitivity', 'SENSITIVITY_INPUTS', 'with_input',
           'point_safe_distance', 'envelope', 'WorkerDied', 'Z95']
