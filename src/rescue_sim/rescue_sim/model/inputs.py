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
The inputs a trainee, an instructor or a script gives a running launch: one check per kind.

Every path that takes an input (the physics, wave, winch and station nodes, the teleop)
calls the check of its kind here, so each refuses exactly what the others do, with the same
words. A check returns '' when the input is good, else the reason, naming the field:

- a winch command: :func:`winch_command_error` (:func:`mode_error`: one of
  winch.COMMAND_MODES; the speed by winch.speed_error);
- the brake lever: winch.lever_error; the helm: propulsion.helm_error;
- an instructor's fault: faults.fault_request_error (type of faults.FAULT_TYPES, severity in
  [0, 1], duration >= 0 s, 0 = until cleared);
- a new sea asked for (rescue_msgs/SetSeaState, the station's sea panel):
  :func:`sea_request`, which also builds the scenario of that sea, and the sea a physics node
  is sent as components (rescue_msgs/SeaState): :func:`sea_components_error`.

What only the running simulation can judge (is the boat waterborne? may this fault act now?)
the simulation answers when the input reaches it.
"""
from __future__ import annotations

import math

import numpy as np

from ._checks import ScenarioError
from .faults import fault_request_error
from .propulsion import helm_error
from .scenario import with_overrides
from .waves import SPECTRA
from .winch import COMMAND_MODES, lever_error, speed_error

#: A sea request's WMO code that means "not given" (rescue_msgs/SeaState.sea_state_code).
NO_SEA_STATE = 255
#: A sea request's numbers that must be >= 0 (0 = not given, the scenario's rule fills them).
_NON_NEGATIVE = ('height', 'period', 'wavelength', 'depth', 'ramp_time')


def _is_number(value) -> bool:
    return not isinstance(value, bool) and isinstance(value, (int, float, np.integer))


def mode_error(mode) -> str:
    """Return '' for a WinchCommand mode of winch.COMMAND_MODES, else the reason naming it."""
    if isinstance(mode, bool) or mode not in COMMAND_MODES:
        names = ', '.join(f'{name.upper()}={m}' for m, name in COMMAND_MODES.items())
        return f'mode: unknown mode {mode!r} ({names})'
    return ''


def winch_command_error(mode, speed, max_speed: float) -> str:
    """Return '' for a known WinchCommand mode at a speed in [0, max_speed], else the reason."""
    return mode_error(mode) or speed_error(speed, max_speed)


def sea_request(scenario, request: dict):
    """
    Return the scenario with the sea a request asks for, or raise ScenarioError naming sea.KEY.

    request: SetSeaState's fields, ``spectrum``, ``height``, ``period``, ``wavelength``,
    ``direction``, ``depth``, ``gamma``, ``ramp_time`` (numbers, 0 = not given where a number
    must be positive), ``sea_state`` (a WMO code, :data:`NO_SEA_STATE` or None = not given)
    and ``seed`` (0 = the scenario's). The sea itself is then checked as a scenario file's is.
    """
    spectrum = request.get('spectrum')
    if spectrum not in SPECTRA:
        raise ScenarioError('sea.spectrum', spectrum, f'must be one of {", ".join(SPECTRA)}')
    for key in _NON_NEGATIVE + ('direction', 'gamma'):
        value = request.get(key, 0.0)
        if not _is_number(value) or not math.isfinite(value):
            raise ScenarioError(f'sea.{key}', value, 'must be a finite number')
    for key in _NON_NEGATIVE:
        if request.get(key, 0.0) < 0:
            raise ScenarioError(f'sea.{key}', request[key], 'must be > 0, or 0 = not given')
    code = request.get('sea_state')
    if code == NO_SEA_STATE:
        code = None
    if code is not None and (not _is_number(code) or code != int(code)
                             or not 0 <= code <= 9):
        raise ScenarioError('sea.sea_state', code,
                            f'must be a WMO code 0-9, or {NO_SEA_STATE} = not given')

    def given(key):
        value = request.get(key, 0.0)
        return float(value) if value > 0 else None
    sea = {'spectrum': spectrum, 'direction': float(request.get('direction', 0.0)),
           'depth': float(request.get('depth', 0.0)),
           'gamma': given('gamma') or scenario.sea.gamma,
           'sea_state': None if code is None else int(code),
           'height': given('height'), 'period': given('period'),
           'wavelength': given('wavelength')}
    if spectrum == 'calm':
        sea.update(height=0.0, period=None, wavelength=None)
    overrides = {'sea': sea}
    seed = request.get('seed', 0)
    if seed:
        overrides['seed'] = int(seed)
    return with_overrides(scenario, overrides)


def sea_components_error(components: np.ndarray, ramp_time) -> str:
    """
    Return '' for a sea sent as components, else the reason.

    components: (n, 5) amplitude [m], omega [rad/s], wavenumber [1/m], phase, direction [rad];
    ramp_time [s] the blend time.
    """
    if (not np.all(np.isfinite(components)) or np.any(components[:, 0] < 0)
            or np.any(components[:, 1:3] <= 0)):
        return ('components: must be finite with amplitude >= 0, omega > 0, '
                'wavenumber > 0')
    if not _is_number(ramp_time) or not math.isfinite(ramp_time) or ramp_time < 0:
        return f'ramp_time: must be a finite number >= 0 s (got {ramp_time!r})'
    return ''


__all__ = ['mode_error', 'winch_command_error', 'fault_request_error', 'sea_request',
           'sea_components_error', 'helm_error', 'lever_error', 'speed_error', 'NO_SEA_STATE']
