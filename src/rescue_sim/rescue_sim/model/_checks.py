"""Validation helpers shared by the scenario loader and the core: errors that name the field."""
from __future__ import annotations

import logging
import math

import numpy as np

LOG = logging.getLogger(__name__)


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


def is_real(value: object) -> bool:
    """Return True for int or float (not bool) that is finite."""
    return (isinstance(value, (int, float)) and not isinstance(value, bool)
            and math.isfinite(float(value)))
