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

r"""
Sine, cosine and exponential over arrays, in loops the compiler vectorizes.

The wave sums evaluate thousands of cosines and exponentials a step (120 components at 24
hull columns). numba calls libm for ``math.cos`` and ``math.exp`` one element at a time;
the loops here are plain arithmetic, so LLVM turns them into SIMD code (about four times
faster for sincos, five for exp: the polynomials use fused multiply-adds, numba's fastmath
``contract`` alone, no reassociation, NaN and inf kept; 2^n is built from its bits, no
table). No float becomes an int on the way: numba's ``math.floor`` returns one, and AVX2
converts float64 to int64 only lane by lane, so the loops take ``np.floor`` (a float), the
quadrant as a float, and 2^n's bits from k + 2^52 (one and a half times faster). Both
are the textbook algorithms (Muller, *Elementary Functions*, 3rd ed. 2016, ch. 11):
Cody-Waite reduction by a constant split into parts whose products with the quotient are
exact, then the Taylor series on the reduced range:

.. math:: x = n \tfrac{\pi}{2} + r,\ |r| \le \tfrac{\pi}{4}:\quad
          \sin r = \sum_{k \le 8} \tfrac{(-1)^k r^{2k+1}}{(2k+1)!},\quad
          \cos r = \sum_{k \le 9} \tfrac{(-1)^k r^{2k}}{(2k)!}

.. math:: x = n \ln 2 + r,\ |r| \le \tfrac{\ln 2}{2}:\quad
          e^x = 2^n \sum_{k \le 13} \tfrac{r^k}{k!}

(truncation below 1e-19 relative). Errors: at most 2 ulp for |x| <= SINCOS_EXACT_BELOW
(a test holds them to libm); beyond it, libm. The split constants are computed here from
80-digit values of pi and ln 2.
"""
from __future__ import annotations

from decimal import Decimal, localcontext
import math

import numpy as np

from ._jit import njit

_PI = Decimal('3.1415926535897932384626433832795028841971693993751058209749445923078164062862')
_LN2 = Decimal('0.69314718055994530941723212145817656807550013436025525412068000949339362197')


def _split(value: Decimal, bits: int) -> tuple[float, float, float]:
    """Return (a, b, c): a and b of ``bits`` significant bits, a + b + c = value to 1e-48."""
    parts = []
    with localcontext() as ctx:
        ctx.prec = 80
        rest = value
        for _ in range(2):
            m, e = math.frexp(float(rest))
            part = math.ldexp(math.floor(m * 2 ** bits) / 2 ** bits, e)
            parts.append(part)
            rest -= Decimal(part)
        parts.append(float(rest))
    return parts[0], parts[1], parts[2]


#: pi/2 in three parts of 33 bits: n * part is exact for |n| < 2^20.
_P1, _P2, _P3 = _split(_PI / 2, 33)
_TWO_OVER_PI = float(2 / _PI)
#: ln 2 in two parts: n * _L1 is exact for the |n| <= 1074 of the double range.
_L1, _L2, _ = _split(_LN2, 32)
_L2 = float(_LN2 - Decimal(_L1))
_INV_LN2 = float(1 / _LN2)
#: Below this |x| [rad] the reduction is exact to 2 ulp; above it libm takes over.
SINCOS_EXACT_BELOW = 1.0e6
#: e^x of x below EXP_LOWEST is taken as e^EXP_LOWEST (about 3e-308, negligible; 2^n stays a
#: normal number, built from its bits); above EXP_HIGHEST (e^709 = 8e307) it is inf.
EXP_LOWEST = -708.0
EXP_HIGHEST = 709.0
#: 2^52 and its bits: k + 2^52 holds the integer 0 <= k < 2^52 in its low bits, which turns
#: a float's integer value into an int64 without the conversion AVX2 lacks (lane by lane).
_TWO_52 = 4503599627370496.0
_TWO_52_BITS = 0x4330000000000000

