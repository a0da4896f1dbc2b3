"""
The compiled laws built ahead of time: one extension module, so a run starts without numba.

numba's import and its first cache load take about half a second of every process (0.56 s
of the 4.1 s a recorded 600 s headless run took). ``python -m rescue_sim.model.aot``
(``make build`` runs it in the install tree) runs short launches that reach every kernel a
launch calls from Python (:data:`LAUNCHES`), takes the argument types numba compiled for
each, and compiles those entries with numba's pycc into ``_aot_kernels`` beside the model,
with a manifest: the sources' digest (_jit.build_digest) and each entry's argument types.

An ahead-of-time entry does not check its arguments (a non-contiguous array would be read as
a contiguous one), so :func:`guarded_entry` checks them in Python before each call: an array
the previous call passed is the same object and passes at once, any other is checked for its
dtype, dimensions, C order, alignment and writability, a scalar for its type; arguments the
build did not compile for go to numba's dispatcher, which compiles for them as before.
"""
from __future__ import annotations

import json
from pathlib import Path
import sys
import time

import numpy as np

from . import _jit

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
#: Simulated time of each launch [s] (past the release and the first contact).
LAUNCH_TIME = 20.0

_DTYPES = {'float64': np.dtype(np.float64), 'int64': np.dtype(np.int64),
           'uint8': np.dtype(np.uint8)}


def arg_spec(ty) -> object:
    """Return a numba type as the manifest holds it, or None when the build does not take it."""
    from numba.core import types
    if isinstance(ty, types.Array):
        if ty.layout == 'C' and ty.aligned and str(ty.dtype) in _DTYPES:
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


# -- at run time: the checked entry ---------------------------------------------------------
def _array_flags(spec: list) -> int:
    """Return numpy's flags an array of ``spec`` must have (C order, aligned, writeable)."""
    return _READ_FLAGS if spec[3:] == ['readonly'] else _READ_FLAGS | _WRITEABLE


def _array_ok(value, spec: list) -> bool:
    if (type(value) is not np.ndarray or value.ndim != spec[2]
            or value.dtype != _DTYPES[spec[1]]):
        return False
    need = _array_flags(spec)
    return value.flags.num & need == need


def _scalar_ok(value, kind: str) -> bool:
    """Whether ``value`` is an int or a bool (``kind``), Python's or numpy's (not a float)."""
    if kind == 'int':
        return isinstance(value, (int, np.integer)) and not isinstance(value, (bool, np.bool_))
    return isinstance(value, (bool, np.bool_))


def _check(value, spec, held: list, slot: int) -> bool:
    """Whether ``value`` has the type of a scalar or array ``spec`` (an array found ok is held)."""
    if isinstance(spec, str):
        return _scalar_ok(value, spec)
    if _array_ok(value, spec):
        held[slot] = value
        return True
    return False


_FAST = {'int': 'type({a}) is int', 'bool': 'type({a}) is bool'}
#: numpy's flags an array passed to an entry must have: C-contiguous and aligned, and
#: writeable unless the entry was compiled for a read-only array (as the bag worker's rows).
_READ_FLAGS, _WRITEABLE = 0x0001 | 0x0100, 0x0400


