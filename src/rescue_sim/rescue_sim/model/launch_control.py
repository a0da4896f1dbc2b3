"""
The launch controller: winch, hook and phases, apart from the stepping.

Phases: ``hanging`` (winch holding), ``lowering``, ``waterborne`` (buoyancy carries
``winch.waterborne_fraction`` of the weight, the hook's hydrostatic interlock is satisfied),
``released``; the Simulation adds ``fault``. The autopilot (``winch.mode: autopilot``) starts
lowering after ``winch.start_delay`` and releases when waterborne (``winch.release``).
"""
from __future__ import annotations

from .winch import CommandError, HOLD, Hook, LOWER, RELEASE, Winch


class LaunchControl:
    """
    Winch and hook of one launch, their commands and the phase they put the launch in.

    Parameters
    ----------
    scenario : Scenario
        The launch scenario (``winch`` block, lowering speed).
    payout : float
        Wire paid out at the start [m].
    weight : float
        The boat's weight [N] (the interlock's reference).

    """

    def __init__(self, scenario, payout: float, weight: float):
        self.sc = scenario
        self.weight = weight
        self.winch = Winch(scenario.winch, payout, scenario.lowering_speed())
        self.hook = Hook(scenario.winch)
        self.lowering_started = False

    def autopilot(self, t: float) -> bool:
        """Run the autopilot at time t; return True when it released the hook."""
        w = self.sc.winch
        if w.mode != 'autopilot' or self.hook.released:
            return False
        if not self.lowering_started and t >= w.start_delay:
            self.winch.command(LOWER, self.sc.lowering_speed())
            self.lowering_started = True
        if self.hook.waterborne and w.release == 'when_waterborne':
            done, _ = self.hook.release()
            if done:
                self.winch.command(HOLD)
                return True
        return False

    def update(self, buoyancy: float) -> str:
        """Set the interlock from the buoyancy [N] and return the phase it gives."""
        self.hook.waterborne = buoyancy >= self.sc.winch.waterborne_fraction * self.weight
        if self.hook.released:
            return 'released'
        if self.hook.waterborne:
            return 'waterborne'
        if self.winch.speed > 1e-9 or self.winch.mode == LOWER:
            return 'lowering'
        return 'hanging'

    def command(self, mode: int, speed: float | None = None) -> tuple[bool, str, bool]:
        """
        Apply a WinchCommand (HOLD, LOWER, HOIST, RELEASE).

        Return (accepted, reason, released): released is True when the hook opened.
        """
        if mode == RELEASE:
            done, why = self.hook.release()
            return done, why, done
        if self.hook.released and mode == LOWER:
            return False, 'refused: hook released', False
        try:
            self.winch.command(mode, speed)
        except CommandError as exc:
            return False, str(exc), False
        self.lowering_started = True
        name = ('hold', 'lower', 'hoist')[mode]
        return True, f'winch {name} at {abs(self.winch.target):.3f} m/s', False


__all__ = ['LaunchControl']
