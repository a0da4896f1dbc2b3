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
The checked call of a kernel built ahead of time: the build's entry behind its argument checks.

An ahead-of-time entry (numba's pycc) does not check its arguments (a non-contiguous array
would be read as a contiguous one, a wrong dtype as garbage), so :func:`guarded_entry` checks
them in Python before each call: an array the previous call passed is the same object and
passes at once, any other is checked for its dtype, dimensions, C order, alignment and
writability, a scalar for its type; arguments the build did not compile for go to numba's
dispatcher, which compiles for them as before. The build itself is a tool outside the core
(rescue_sim.tools.aot_build); this is the run-time side, which _jit binds a Kernel to.
"""
from __future__ import annotations

import numpy as np

#: The dtypes an entry's array arguments may have, by the manifest's name.
DTYPES = {'float64': np.dtype(np.float64), 'int64': np.dtype(np.int64),
          'uint8': np.dtype(np.uint8)}


def _array_flags(spec: list) -> int:
    """Return numpy's flags an array of ``spec`` must have (C order, aligned, writeable)."""
    return _READ_FLAGS if spec[3:] == ['readonly'] else _READ_FLAGS | _WRITEABLE


def _array_ok(value, spec: list) -> bool:
    if (type(value) is not np.ndarray or value.ndim != spec[2]
            or value.dtype != DTYPES[spec[1]]):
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
                 **DTYPES}
        exec(source, scope)                                 # noqa: S102 - our own source
        call = scope['entry']
    return call


__all__ = ['guarded_entry', 'DTYPES']
