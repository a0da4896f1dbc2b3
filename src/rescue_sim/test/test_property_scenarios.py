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
Property: every scenario `rescue-sim check` accepts runs without a numerical fault.

Scenarios are drawn across the documented ranges (scenario_space.py: boom W = P L^2 / EI from
0.01 to 10, 1 to 60 nodes, 0.1 to 5 boat widths, swings of either sign, sea states 0 to 7,
port and starboard, rigid and flexible, any lowering speed up to winch.max_speed, davits up
to 18 m). A drawn scenario may be refused at set-up with a ScenarioError naming its key (a
boat that would start inside the ship, a keel above the loaded boom tip); one that is
accepted must run its 8 s with finite energy, bounded speeds and no SimulationFault.
"""
from hypothesis import given, HealthCheck, settings
import pytest
from scenario_space import launch, scenarios


@pytest.mark.slow
@settings(max_examples=50, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(scenarios())
def test_accepted_scenarios_run_without_a_fault(data):
    kind, info = launch(data)
    assert kind in ('ok', 'refused'), (info, data)
    if kind == 'refused':
        assert info['why'].split(':')[0].count('.') == 1     # names a key such as boom.x
