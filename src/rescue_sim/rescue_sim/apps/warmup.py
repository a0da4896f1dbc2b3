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

"""Compile (or load from numba's cache) every kernel once, so nodes and runs start fast."""
from __future__ import annotations

from ..model.reference_models import isolated
from ..model.sea import Sea
from ..model.simulation import Simulation


def warm_up() -> None:
    """Compile (or load from numba's cache) every kernel by running a short launch."""
    sc = isolated({'boom': {'model': 'flexible', 'nodes': 3},
                   'sea': {'spectrum': 'regular', 'height': 1.0, 'period': 6.0},
                   'output_rate': 20.0})
    sim = Simulation(sc)
    sim.run(0.2)
    from ..messages import template_fill                   # the bag's compiled packer
    template_fill.warm_up()
    sim.system.clearance(sim.time, sim.s.q, sim.s.u)
    sim.set_sea(Sea.from_scenario(sc), ramp_time=0.1)     # a sea blended in
    sim.run(0.2)


if __name__ == '__main__':
    warm_up()
