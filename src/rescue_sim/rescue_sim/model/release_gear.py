"""
The release hook's gear, as LSA Code 4.4.7.6 (amended by MSC.320(89)) describes it.

- A **safety pin** keeps the handle from moving; the release command pulls it first.
- The **hydrostatic interlock** reads the hull's actual buoyancy fraction (buoyancy / weight):
  at ``winch.waterborne_fraction`` or more it frees the handle for an *off-load* release.
- An *on-load* release (the boat not waterborne) takes two deliberate actions: the override
  (:meth:`ReleaseGear.arm_on_load`, refused unless ``winch.on_load_release``), then the
  handle (:meth:`ReleaseGear.release`).

States (SlingState.hook_state): ``locked`` (interlock not satisfied, no override), ``armed``
(the interlock reads waterborne), ``override`` (on-load override armed), ``released``.
Faults: ``interlock_failure`` makes the interlock read waterborne whatever the buoyancy,
``hook_fails_to_open`` makes the handle do nothing, ``premature_release`` opens the hook
(:meth:`ReleaseGear.open_on_load`).
"""
from __future__ import annotations


class ReleaseGear:
    """Safety pin, hydrostatic interlock, on-load override and the hook (module doc)."""

    def __init__(self, cfg):
        self.cfg = cfg
        self.released = False
        self.pin_in = True
        self.override = False
        self.buoyancy_fraction = 0.0
        self.interlock_fault = False
        self.jammed = False

    @property
    def afloat(self) -> bool:
        """Return True when the hull really is waterborne (buoyancy fraction)."""
        return self.buoyancy_fraction >= self.cfg.waterborne_fraction

    @property
    def waterborne(self) -> bool:
        """Return what the hydrostatic interlock reads (a failed one reads waterborne)."""
        return self.afloat or self.interlock_fault

    @property
    def state(self) -> str:
        """``locked``, ``armed``, ``override`` or ``released``."""
        if self.released:
            return 'released'
        if self.waterborne:
            return 'armed'
        return 'override' if self.override else 'locked'

    def sense(self, buoyancy: float, weight: float) -> None:
        """Let the interlock read the buoyancy [N] against the weight [N]."""
        self.buoyancy_fraction = buoyancy / weight if weight > 0 else 0.0

    def arm_on_load(self) -> tuple[bool, str]:
        """Arm the on-load override (the first of the two deliberate actions)."""
        if self.released:
            return False, 'refused: hook already released'
        if not self.cfg.on_load_release:
            return False, 'refused: winch.on_load_release is false (off-load release only)'
        self.override = True
        return True, 'on-load override armed: the release handle now opens the hook on load'

    def release(self) -> tuple[bool, str]:
        """Operate the handle (pin first); return (opened, reason)."""
        if self.released:
            return True, 'hook already released'
        if self.cfg.release == 'never':
            return False, 'refused: winch.release is never'
        if not self.waterborne and not self.override:
            extra = 'arm the on-load override first (/winch/arm_on_load)' \
                if self.cfg.on_load_release else 'winch.on_load_release is false'
            return False, f'refused: boat not waterborne (hydrostatic interlock); {extra}'
        self.pin_in = False
        if self.jammed:
            return False, 'release handle operated but the hook did not open'
        self.released = True
        return True, 'hook released' + ('' if self.afloat else ' on load')

    def hook_on(self) -> None:
        """Connect the hook again (recovery): locked, pin in, override off."""
        self.released = False
        self.pin_in = True
        self.override = False

    def open_on_load(self) -> None:
        """Open the hook whatever the handle (a premature release)."""
        self.released = True


__all__ = ['ReleaseGear']
