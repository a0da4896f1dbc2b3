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

"""The vectorizable sine, cosine and exponential against libm, to 2 ulp, and their edges."""
import math

import numpy as np
import pytest

from rescue_sim.model.elementary import (EXP_HIGHEST, exp_into, EXP_LOWEST,
                                         SINCOS_EXACT_BELOW, sincos_into)


def _ulps(got, ref):
    """Largest error in ulps of the reference, where it is not near a zero of the function."""
    keep = np.abs(ref) > 1e-3
    return np.max(np.abs(got[keep] - ref[keep]) / np.spacing(np.abs(ref[keep])))


@pytest.mark.parametrize('span', [1.0, math.pi, 50.0, 1e4, 0.9 * SINCOS_EXACT_BELOW])
def test_sincos_within_two_ulp_of_libm(span):
    x = np.random.default_rng(7).uniform(-span, span, 100_000)
    x[:5] = [0.0, -0.0, math.pi / 4, math.pi / 2, -math.pi]
    c, s = np.empty_like(x), np.empty_like(x)
    sincos_into(x, c, s)
    assert _ulps(c, np.cos(x)) <= 2 and _ulps(s, np.sin(x)) <= 2
    # Absolute error where the result is near zero: below one ulp of 1.
    assert np.max(np.abs(c - np.cos(x))) <= 2.3e-16 and np.max(np.abs(s - np.sin(x))) <= 2.3e-16


def test_sincos_beyond_the_reduction_and_non_finite_use_libm():
    x = np.array([0.5, 3 * SINCOS_EXACT_BELOW, -1e300])
    c, s = np.empty(3), np.empty(3)
    sincos_into(x, c, s)
    assert np.array_equal(c, np.cos(x)) and np.array_equal(s, np.sin(x))
    x = np.array([0.3, math.nan, math.inf])
    sincos_into(x, c, s)
    assert c[0] == math.cos(0.3) and np.isnan(c[1:]).all() and np.isnan(s[1:]).all()


@pytest.mark.parametrize('lo, hi', [(-1.0, 1.0), (-40.0, 0.0), (EXP_LOWEST, EXP_HIGHEST)])
def test_exp_within_two_ulp_of_libm(lo, hi):
    x = np.random.default_rng(3).uniform(lo, hi, 100_000)
    x[:3] = [0.0, lo, hi]
    out = np.empty_like(x)
    exp_into(x, out)
    assert _ulps(out, np.exp(x)) <= 2


def test_exp_edges():
    x = np.array([-1000.0, 800.0, math.nan, -math.inf, 1.0])
    out = np.empty(5)
    exp_into(x, out)
    floor = math.exp(EXP_LOWEST)
    assert out[0] == pytest.approx(floor, rel=1e-15) and out[3] == out[0]
    assert out[1] == math.inf and math.isnan(out[2])
    assert abs(out[4] - math.e) <= 2 * math.ulp(math.e)
