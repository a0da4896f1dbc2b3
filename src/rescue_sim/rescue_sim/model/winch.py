"""
Davit winch (hold, lower, hoist with speed and acceleration limits) and the release hook.

Lowering speed default: LSA Code 6.1.2, S >= 0.4 + 0.02 H m/s with H the davit head height
above the waterline; the maximum is left to the Administration (configurable). Hook (LSA
4.4.7.6 as amended by MSC.320(89)): ``locked`` while not waterborne, ``armed`` once the
hydrostatic interlock sees the boat waterborne, ``released`` after a release; an on-load
release (not waterborne) only where the scenario allows it.
"""
from __future__ import annotations

import math

HOLD, LOWER, HOIST, RELEASE = 0, 1, 2, 3
MODE_NAMES = {HOLD: 'hold', LOWER: 'lower', HOIST: 'hoist', RELEASE: 'release'}
#: Shortest wire the winch hoists to [m].
MIN_PAYOUT = 0.3


class CommandError(ValueError):
    """A winch command is refused; the message names the field and the reason."""


class Winch:
    """Wire payout l0(t) = l0(0) + integral of the wire speed (+ lowering)."""

    def __init__(self, cfg, payout: float, lowering_speed: float):
        self.cfg = cfg
        self.payout = float(payout)
        # The winch hoists no shorter than MIN_PAYOUT, but a launch may start shorter.
        self.min_payout = min(MIN_PAYOUT, self.payout) if self.payout > 0 else MIN_PAYOUT
        self.speed = 0.0
        self.target = 0.0
        self.mode = HOLD
        self.lowering_speed = float(lowering_speed)

    def command(self, mode: int, speed: float | None = None) -> None:
        """Set HOLD, LOWER or HOIST at ``speed`` [m/s] (None = default); raise CommandError."""
        if mode not in (HOLD, LOWER, HOIST):
            raise CommandError(f'mode: unknown winch mode {mode!r} (HOLD=0, LOWER=1, HOIST=2)')
        if speed is None or speed == 0.0 and mode != HOLD:
            speed = self.lowering_speed if mode == LOWER else self.cfg.hoist_speed
        if isinstance(speed, bool) or not isinstance(speed, (int, float)) \
                or not math.isfinite(speed):
            raise CommandError(f'speed: must be a finite number (got {speed!r})')
        if speed < 0:
            raise CommandError(f'speed: must be >= 0, the mode gives the direction (got {speed})')
        if speed > self.cfg.max_speed:
            raise CommandError(f'speed: {speed} m/s exceeds winch.max_speed '
                               f'{self.cfg.max_speed} m/s')
        self.mode = mode
        self.target = {HOLD: 0.0, LOWER: float(speed), HOIST: -float(speed)}[mode]

    def advance(self, dt: float) -> float:
        """
        Move the wire over dt [s] under the acceleration limit; return the mean speed.

        The speed changes linearly over the step, so the payout grows by the trapezoid
        (v_start + v_end) dt / 2 exactly.
        """
        acc = self.cfg.acceleration
        v0 = self.speed
        v1 = v0 + max(-acc * dt, min(acc * dt, self.target - v0))
        if self.payout <= self.min_payout and v1 < 0:
            v1 = 0.0
        mean = 0.5 * (v0 + v1)
        self.speed = v1
        self.payout = max(self.min_payout, self.payout + mean * dt)
        return mean


class Hook:
    """Release hook with hydrostatic interlock."""

    def __init__(self, cfg):
        self.cfg = cfg
        self.released = False
        self.waterborne = False

    @property
    def state(self) -> str:
        """``locked``, ``armed`` or ``released``."""
        if self.released:
            return 'released'
        return 'armed' if self.waterborne else 'locked'

    def release(self) -> tuple[bool, str]:
        """Try to open the hook; return (done, reason)."""
        if self.released:
            return True, 'hook already released'
        if self.cfg.release == 'never':
            return False, 'refused: winch.release is never'
        if not self.waterborne and not self.cfg.on_load_release:
            return False, 'refused: boat not waterborne (hydrostatic interlock) and ' \
                          'winch.on_load_release is false'
        self.released = True
        return True, 'hook released' + ('' if self.waterborne else ' on load')


__all__ = ['Winch', 'Hook', 'CommandError', 'HOLD', 'LOWER', 'HOIST', 'RELEASE', 'MODE_NAMES']
