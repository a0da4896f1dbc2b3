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


"""The drills the winch's actions script, as rules on the phase (model.procedures)."""
from rescue_sim.model.procedures import lowering_step, recovery_done, Step


def test_the_lowering_drill_releases_once_when_waterborne_and_ends_released():
    phases = ['hanging', 'lowering', 'slipping', 'lowering', 'waterborne', 'waterborne',
              'released']
    sent, steps = False, []
    for phase in phases:
        step = lowering_step(phase, True, sent)
        sent = sent or step.release
        steps.append(step)
    assert [s.release for s in steps] == [False, False, False, False, True, False, False]
    assert [s.done for s in steps] == [False] * 6 + [True]
    assert steps[-1].message == 'boat released'
    # Without a release the drill ends waterborne, and never asks for the release.
    assert lowering_step('waterborne', False, False) == Step(False, True, 'boat waterborne')
    assert not lowering_step('lowering', False, False).done


def test_the_recovery_ends_stowed():
    assert recovery_done('stowed')
    assert not any(recovery_done(p) for p in ('waterborne_hooked', 'lifting', 'hoisting'))
