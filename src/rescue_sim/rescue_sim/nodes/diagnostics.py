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
/diagnostics (diagnostic_msgs/DiagnosticArray) for the rescue_sim nodes, once a second.

:class:`StepTimer` keeps the cost of the last steps of a fixed-rate loop (wall time per step,
overruns: steps that took longer than their period); :func:`status` builds one
DiagnosticStatus with its key-value list. Levels: OK, WARN (real time lags by more than
LAG_WARN of the target), ERROR (a fault).
"""
from __future__ import annotations

from collections import deque
import math

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
import numpy as np

#: Relative real-time lag beyond which the physics node reports WARN.
LAG_WARN = 0.05
#: Diagnostics publishing period [s].
PERIOD = 1.0


class StepTimer:
    """Cost of the last ``window`` steps [s] of a loop with a nominal period [s]."""

    def __init__(self, window: int = 2000):
        self.costs: deque[float] = deque(maxlen=window)
        self.steps = 0
        self.overruns = 0

    def add(self, cost: float, period: float) -> None:
        """Record one step's wall-time cost against its period."""
        self.costs.append(cost)
        self.steps += 1
        if cost > period:
            self.overruns += 1

    def percentile(self, q: float) -> float:
        """Return the q-th percentile of the recent costs [s] (NaN before the first step)."""
        return float(np.percentile(self.costs, q)) if self.costs else math.nan


def status(name: str, level: bytes, message: str, values: dict,
           hardware_id: str = 'rescue_sim') -> DiagnosticStatus:
    """Return a DiagnosticStatus; values are formatted as text (finite numbers only)."""
    kv = []
    for key, value in values.items():
        if isinstance(value, float):
            text = f'{value:.6g}' if math.isfinite(value) else 'n/a'
        else:
            text = str(value)
        kv.append(KeyValue(key=key, value=text))
    return DiagnosticStatus(level=level, name=name, message=message,
                            hardware_id=hardware_id, values=kv)


def array(node, statuses: list[DiagnosticStatus]) -> DiagnosticArray:
    """Return a DiagnosticArray stamped with the node's clock."""
    msg = DiagnosticArray(status=statuses)
    msg.header.stamp = node.get_clock().now().to_msg()
    return msg


OK, WARN, ERROR = DiagnosticStatus.OK, DiagnosticStatus.WARN, DiagnosticStatus.ERROR

__all__ = ['StepTimer', 'status', 'array', 'OK', 'WARN', 'ERROR', 'LAG_WARN', 'PERIOD']