def _entry_source(n_args: int, specs: list) -> tuple[str, list]:
    """
    Return the source of one signature's checked call, and the spec of each of its slots.

    Straight-line, one test an argument (a tuple's elements each, as arguments): an array or
    a tuple is the previous call's (held in its slot) or passes inline tests (an array's
    type, dimensions, dtype and flags; a tuple's length and elements) and is held; anything
    the inline tests miss goes to :func:`_check` before the call goes to numba. A float is
    not tested: the entry converts any real number (int, bool, numpy's) to a float as
    Python's float() does and raises TypeError for anything else.
    """
    args = ', '.join(f'a{i}' for i in range(n_args))
    fallback = f'return fallback({args})'
    lines = [f'def entry({args}):']
    slots: list = []

    def emit(expr: str, spec, pad: str) -> None:
        if spec == 'float':
            return
        k = len(slots)
        slots.append(spec)
        slow = f'check({expr}, specs[{k}], held, {k})'
        if isinstance(spec, str):
            lines.extend([f'{pad}if not ({_FAST[spec].format(a=expr)} or {slow}):',
                          f'{pad}    {fallback}'])
        elif spec[0] == 'array':
            dtype, ndim, need = spec[1], spec[2], _array_flags(spec)
            inline = (f'type({expr}) is ndarray and {expr}.ndim == {ndim} and '
                      f'({expr}.dtype is {dtype} or {expr}.dtype == {dtype}) and '
                      f'{expr}.flags.num & {need} == {need}')
            lines.extend([f'{pad}if {expr} is not held[{k}]:', f'{pad}    if {inline}:',
                          f'{pad}        held[{k}] = {expr}', f'{pad}    elif not {slow}:',
                          f'{pad}        {fallback}'])
        else:
            parts = spec[1]
            lines.extend([f'{pad}if {expr} is not held[{k}]:',
                          f'{pad}    if type({expr}) is not tuple or len({expr}) != {len(parts)}:',
                          f'{pad}        {fallback}'])
            for j, part in enumerate(parts):
                emit(f'{expr}[{j}]', part, pad + '    ')
            lines.append(f'{pad}    held[{k}] = {expr}')

    for i, spec in enumerate(specs):
        emit(f'a{i}', spec, '    ')
    lines.append(f'    return compiled({args})')
    return '\n'.join(lines), slots


def guarded_entry(kernel, module, entries: list):
    """
    Return the call a Kernel runs with the build: the compiled entry after the checks.

    entries: the manifest's [(exported name, argument specs)] of the kernel; with more than
    one signature, the first whose checks pass runs; arguments none fits go to numba.
    """
    def fallback(*args):
        return kernel.dispatcher(*args)

    call = fallback
    for name, specs in reversed(entries):
        source, slots = _entry_source(len(specs), specs)
        scope = {'check': _check, 'specs': slots, 'held': [None] * len(slots),
                 'fallback': call, 'compiled': getattr(module, name), 'ndarray': np.ndarray,
                 **_DTYPES}
        exec(source, scope)                                 # noqa: S102 - our own source
        call = scope['entry']
    return call


# -- at build time ----------------------------------------------------------------------------
def run_launches(duration: float = LAUNCH_TIME) -> None:
    """
    Run the warm-up, :data:`LAUNCHES` and recorded runs under numba: the argument types.

    The recorded runs: one recorded in this process, one through the bag worker (the run's
    side of it: the checks of the rows it hands over) and the worker's side here
    (:func:`record_as_the_worker`, on the launch with faults and contacts).
    """
    import tempfile
    from ..resources import default_scenario_path
    from ..runner import run_headless
    from ..warmup import warm_up
    from .scenario import load_scenario, with_overrides
    from .simulation import Simulation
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
    from ..bag import BagWriter
    from ..run_record import RunRecord
    from ..topics import sea_state_message, tf_static_message
    from .output import Output
    from .simulation import Simulation
    sim = Simulation(scenario)
    record = RunRecord(scenario, BagWriter(bag))
    h, tp = scenario.sea_height_period()
    sea = sea_state_message(0.0, scenario.sea, h, tp, sim.sea.waves.components, scenario.seed)
    for i in range(int(round(duration * scenario.output_rate)) + 1):
        out = sim.output() if i == 0 else sim.advance()
        row = np.frombuffer(out.row.tobytes())
        out = Output(row, out.phase, out.hook_state, out.winch_mode, out.active_faults)
        if i == 0:
            record.start(out, sea, tf_static_message(scenario))
        else:
            record.step(out, sim.take_events(), sim.take_instructor_events(),
                        sim.take_accel_samples())
    record.finish(out.time)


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
    import warnings
    t0 = time.perf_counter()
    out_dir = Path(out_dir) if out_dir is not None else _jit._HERE
    for old in out_dir.glob(_jit.AOT_MODULE + '*'):   # (a stale build never runs)
        old.unlink()
    _jit._aot = False                       # the launches run numba's, whatever lies about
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
    manifest = {'digest': _jit.build_digest(), 'cpu': _jit.cpu_key(),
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
    out_dir = Path(out_dir) if out_dir is not None else _jit._HERE
    held = _jit.build_manifest(out_dir)
    return (held is not None and held.get('python') == sys.version.split()[0]
            and any(out_dir.glob(_jit.AOT_MODULE + '.*.so')))


def main(argv: list[str] | None = None) -> int:
    """``python -m rescue_sim.model.aot [DIR] [--force]``: build unless up to date."""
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
