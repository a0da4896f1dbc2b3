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

"""The fast path's work per simulated second, counted (speed itself is for bench/run)."""
import pytest

from rescue_sim.messages.resources import default_scenario_path
from rescue_sim.model import load_scenario, Simulation, with_overrides


@pytest.mark.parametrize('nodes', [10, 40])
def test_outer_steps_chain_steps_and_jacobians_stay_few(nodes):
    sc = with_overrides(load_scenario(default_scenario_path()), {'boom': {'nodes': nodes}})
    sim = Simulation(sc)
    outs = sim.run(14.0)                       # hanging, lowering, water entry, release
    assert outs[-1].phase == 'released'
    carry = sim.free.carry
    # One outer step per 20 ms output interval, four 5 ms implicit boom steps in each,
    # whatever N is: the boom's stiffness no longer sets the step.
    assert outs[-1].steps == round(14.0 * sc.output_rate) and sim.free.step_size == 0.02
    assert sim.free.substep == pytest.approx(0.005)
    # The simplified Newton method keeps its Jacobian for many steps and converges fast.
    assert carry.info[2] / 14.0 < 20            # Jacobian builds per simulated second
    assert carry.info[1] <= 8                   # Newton iterations in the last call's worst step
