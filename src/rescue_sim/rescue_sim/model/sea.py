"""
The sea and the ship it moves, as one object that can be rebuilt from a component list.

A :class:`Sea` pairs a :class:`~rescue_sim.model.waves.WaveField` with the
:class:`~rescue_sim.model.ship_motion.ShipMotion` it drives. A change of sea (the wave node's
SetSeaState) blends the old and the new sea linearly over a ramp time: both are linear, so
(1 - r) old + r new is again a linear sea and nothing jumps. The ramp's own time derivative is
neglected in velocities (ramp times are many wave periods).
"""
from __future__ import annotations

from dataclasses import dataclass
import math

import numpy as np

from .ship_motion import rotation_zyx, ShipMotion, ShipState
from .waves import components_from_sea, WaveComponents, WaveField, WaveKinematics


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
        field = _BlendedField(self.waves, new.waves, t0, ramp_time)
        return Sea(field, _BlendedShip(self.ship, new.ship, field))


class _BlendedField:
    """(1 - r(t)) a + r(t) b with r the half-cosine ramp from t0 over ramp_time."""

    def __init__(self, a, b, t0: float, ramp_time: float):
        self.a, self.b, self.t0, self.ramp_time = a, b, t0, ramp_time
        self.components = b.components
        self.depth = b.depth

    def weight(self, t: float) -> float:
        x = (t - self.t0) / self.ramp_time
        if x <= 0:
            return 0.0
        if x >= 1:
            return 1.0
        return 0.5 * (1 - math.cos(math.pi * x))

    def ramp(self, t: float) -> float:
        return 1.0

    def max_elevation(self) -> float:
        return max(self.a.max_elevation(), self.b.max_elevation())

    def elevation(self, x, y, t: float):
        r = self.weight(t)
        return (1 - r) * self.a.elevation(x, y, t) + r * self.b.elevation(x, y, t)

    def kinematics(self, points, t: float) -> WaveKinematics:
        r = self.weight(t)
        ka, kb = self.a.kinematics(points, t), self.b.kinematics(points, t)
        return WaveKinematics(*((1 - r) * getattr(ka, f) + r * getattr(kb, f)
                                for f in ('eta', 'velocity', 'acceleration', 'pressure',
                                          'eta_rate')))


class _BlendedShip:
    """Ship motion blended like the field (small angles: Euler angles blend linearly)."""

    def __init__(self, a: ShipMotion, b: ShipMotion, field: _BlendedField):
        self.a, self.b, self.field = a, b, field
        self.cfg = b.cfg
        self.roll_period = b.roll_period

    def state(self, t: float) -> ShipState:
        r = self.field.weight(t)
        sa, sb = self.a.state(t), self.b.state(t)

        def mix(name: str) -> np.ndarray:
            return (1 - r) * getattr(sa, name) + r * getattr(sb, name)
        euler = mix('euler')
        return ShipState(mix('position'), rotation_zyx(*euler), mix('velocity'), mix('omega'),
                         mix('acceleration'), mix('alpha'), euler)


__all__ = ['Sea']
