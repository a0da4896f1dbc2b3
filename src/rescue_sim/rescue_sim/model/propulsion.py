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
The boat's engine after the release: the coxswain's helm, the thrust's lag, the autopilot.

Throttle in [-1, 1] asks T_c = throttle ``max_thrust``; the thrust follows with a first-order
lag, T' = (T_c - T) / tau, integrated exactly over a step:
T_1 = T_c + (T_0 - T_c) e^{-h / tau}. Steering is the angle of the thrust at the propeller
(+ turns the bow to port), limited to ``max_steering``. The force and its moment on the boat
are applied with the other water loads in boat.hydro_kernel (the propeller works in
proportion to the hull's wetted fraction). The autopilot (``boat.propulsion.autopilot``)
gives full throttle and steers to ``away_heading`` off the ship's heading, turned away from
the ship's side. Faults: ``engine_failure`` asks no thrust.
"""
from __future__ import annotations

import math

import numpy as np

#: Autopilot heading gain [rad of steering per rad of heading error].
HEADING_GAIN = 1.5


class HelmError(ValueError):
    """A helm command is refused; the message names the field and the reason."""


def helm_error(throttle, steering, max_steering: float) -> str:
    """Return '' for throttle in [-1, 1] and |steering| <= max_steering, else the reason."""
    for name, value in (('throttle', throttle), ('steering', steering)):
        if isinstance(value, bool) or not isinstance(value, (int, float)) \
                or not math.isfinite(value):
            return f'{name}: must be a finite number (got {value!r})'
    if not -1.0 <= throttle <= 1.0:
        return f'throttle: must be in [-1, 1] (got {throttle})'
    if abs(steering) > max_steering + 1e-12:
        return (f'steering: {steering} rad exceeds boat.propulsion.max_steering '
                f'{max_steering} rad')
    return ''


class Propulsion:
    """Helm, thrust state and the propeller input of the water loads (module doc)."""

    def __init__(self, cfg, side: float):
        self.cfg = cfg
        self.side = side            # +1 port, -1 starboard: where the boat hangs
        self.throttle = 0.0
        self.steering = 0.0
        self.thrust = 0.0
        self.failed = False
        self.propeller = np.zeros(5)
        self.propeller[2:5] = cfg.position

    def helm(self, throttle: float, steering: float) -> None:
        """Take a helm command (throttle in [-1, 1], steering [rad]); raise HelmError."""
        why = helm_error(throttle, steering, self.cfg.max_steering)
        if why:
            raise HelmError(why)
        self.throttle, self.steering = float(throttle), float(steering)

    def autopilot(self, yaw: float, ship_yaw: float) -> None:
        """Full ahead, steering to the heading away from the ship's side."""
        target = ship_yaw + self.side * self.cfg.away_heading
        err = math.atan2(math.sin(target - yaw), math.cos(target - yaw))
        lim = self.cfg.max_steering
        self.throttle = 1.0
        self.steering = max(-lim, min(lim, HEADING_GAIN * err))

    def advance(self, dt: float) -> np.ndarray:
        """Move the thrust over dt [s] toward the helm's; return the propeller input."""
        asked = 0.0 if self.failed else self.throttle * self.cfg.max_thrust
        tau = self.cfg.thrust_lag
        self.thrust = asked + (self.thrust - asked) * (math.exp(-dt / tau) if tau > 0 else 0.0)
        self.propeller[0] = self.thrust
        self.propeller[1] = self.steering
        return self.propeller


__all__ = ['Propulsion', 'HelmError', 'helm_error', 'HEADING_GAIN']
