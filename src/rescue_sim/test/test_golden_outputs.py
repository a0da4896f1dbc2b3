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

"""Today's outputs held to the saved golden ones (golden_cases.py) while the code is reworked."""
from pathlib import Path

from golden_cases import arrays, CASES
import numpy as np
import pytest

GOLDEN = Path(__file__).parent / 'data' / 'golden.npz'
#: Relative tolerance of the comparison; absolute floor for fields that pass through zero.
RTOL, ATOL = 1e-9, 1e-9
#: The impact runs the single-rate scheme through a stiff Hertz contact, which amplifies the
#: last-digit differences of the compiled force laws (summation order) from the numpy code
#: the golden run used: 1e-16 grows to 6e-7 over one impact. Everything else holds 1e-9.
RTOL_CASE = {'impact': 2e-6}


@pytest.mark.parametrize('name', sorted(CASES))
def test_outputs_match_the_golden_run(name):
    golden = np.load(GOLDEN)
    got = arrays(CASES[name]())
    for field, a in got.items():
        ref = golden[f'{name}/{field}']
        assert a.shape == ref.shape, field
        scale = np.maximum(np.abs(ref), 1.0) if field != 'clearance' else 1.0
        err = np.max(np.abs(np.where(np.isfinite(ref), a - ref, 0.0)) / scale)
        tol = RTOL_CASE.get(name, RTOL) + ATOL
        assert err <= tol, f'{name}/{field}: relative difference {err:.3g}'
        assert np.array_equal(np.isfinite(a), np.isfinite(ref)), field
