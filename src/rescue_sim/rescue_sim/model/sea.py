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
The sea and the ship it moves, as one object that can be rebuilt from a component list.

A :class:`Sea` pairs a :class:`~rescue_sim.model.waves.WaveField` with the
:class:`~rescue_sim.model.ship_motion.ShipMotion` it drives. A change of sea (the wave node's
SetSeaState) blends the old and the new sea linearly over a ramp time: both are linear, so
(1 - r) old + r new is again a linear sea, of both component lists with time-varying weights
(WaveField.blend), and runs through the same compiled code as any sea. The water's
velocities neglect the weights' own time derivatives (ramp times are wave periods or more);
the ship's motion keeps them, since the stiff boom root turns any mismatch into force.
"""
from __future__ import annotations

from dataclasses import dataclass

from .ship_motion import ShipMotion
from .waves import components_from_sea, WaveComponents, WaveField


@dataclass
class Sea:
    """A wave field and the ship motion it causes."""

    waves: WaveField
    ship: ShipMotion

    @classmethod
    def from_components(cls, scenario, components: WaveComponents, depth: float | None = None,
                        ramp_time: float | None = None) -> 'Sea':
        """Build from an explicit component list (e.g. from a SeaState message)."""
        sea_cfg = scenario.sea
        waves = WaveField(components, sea_cfg.depth if depth is None else depth,
                          sea_cfg.ramp_time if ramp_time is None else ramp_time)
        return cls(waves, ShipMotion(scenario.ship, scenario.ship_displacement(), waves))

    @classmethod
    def from_scenario(cls, scenario) -> 'Sea':
        """Build the scenario's sea from its ``sea`` block and ``seed``."""
        h, t = scenario.sea_height_period()
        comps = components_from_sea(scenario.sea, h, t, scenario.seed)
        return cls.from_components(scenario, comps)

    def blend_to(self, new: 'Sea', t0: float, ramp_time: float) -> 'Sea':
        """Return a sea equal to self before t0 and to ``new`` after t0 + ramp_time."""
        if ramp_time <= 0:
            return new
        field = WaveField.blend(self.waves, new.waves, t0, ramp_time)
        return Sea(field, ShipMotion.blend(self.ship, new.ship, field))


__all__ = ['Sea']