_F = [1.0 / math.factorial(k) for k in range(20)]
_S3, _S5, _S7, _S9, _S11, _S13, _S15, _S17 = (-_F[3], _F[5], -_F[7], _F[9], -_F[11], _F[13],
                                              -_F[15], _F[17])
_C2, _C4, _C6, _C8, _C10, _C12, _C14, _C16, _C18 = (-_F[2], _F[4], -_F[6], _F[8], -_F[10],
                                                    _F[12], -_F[14], _F[16], -_F[18])
_E1, _E2, _E3, _E4, _E5, _E6, _E7 = _F[1:8]
_E8, _E9, _E10, _E11, _E12, _E13 = _F[8:14]


@njit(cache=True, fastmath={'contract'})
def sincos_into(x, c, s):
    """Put cos x and sin x of every element of x (M,) into c and s (M,)."""
    m = x.shape[0]
    small = True
    for j in range(m):
        if not abs(x[j]) < SINCOS_EXACT_BELOW:
            small = False
    if not small:
        for j in range(m):
            c[j] = math.cos(x[j])
            s[j] = math.sin(x[j])
        return
    for j in range(m):
        xj = x[j]
        n = np.floor(xj * _TWO_OVER_PI + 0.5)     # (np.floor stays a float: math.floor's
        r = ((xj - n * _P1) - n * _P2) - n * _P3  # int would convert lane by lane)
        r2 = r * r
        sp = r + r * r2 * (_S3 + r2 * (_S5 + r2 * (_S7 + r2 * (_S9 + r2 * (
            _S11 + r2 * (_S13 + r2 * (_S15 + r2 * _S17)))))))
        cp = 1.0 + r2 * (_C2 + r2 * (_C4 + r2 * (_C6 + r2 * (_C8 + r2 * (_C10 + r2 * (
            _C12 + r2 * (_C14 + r2 * (_C16 + r2 * _C18))))))))
        q = n - 4.0 * np.floor(0.25 * n)  # quadrant 0..3: (cos, sin) = (c, s), (-s, c), ...
        odd = q == 1.0 or q == 3.0
        cq = sp if odd else cp
        sq = cp if odd else sp
        c[j] = -cq if q == 1.0 or q == 2.0 else cq
        s[j] = -sq if q >= 2.0 else sq


@njit(cache=True, fastmath={'contract'})
def exp_into(x, out):
    """Put e^x of every element of x (M,) into out (M,); NaN stays NaN."""
    m = x.shape[0]
    two_n = np.empty(m)                   # 2^n, its bits (n + 1023) << 52 built in place
    bits = two_n.view(np.int64)
    for j in range(m):
        xj = x[j]
        xc = xj if xj >= EXP_LOWEST else EXP_LOWEST      # NaN too (restored below)
        xc = xc if xc <= EXP_HIGHEST else EXP_HIGHEST
        n = np.floor(xc * _INV_LN2 + 0.5)
        r = (xc - n * _L1) - n * _L2
        out[j] = 1.0 + r * (_E1 + r * (_E2 + r * (_E3 + r * (_E4 + r * (_E5 + r * (_E6 + r * (
            _E7 + r * (_E8 + r * (_E9 + r * (_E10 + r * (_E11 + r * (_E12 + r * _E13))))))))))))
        two_n[j] = (n + 1023.0) + _TWO_52     # integer n + 1023 in the low bits, no conversion
    for j in range(m):
        bits[j] = (bits[j] - _TWO_52_BITS) << 52
    for j in range(m):
        xj = x[j]
        v = out[j] * two_n[j]
        v = v if xj <= EXP_HIGHEST else math.inf
        out[j] = v if xj == xj else xj


__all__ = ['sincos_into', 'exp_into', 'SINCOS_EXACT_BELOW', 'EXP_LOWEST', 'EXP_HIGHEST']
