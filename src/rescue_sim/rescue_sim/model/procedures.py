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
The scripted drills the winch's actions run, as rules on the launch's phase (ROS-free).

The LowerBoat action (nodes.winch_node) lowers at the goal's speed and then follows
:func:`lowering_step` at each look at the phase: release once waterborne when the goal asks
for it, and end when the boat is released (or waterborne, without a release). The
RecoverBoat action sends RECOVER (the model runs the recovery) and ends when
:func:`recovery_done` says so.
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Step:
    """What a look at the phase asks: send the release now, and whether the drill is over."""

    release: bool
    done: bool
    message: str = ''


def lowering_step(phase: str, release_when_waterborne: bool, release_sent: bool) -> Step:
    """Return the lowering drill's next step at ``phase`` (module doc)."""
    if phase == 'released':
        return Step(False, True, 'boat released')
    if phase == 'waterborne':
        if not release_when_waterborne:
            return Step(False, True, 'boat waterborne')
        return Step(not release_sent, False)
    return Step(False, False)


def recovery_done(phase: str) -> bool:
    """Return True once the recovered boat is stowed."""
    return phase == 'stowed'


__all__ = ['Step', 'lowering_step', 'recovery_done']
