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

"""Compiled packing of an Output's motion into its row (output.OUTPUT_ROW's layout)."""
from __future__ import annotations

import numpy as np

from ._jit import njit
from .output import MOTION, NODES_AT, OUTPUT_ROW
from .rotations import output_frames

# Where pack_motion writes each field (constants when compiled).
(_TIME, _STEPS, _SHIP_POSITION, _SHIP_QUATERNION, _SHIP_VELOCITY, _SHIP_OMEGA, _SHIP_EULER,
 _BOAT_POSITION, _BOAT_QUATERNION, _BOAT_VELOCITY, _BOAT_OMEGA, _BOAT_ACCEL,
 _BOAT_ALPHA) = (getattr(OUTPUT_ROW.at, name) for name in MOTION)


@njit(cache=True)
def pack_motion(row, t, steps, q, u, udot, ship_rows, boom_x):
    """
    Write the motion (time, steps, ship and boat: output.MOTION) and the boom into the row.

    q, u: the state (kane_assembly layout), udot: its rate; ship_rows (7, 3):
    ship_motion.ship_state_kernel's rows; boom_x (N+1, 3): the boom's nodes. The boat's rates
    and angular acceleration turn into world axes and the ship's Euler angles into its
    quaternion (rotations.output_frames).
    """
    frames = np.empty(10)
    output_frames(q[3:7], u[3:6], udot[3:6], ship_rows[5], frames)
    row[_TIME] = t
    row[_STEPS] = steps
    for k in range(3):
        row[_SHIP_POSITION + k] = ship_rows[0, k]
        row[_SHIP_VELOCITY + k] = ship_rows[1, k]
        row[_SHIP_OMEGA + k] = ship_rows[3, k]
        row[_SHIP_EULER + k] = ship_rows[5, k]
        row[_BOAT_POSITION + k] = q[k]
        row[_BOAT_VELOCITY + k] = u[k]
        row[_BOAT_OMEGA + k] = frames[k]
        row[_BOAT_ACCEL + k] = udot[k]
        row[_BOAT_ALPHA + k] = frames[3 + k]
    for k in range(4):
        row[_SHIP_QUATERNION + k] = frames[6 + k]
        row[_BOAT_QUATERNION + k] = q[3 + k]
    for i in range(boom_x.shape[0]):
        for k in range(3):
            row[NODES_AT + 3 * i + k] = boom_x[i, k]


__all__ = ['pack_motion']
