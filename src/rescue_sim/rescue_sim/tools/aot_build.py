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
The ahead-of-time build of the compiled laws: one extension module, so a run starts without numba.

numba's import and its first cache load take about half a second of every process (0.56 s
of the 4.1 s a recorded 600 s headless run took). ``python -m rescue_sim.tools.aot_build``
(``make build`` runs it in the install tree) runs short launches that reach every kernel a
launch calls from Python (:data:`LAUNCHES`), takes the argument types numba compiled for
each, and compiles those entries with numba's pycc into ``_aot_kernels`` beside the model,
with a manifest: the model's source digest (model._jit.source_digest), the hash of each other
file the build depends on (:data:`EXTRA_SOURCES`: the bag's compiled packer and this file,
whose launches decide which entries exist; the core checks them as told), the CPU, numpy and
each entry's argument types. A build tool: it may import every layer of the package; the
run-time side of the build (the checked entries) is model._entries.
"""
from __future__ import annotations

import json
from pathlib import Path
import sys
import tempfile
import time
import warnings

import numpy as np

from ..apps.runner import run_headless
from ..apps.warmup import warm_up
from ..messages import template_fill
from ..messages.bag import BagWriter
from ..messages.record_sink import BagSink
from ..messages.resources import default_scenario_path
from ..messages.topics import sea_state_message, tf_static_message
from ..model import _jit
from ..model._entries import DTYPES
from ..model.output import Output
from ..model.scenario import load_scenario, with_overrides
from ..model.simulation import Simulation
from ..record.run_record import RunRecord

#: The launches whose kernels the build compiles (scenario overrides of the default launch,
#: the system test compares three of them both ways): the paths a launch takes from Python.
LAUNCHES = {
    'default': {},
    'recover': {'winch': {'mode': 'recover'}},
    'faults': {'faults': [{'type': 'brake_slip', 'at': 3.0, 'severity': 0.6},
                          {'type': 'hook_fails_to_open', 'at': 1.0}]},
    'governor': {'faults': [{'type': 'governor_failure', 'at': 2.0}]},
    'absorber': {'winch': {'shock_absorber': {'stiffness': 2.0e5}}},
    'propulsion': {'boat': {'propulsion': {'autopilot': True}}},
    'impact': {'initial': {'distance_boat_widths': 0.3}},
    'painter': {'painter': {'enabled': True}},
}
#: Files outside the model the build depends on, under the package folder: the bag's packer
#: (compiled code of the io layer) and this file (its launches decide which entries exist).
EXTRA_SOURCES = (str(Path(template_fill.__file__).relative_to(_jit.PACKAGE_DIR)),
                 str(Path(__file__).relative_to(_jit.PACKAGE_DIR)))
#: Simulated time of each launch [s] (past the release and the first contact).
LAUNCH_TIME = 20.0


def arg_spec(ty) -> object:
    """Return a numba type as the manifest holds it, or None when the build does not take it."""
    from numba.core import types
    if isinstance(ty, types.Array):
        if ty.layout == 'C' and ty.aligned and str(ty.dtype) in DTYPES:
            return ['array', str(ty.dtype), ty.ndim] + ([] if ty.mutable else ['readonly'])
        return None
    if isinstance(ty, types.BaseTuple) and not isinstance(ty, types.BaseNamedTuple):
        parts = [arg_spec(t) for t in ty.types]
        return None if any(p is None for p in parts) else ['tuple', parts]
    if ty == types.float64:
        return 'float'
    if ty == types.int64:
        return 'int'
    if ty == types.boolean:
        return 'bool'
    return None


def run_launches(duration: float = LAUNCH_TIME) -> None:
    """
    Run the warm-up, :data:`LAUNCHES` and recorded runs under numba: the argument types.

    The recorded runs: one recorded in this process, one through the bag worker (the run's
    side of it: the checks of the rows it hands over) and the worker's side here
    (:func:`record_as_the_worker`, on the launch with faults and contacts).
    """
    warm_up()
    base = load_scenario(default_scenario_path())
    with tempfile.TemporaryDirectory() as tmp:
        run_headless(base, bag=Path(tmp) / 'here', duration=2.0, worker=False)
        run_headless(base, bag=Path(tmp) / 'worker', duration=2.0)
        record_as_the_worker(with_overrides(base, LAUNCHES['faults']), Path(tmp) / 'rows',
                             duration)
    for overrides in LAUNCHES.values():
        sc = with_overrides(base, overrides)
        sim = Simulation(sc)
        sim.run(duration)
        sim.output()
        sim.system.clearance(sim.time, sim.s.q, sim.s.u)


def record_as_the_worker(scenario, bag: Path, duration: float) -> None:
    """
    Record ``duration`` [s] of a launch to ``bag`` in this process as the bag worker does.

    The worker's outputs hold read-only rows (the pipe's bytes, bag_worker), which the
    kernels of the bag's messages take as a type of their own.
    """
    sim = Simulation(scenario)
    writer = BagWriter(bag)
    record = RunRecord(scenario, BagSink(writer))
    h, tp = scenario.sea_height_period()
    sea = sea_state_message(0.0, scenario.sea, h, tp, sim.sea.waves.components, scenario.seed)
    for i in range(int(round(duration * scenario.output_rate)) + 1):
        out = sim.output() if i == 0 else sim.advance()
        row = np.frombuffer(out.row.tobytes())
        out = Output(row, out.phase, out.hook_state, out.winch_mode, out.active_faults)
        if i == 0:
            writer.write('/sea_state', 0, sea)
            writer.write('/tf_static', 0, tf_static_message(scenario))
            record.start(out)
        else:
            record.step(out, sim.take_events(), sim.take_instructor_events(),
                        sim.take_accel_samples())
    record.finish(out.time)


def extra_digests() -> dict:
    """Return {path under the package: hash} of :data:`EXTRA_SOURCES` (manifest ``extra``)."""
    return {rel: _jit.file_digest(_jit.PACKAGE_DIR / rel) for rel in EXTRA_SOURCES}


def entries() -> dict:
    """Return what numba compiled: {kernel key: (kernel, [(export name, specs, signature)])}."""
    found: dict = {}
    for kernel in _jit.kernels():
        disp = kernel._dispatcher
        if disp is None:
            continue
        key = f'{kernel.__module__}.{kernel.__qualname__}'
        stem = key.replace('rescue_sim.', '').replace('.', '__')
        for i, sig in enumerate(disp.signatures):
            specs = [arg_spec(t) for t in sig]
            if any(s is None for s in specs):
                continue
            ret = disp.overloads[sig].signature.return_type
            found.setdefault(key, (kernel, []))[1].append((f'{stem}__{i}', specs, ret(*sig)))
    return found


def build(out_dir: Path | None = None, *, verbose: bool = True) -> Path:
    """Compile the entries into ``_aot_kernels`` in out_dir (the model package); return it."""
    t0 = time.perf_counter()
    out_dir = Path(out_dir) if out_dir is not None else _jit.MODEL_DIR
    for old in out_dir.glob(_jit.AOT_MODULE + '*'):   # (a stale build never runs)
        old.unlink()
    _jit.use_numba()                        # the launches run numba's, whatever lies about
    run_launches()
    found = entries()
    numba = _jit.numba_module()
    with warnings.catch_warnings():
        warnings.simplefilter('ignore', numba.NumbaPendingDeprecationWarning)
        from numba.pycc import CC
    cc = CC(_jit.AOT_MODULE)
    cc.output_dir = str(out_dir)
    cc.target_cpu = 'host'                  # the machine's own vector units, as numba's jit
    cc.verbose = False
    for kernel, items in found.values():
        for name, _, sig in items:
            cc.export(name, sig)(kernel.py_func)
    cc.compile()
    manifest = {'digest': _jit.source_digest(), 'extra': extra_digests(), 'cpu': _jit.cpu_key(),
                'python': sys.version.split()[0],
                'numpy': np.__version__, 'numba': numba.__version__,
                'kernels': {k: [(n, s) for n, s, _ in v] for k, (_, v) in found.items()}}
    (out_dir / _jit.AOT_MANIFEST).write_text(json.dumps(manifest, indent=1))
    if verbose:
        n = sum(len(v) for _, v in found.values())
        print(f'aot: {n} entries of {len(found)} kernels compiled into {out_dir} in '
              f'{time.perf_counter() - t0:.0f} s')
    return out_dir


def up_to_date(out_dir: Path | None = None) -> bool:
    """Whether out_dir (the model package) holds a build that runs here, for this Python."""
    out_dir = Path(out_dir) if out_dir is not None else _jit.MODEL_DIR
    held = _jit.build_manifest(out_dir)
    return (held is not None and held.get('python') == sys.version.split()[0]
            and any(out_dir.glob(_jit.AOT_MODULE + '.*.so')))


def main(argv: list[str] | None = None) -> int:
    """``python -m rescue_sim.tools.aot_build [DIR] [--force]``: build unless up to date."""
    args = sys.argv[1:] if argv is None else argv
    force = '--force' in args
    rest = [a for a in args if a != '--force']
    out_dir = Path(rest[0]) if rest else None
    if not force and up_to_date(out_dir):
        print('aot: the build is up to date')
        return 0
    build(out_dir)
    return 0


if __name__ == '__main__':
    sys.exit(main())
