#!/usr/bin/env python3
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
Every scenario a user could write near the edges: `rescue-sim check` refuses it, or it runs.

Each numeric key of a base scenario at its bounds (an open bound nudged inside) and at 0.1 and
10 times its default (lists: each element scaled by 0.1, 0.3, 3 and 10), one key at a time;
then ``--triples N`` random triples of such values. A case either is refused naming a key (at
load or at set-up, as `check` does) or must run ``--duration`` simulated seconds without a
SimulationFault or an exception. Prints the cases that did neither, and the counts; exit 1 if
there were any. A case over 90 s of wall time is reported as slow (it runs, slowly).

    python scripts/sweep_keys.py                      # the default launch, 30 s each
    python scripts/sweep_keys.py --base src/rescue_sim/config/recovery.yaml --duration 60
    python scripts/sweep_keys.py --triples 300 --seed 4

Takes a few minutes on two cores (a process each). Run it after `source ros2_ws/activate`.
"""
from __future__ import annotations

import argparse
import dataclasses
from multiprocessing import Pool
import random
import signal
import sys
import traceback

from rescue_sim.messages.resources import default_scenario_path
from rescue_sim.model import scenario as schema, ScenarioError, Simulation, SimulationFault
from tqdm import tqdm

#: Wall time [s] after which a case counts as slow and stops.
SLOW = 90


def numeric_keys(cls=schema.Scenario, prefix: str = ''):
    """Yield (key, default, field metadata) of every numeric scalar or list key."""
    for f in dataclasses.fields(cls):
        d = f.default if f.default is not dataclasses.MISSING else f.default_factory()
        if dataclasses.is_dataclass(d):
            yield from numeric_keys(type(d), f'{prefix}{f.name}.')
        elif isinstance(d, list) and d and all(isinstance(x, (int, float)) for x in d):
            yield f'{prefix}{f.name}', d, {'list': True}
        elif (isinstance(d, (int, float)) and not isinstance(d, bool)) or (
                d is None and (f.metadata.get('lo') is not None
                               or f.metadata.get('hi') is not None)):
            yield f'{prefix}{f.name}', d, f.metadata


def edge_values(default, meta) -> list:
    """Return the values a key is tried at (module doc)."""
    if meta.get('list'):
        return [[x * k for x in default] for k in (0.1, 0.3, 3.0, 10.0)]
    lo, hi = meta.get('lo'), meta.get('hi')
    out = set()
    if lo is not None:
        out.add(lo * 1.0001 + 1e-9 if meta.get('lo_open') else lo)
    if hi is not None:
        out.add(hi)
    if isinstance(default, (int, float)) and default:
        out |= {default * 10, default * 0.1}
    return sorted(out)


KEYS = {k for k, _, _ in numeric_keys()} | {f.name for f in dataclasses.fields(schema.Scenario)}


def _timeout(*_):
    raise TimeoutError


def run_case(args) -> tuple[list, str, str]:
    """Return (the case's (key, value) pairs, its outcome, a line on it)."""
    base, pairs, duration = args
    signal.signal(signal.SIGALRM, _timeout)
    signal.alarm(SLOW)
    data = schema.yaml_load(open(base).read()) or {}
    for key, value in pairs:
        node = data
        *path, last = key.split('.')
        for part in path:
            node[part] = dict(node.get(part) or {})
            node = node[part]
        node[last] = value
    try:
        sim = Simulation(schema.scenario_from_dict(data))
        for _ in range(max(1, round(duration * sim.sc.output_rate))):
            out = sim.advance()
        return pairs, 'ran', f'{out.phase} at {out.time:.1f} s'
    except ScenarioError as exc:
        return pairs, 'refused', str(exc).split(':')[0]
    except ValueError as exc:             # refused only when it names a key first
        named = str(exc).split(':')[0]
        if named in KEYS:
            return pairs, 'refused', named
        return pairs, 'ERROR', traceback.format_exc(limit=-2).strip().replace('\n', ' | ')
    except SimulationFault as exc:
        return pairs, 'FAULT', str(exc)
    except TimeoutError:
        return pairs, 'slow', f'over {SLOW} s of wall time'
    except Exception:  # noqa: BLE001 - what the sweep is looking for
        return pairs, 'ERROR', traceback.format_exc(limit=-2).strip().replace('\n', ' | ')
    finally:
        signal.alarm(0)


def main(argv=None) -> int:
    """Run the sweep (module doc)."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    ap.add_argument('--base', default=default_scenario_path(), help='base scenario file')
    ap.add_argument('--duration', type=float, default=30.0, help='simulated seconds a case')
    ap.add_argument('--triples', type=int, default=0, help='random triples instead of keys')
    ap.add_argument('--seed', type=int, default=1, help='seed of the triples')
    args = ap.parse_args(argv)
    space = [(k, edge_values(d, m)) for k, d, m in numeric_keys()]
    space = [(k, vs) for k, vs in space if vs]
    if args.triples:
        rng = random.Random(args.seed)
        cases = [[(k, rng.choice(vs)) for k, vs in rng.sample(space, 3)]
                 for _ in range(args.triples)]
    else:
        cases = [[(k, v)] for k, vs in space for v in vs]
    counts: dict[str, int] = {}
    bad = []
    with Pool(2) as pool:
        jobs = pool.imap_unordered(run_case, [(args.base, c, args.duration) for c in cases])
        for pairs, outcome, line in tqdm(jobs, total=len(cases), unit='case'):
            counts[outcome] = counts.get(outcome, 0) + 1
            if outcome not in ('ran', 'refused'):
                bad.append(f'{outcome:6s} {pairs}: {line}')
    print('\n'.join(bad))
    print(', '.join(f'{n} {k}' for k, n in sorted(counts.items())))
    return 1 if any(b.split()[0] in ('FAULT', 'ERROR') for b in bad) else 0


if __name__ == '__main__':
    sys.exit(main())
