"""
The sea and the ship it moves, as one object that can be rebuilt from a component list.

A :class:`Sea` pairs a :class:`~rescue_sim.model.waves.WaveField` with the
:class:`~rescue_sim.model.ship_motion.ShipMotion` it drives. A change of sea (the wave node's
SetSeaState) blends the old and the new sea linearly over a ramp time: both are linear, so
(1 - r) old + r new is again a linear sea and nothing jumps. The water's velocities neglect
the ramp's own time derivative (ramp times are wave periods or more); the ship's motion
keeps it, since the stiff boom root turns any mismatch into force.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .ship_motion import rotation_zyx, ShipMotion, ShipState
from .waves import (components_from_sea, half_cosine_ramp, WaveComponents, WaveField,
                    WaveKinematics)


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
        return self.weights(t)[0]

    def weights(self, t: float) -> tuple[float, float, float]:
        """Ramp r(t) and its first two time derivatives."""
        return half_cosine_ramp(t, self.t0, self.ramp_time)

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
    """
    Ship motion blended like the field (small angles: Euler angles blend linearly).

    Velocities and accelerations carry the ramp's derivatives (product rule), so they stay
    the time derivatives of the blended pose: the boom root is stiff and feels any mismatch.
    """

    def __init__(self, a: ShipMotion, b: ShipMotion, field: _BlendedField):
        self.a, self.b, self.field = a, b, field
        self.cfg = b.cfg
        self.roll_period = b.roll_period

    def state(self, t: float) -> ShipState:
        r, r1, r2 = self.field.weights(t)
        sa, sb = self.a.state(t), self.b.state(t)

        def mix(name: str) -> np.ndarray:
            return (1 - r) * getattr(sa, name) + r * getattr(sb, name)

        def diff(name: str) -> np.ndarray:
            return getattr(sb, name) - getattr(sa, name)
        euler = mix('euler')
        velocity = mix('velocity') + r1 * diff('position')
        omega = mix('omega') + r1 * diff('euler')
        accel = mix('acceleration') + 2 * r1 * diff('velocity') + r2 * diff('position')
        alpha = mix('alpha') + 2 * r1 * diff('omega') + r2 * diff('euler')
        return ShipState(mix('position'), rotation_zyx(*euler), velocity, omega, accel, alpha,
                         euler)


__all__ = ['Sea']
