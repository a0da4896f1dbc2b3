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

"""The ahead-of-time kernels' checks: only arguments of the compiled types reach a build."""
import json
import subprocess
import sys

import numpy as np
import pytest

from rescue_sim.model import _entries as aot, _jit

SPECS = ['float', 'int', ['array', 'float64', 1], ['array', 'int64', 2], 'bool',
         ['tuple', [['array', 'float64', 1], 'float']]]


class _Fake:
    """A kernel's stand-ins: the build's entry and numba's dispatcher, each counting calls."""

    def __init__(self):
        self.calls = []
        self.dispatcher = lambda *args: self.calls.append('numba') or 'numba'
        self.module = type('Module', (), {})()
        self.module.k__0 = lambda *args: self.calls.append('built') or 'built'
        self.module.k__1 = lambda *args: self.calls.append('second') or 'second'


def _args():
    return [1.5, 3, np.zeros(4), np.zeros((2, 3), dtype=np.int64), True, (np.ones(2), 2.0)]


def test_arguments_of_the_compiled_types_run_the_build():
    fake = _Fake()
    call = aot.guarded_entry(fake, fake.module, [('k__0', SPECS)])
    args = _args()
    assert call(*args) == 'built'
    assert call(*args) == 'built'              # (the same arrays: held, passed at once)
    args[0] = 2                                # an int for a float: converted by the entry
    args[1] = np.int64(4)                      # numpy's int for an int
    args[4] = np.bool_(False)
    assert call(*args) == 'built'
    assert fake.calls == ['built'] * 3


@pytest.mark.parametrize('slot, value', [
    (1, 2.0),                                  # a float for an int
    (1, True),                                 # a bool for an int
    (2, np.zeros(4, dtype=np.float32)),        # another dtype
    (2, np.zeros((4, 1))),                     # another number of dimensions
    (2, np.zeros(8)[::2]),                     # not contiguous
    (2, [0.0, 0.0]),                           # not an array
    (3, np.zeros((3, 2), dtype=np.int64).T),   # Fortran order
    (4, 1),                                    # an int for a bool
    (5, (np.ones(2),)),                        # a tuple of another length
    (5, (np.ones(2, dtype=np.int64), 2.0)),    # a tuple with an array of another dtype
])
def test_any_other_argument_goes_to_numba(slot, value):
    fake = _Fake()
    call = aot.guarded_entry(fake, fake.module, [('k__0', SPECS)])
    args = _args()
    assert call(*args) == 'built'
    args[slot] = value
    assert call(*args) == 'numba'
    assert fake.calls == ['built', 'numba']


def test_a_read_only_array_goes_to_numba():
    fake = _Fake()
    call = aot.guarded_entry(fake, fake.module, [('k__0', SPECS)])
    args = _args()
    args[2].flags.writeable = False            # (numba compiles a read-only variant for it)
    assert call(*args) == 'numba'


def test_an_entry_compiled_for_read_only_arrays_takes_both():
    fake = _Fake()
    call = aot.guarded_entry(fake, fake.module, [('k__0', [['array', 'float64', 1, 'readonly']])])
    frozen = np.frombuffer(np.zeros(3).tobytes())      # (as the bag worker's rows)
    assert not frozen.flags.writeable
    assert call(frozen) == 'built' and call(np.zeros(3)) == 'built'
    assert call(np.zeros(6)[::2]) == 'numba'


def test_the_first_signature_that_fits_runs():
    fake = _Fake()
    call = aot.guarded_entry(fake, fake.module, [('k__0', [['array', 'float64', 1]]),
                                                 ('k__1', [['array', 'int64', 1]])])
    assert call(np.zeros(2)) == 'built'
    assert call(np.zeros(2, dtype=np.int64)) == 'second'
    assert call(np.zeros(2, dtype=np.uint8)) == 'numba'


def test_a_build_of_other_sources_or_for_another_cpu_is_not_taken(tmp_path):
    folder = tmp_path / 'model'
    folder.mkdir()
    (tmp_path / 'packer.py').write_text('x = 1\n')          # a file outside the model it names
    manifest = folder / _jit.AOT_MANIFEST
    held = {'digest': _jit.source_digest(), 'cpu': _jit.cpu_key(), 'numpy': np.__version__,
            'extra': {'packer.py': _jit.file_digest(tmp_path / 'packer.py')},
            'python': sys.version.split()[0], 'kernels': {}}
    manifest.write_text(json.dumps(held))
    assert _jit.build_manifest(folder) == held
    # Other sources, another CPU (an install tree copied elsewhere), another numpy, a named
    # file changed or gone, no list of them: not taken.
    for key, other in (('digest', '0' * 16), ('cpu', 'another'), ('numpy', '0.0'),
                       ('extra', {'packer.py': '0' * 16}), ('extra', {'gone.py': ''}),
                       ('extra', None)):
        manifest.write_text(json.dumps({**held, key: other}))
        assert _jit.build_manifest(folder) is None, (key, other)
    manifest.write_text(json.dumps(held))
    (tmp_path / 'packer.py').write_text('x = 2\n')
    assert _jit.build_manifest(folder) is None


@pytest.mark.parametrize('text', ['{"digest": ', '[1, 2]', ''])
def test_an_unreadable_manifest_means_no_build(tmp_path, text):
    (tmp_path / _jit.AOT_MANIFEST).write_text(text)
    assert _jit.build_manifest(tmp_path) is None
    assert _jit.build_manifest(tmp_path / 'absent') is None


def test_the_model_imports_without_numba():
    # numba is imported when a kernel first needs it, not by importing the model.
    code = ('import sys; import rescue_sim.model.simulation, rescue_sim.apps.runner; '
            "assert 'numba' not in sys.modules, 'numba imported'")
    subprocess.run([sys.executable, '-c', code], check=True,
                   env={'PYTHONPATH': str(_jit.PACKAGE_DIR.parent), 'PATH': '/usr/bin:/bin'})


def test_a_kernel_called_from_python_and_from_compiled_code_runs_numbas(monkeypatch):
    # Without a build (or with RESCUE_SIM_JIT) a kernel is numba's dispatcher, and a compiled
    # caller reaches its callees through them: the same numbers as the Python source.
    from rescue_sim.model import rotations
    monkeypatch.setattr(_jit, '_aot', None)
    _jit.use_numba()
    kernel = _jit.Kernel(rotations.quat_matrix_into.py_func, {'cache': False})
    q = np.array([0.9, 0.1, -0.3, 0.2])
    q /= np.linalg.norm(q)
    out, ref = np.empty((3, 3)), np.empty((3, 3))
    kernel(q, out)
    rotations.quat_matrix_into.py_func(q, ref)
    np.testing.assert_allclose(out, ref, rtol=0, atol=1e-15)
    assert not kernel.aot and kernel._dispatcher is not None
