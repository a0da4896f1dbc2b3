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

"""Validation helpers shared by the scenario loader and the core: errors that name the field."""
from __future__ import annotations

import logging
import math

import numpy as np

from ._jit import njit

LOG = logging.getLogger(__name__)

#: Speeds [m/s] and depths [m] beyond which the state counts as diverged.
DIVERGED_SPEED = 200.0
DIVERGED_DEPTH = 100.0


class ScenarioError(ValueError):
    """A scenario value is refused; the message names the key path, the value and the reason."""

    def __init__(self, path: str, value: object, reason: str):
        self.path = path
        self.value = value
        self.reason = reason
        super().__init__(f'{path}: {reason} (got {value!r})')

    def __reduce__(self):
        # Picklable with its three fields (a study's worker hands it back to the parent).
        return (type(self), (self.path, self.value, self.reason))


class SimulationFault(RuntimeError):
    """The integrated state became non-finite or diverged; the message names the part."""


def check_finite_state(part: str, values: np.ndarray) -> None:
    """Raise SimulationFault naming ``part`` when ``values`` holds NaN or inf."""
    if not np.all(np.isfinite(values)):
        bad = int(np.flatnonzero(~np.isfinite(np.ravel(values)))[0])
        raise SimulationFault(f'non-finite value in {part} (index {bad})')


@njit(cache=True)
def within_bounds(q: np.ndarray, u: np.ndarray) -> bool:
    """
    Return True when q and u are finite, within DIVERGED_SPEED and above -DIVERGED_DEPTH.

    A quick pass, one compiled call a step: |u|^2 <= v_max^2 bounds every speed (and fails on
    NaN), a finite sum of q means a finite q. False is not a verdict: the caller looks closer
    (a huge but finite q can sum to inf).
    """
    uu = 0.0
    for x in u:
        uu += x * x
    qs = 0.0
    for x in q:
        qs += x
    return uu <= DIVERGED_SPEED * DIVERGED_SPEED and q[2] >= -DIVERGED_DEPTH and np.isfinite(qs)


@njit(cache=True)
def all_finite(values: np.ndarray) -> bool:
    """Return True when no number of the 1-D ``values`` is NaN or infinite (one compiled call)."""
    for x in values:
        if not np.isfinite(x):
            return False
    return True


def is_real(value: object) -> bool:
    """Return True for int or float (not bool) that is finite."""
    return (isinstance(value, (int, float)) and not isinstance(value, bool)
            and math.isfinite(float(value)))
