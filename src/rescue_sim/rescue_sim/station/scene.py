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

"""The stern view's fixed geometry (ROS-free): the ship's transverse section."""
from __future__ import annotations

import math

import numpy as np


def hull_section(sc, n_arc: int = 8) -> np.ndarray:
    """
    Return the ship's transverse section in the ship frame, (n, 3) points at x = 0.

    From the port deck edge down the side, round the port bilge (radius ship.bilge_radius),
    along the bottom (z = -draft), round the starboard bilge and up to the starboard deck
    edge (z = depth - draft): the section contact.section_distance measures against.
    """
    b, t, d, r = sc.ship.beam / 2, sc.ship.draft, sc.ship.depth, sc.ship.bilge_radius
    deck = d - t
    pts = [(b, deck)]
    for a in np.linspace(0.0, math.pi / 2, n_arc):          # port bilge
        pts.append((b - r + r * math.cos(a), -t + r - r * math.sin(a)))
    for a in np.linspace(math.pi / 2, math.pi, n_arc):      # starboard bilge
        pts.append((-b + r + r * math.cos(a), -t + r - r * math.sin(a)))
    pts.append((-b, deck))
    return np.array([[0.0, y, z] for y, z in pts])


__all__ = ['hull_section']
