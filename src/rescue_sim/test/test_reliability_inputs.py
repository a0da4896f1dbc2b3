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

"""Bad input never crashes or corrupts: scenario files, winch commands, diverging states."""
import math

from hypothesis import example, given, HealthCheck, settings
from hypothesis import strategies as st
import numpy as np
import pytest

from rescue_sim.model import (scenario_from_dict, scenario_to_dict, ScenarioError, Simulation,
                              SimulationFault)
from rescue_sim.model.reference_models import isolated

DEFAULTS = scenario_to_dict(scenario_from_dict({}))
LEAVES = [(sec, key) for sec, block in DEFAULTS.items() if isinstance(block, dict)
          for key in block] + [(None, k) for k, v in DEFAULTS.items() if not isinstance(v, dict)]

CROSS_FIELD_KEYS = {'initial.distance_boat_widths', 'initial.height_above_water', 'boom.length',
                    'boom.root', 'sea.height', 'sea.period', 'boat.cg_offset', 'ship.depth',
                    'step', 'winch.max_speed'}

nasty = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-10**12, 10**12),
                  st.text(max_size=5), st.booleans(), st.none(),
                  st.lists(st.floats(allow_nan=True), max_size=4),
                  st.dictionaries(st.text(max_size=3), st.integers(), max_size=2))


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.tuples(st.sampled_from(LEAVES), nasty), min_size=1, max_size=4),
       st.booleans())
# (a higher davit head asks for a faster lowering than the default winch.max_speed allows)
@example(edits=[(('boom', 'root'), [0.0, 0.5, 41.0])], typo=False)
def test_any_scenario_loads_or_names_the_key(edits, typo):
    data: dict = {}
    for (sec, key), value in edits:
        if sec is None:
            data[key] = value
        else:
            data.setdefault(sec, {})[key] = value
    if typo:
        data['boat'] = dict(data.get('boat', {}), **{'masss': 1.0})
    try:
        sc = scenario_from_dict(data)
    except ScenarioError as exc:
        assert exc.path and exc.path in str(exc)
        top = exc.path.split('.')[0].split('[')[0]
        # Either a key of a section we edited, or one of the cross-field rules' keys.
        assert top in data or exc.path in CROSS_FIELD_KEYS, exc.path
        return
    assert not typo
    # What loads is physically sane.
    assert sc.boat.mass > 0 and math.isfinite(sc.duration)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.integers(-3, 8), st.one_of(
    st.floats(allow_nan=True, allow_infinity=True), st.none(), st.text(max_size=3))),
    min_size=1, max_size=6))
def test_winch_commands_are_refused_or_applied_never_crash(cmds):
    sim = _SIM
    sim.reset()
    for mode, speed in cmds:
        ok, why = sim.command(mode, speed)
        assert isinstance(ok, bool) and isinstance(why, str) and why
        if not ok and mode in (0, 1, 2):
            assert why.startswith(('speed:', 'mode:', 'refused'))
    out = sim.advance()
    assert np.all(np.isfinite(out.boat_position)) and np.isfinite(out.payout)
    assert abs(out.payout_speed) <= sim.sc.winch.max_speed


_SIM = Simulation(isolated({'winch': {'mode': 'manual'}}))


def test_diverging_state_is_a_fault_and_reset_recovers():
    sc = scenario_from_dict({'integrator': 'verlet', 'step': 0.01,
                             'sea': {'spectrum': 'calm'}})   # far too coarse
    sim = Simulation(sc)
    with pytest.raises(SimulationFault) as err:
        sim.run(5.0)
    assert 'diverged' in str(err.value) or 'non-finite' in str(err.value)
    assert sim.phase == 'fault'
    assert not sim.command(1, 0.5)[0]
    with pytest.raises(SimulationFault):
        sim.advance()
    sim.reset()
    assert sim.phase == 'hanging' and sim.time == 0.0
    assert np.all(np.isfinite(sim.output().boat_position))


def test_nan_never_reaches_a_message():
    from rescue_sim.messages.topics import state_records
    sim = Simulation(isolated())
    out = sim.output()
    out.boat_position = np.array([0.0, math.nan, 1.0])
    with pytest.raises(ValueError, match='non-finite value in an outgoing message: '
                                         'boat_position'):
        state_records(out)
    out.boat_position = np.zeros(3)
    out.tension = math.inf
    with pytest.raises(ValueError, match='tension'):
        state_records(out)
    out.tension = -1e300                  # finite: its square overflows, yet it passes
    assert -1e300 in state_records(out)['/sling/state'][1]


def test_same_seed_gives_byte_identical_bags(tmp_path):
    from rescue_sim.model import load_scenario
    from rescue_sim.apps.runner import run_headless
    sc = load_scenario(__import__('pathlib').Path(__file__).parents[1] / 'config' /
                       'default.yaml')
    blobs = []
    for name in ('a', 'b'):
        bag = tmp_path / name / 'bag'
        bag.parent.mkdir()
        run_headless(sc, bag=bag, duration=2.0)
        blobs.append(((bag / 'bag.mcap').read_bytes(), (bag / 'metadata.yaml').read_bytes()))
    assert blobs[0] == blobs[1]
