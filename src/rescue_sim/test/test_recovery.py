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
Recovery in waves: the waterborne start, snatch loads, constant tension, the SS4 recovery.

Closed forms: hydrostatic rest (buoyancy = m g); a mass falling s onto an undamped spring k
under gravity, m g (s + x) = k x^2 / 2, so F_peak = m g + sqrt((m g)^2 + 2 k m g s), with
k the wire EA / l0 alone or in series with the absorber's spring.
"""
from __future__ import annotations

import math
import re

import numpy as np
import pytest

from rescue_sim.messages.resources import default_scenario_path
from rescue_sim.model import load_scenario, scenario_from_dict, Simulation, with_overrides
from rescue_sim.model.constants import G


def _calm(**blocks):
    data = {'sea': {'spectrum': 'calm'}, 'ship': {'motion': 'fixed'}, 'boom': {'model': 'rigid'},
            'boat': {'drag_coefficient_air': 0.0}, 'output_rate': 500.0}
    for k, v in blocks.items():
        data.setdefault(k, {}).update(v)
    return Simulation(scenario_from_dict(data))


def test_waterborne_start_floats_at_rest_hooked_with_the_asked_slack():
    sim = _calm(initial={'mode': 'waterborne', 'slack': 0.7}, winch={'mode': 'hold'})
    o = sim.output()
    weight = sim.system.mass * G
    assert o.phase == 'waterborne_hooked' and o.hooked and o.tension == 0.0
    assert sim.winch.wire_payout - o.sling_length == pytest.approx(0.7, abs=1e-9)
    assert o.buoyancy == pytest.approx(weight, rel=2e-3)
    tip = o.boom_nodes[-1]
    assert o.boat_position[:2] == pytest.approx(tip[:2], abs=1e-9)   # under the boom tip
    z0 = o.boat_position[2]
    outs = sim.run(5.0)
    assert max(abs(x.boat_position[2] - z0) for x in outs) < 1e-3
    assert all(x.phase == 'waterborne_hooked' and x.hook_state == 'armed' for x in outs[10:])


@pytest.mark.parametrize('absorber, raise_', [(None, 0.03), (2.0e5, 0.15)])
def test_snatch_from_slack_is_the_spring_mass_peak(absorber, raise_):
    ab = {'stiffness': absorber, 'travel': 1.0} if absorber else {}
    sim = _calm(initial={'height_above_water': 3.0}, sling={'damping_ratio': 0.0},
                winch={'mode': 'hold', 'brake_factor': 5.0, 'shock_absorber': ab})
    sim.set_boat_state(sim.s.q[0:3] + [0.0, 0.0, raise_])      # lift the boat: slack wire
    sim.advance(0.002)                                         # (the absorber relaxes)
    slack = sim.winch.wire_payout - sim.output().sling_length
    assert slack > 0.01
    m = sim.sc.boat.mass
    k = sim.system.sling.stiffness(sim.winch.wire_payout)
    if absorber:
        k = 1.0 / (1.0 / k + 1.0 / absorber)
    outs = sim.run(1.0)
    peak = max(x.tension for x in outs)
    expected = m * G + math.sqrt((m * G) ** 2 + 2 * k * m * G * slack)
    assert peak == pytest.approx(expected, rel=0.01)
    assert outs[-1].slack_taut_events >= 1
    assert outs[-1].peak_tension >= peak               # the core's peak sees every step
    if absorber:
        assert max(x.absorber_stroke for x in outs) == pytest.approx(
            expected / absorber, rel=0.02)


def test_the_absorber_lowers_the_snatch_of_the_same_drop():
    peaks = {}
    for name, ab in (('bare', {}), ('absorber', {'stiffness': 2.0e5, 'damping': 2.0e4})):
        sim = _calm(initial={'height_above_water': 3.0},
                    winch={'mode': 'hold', 'brake_factor': 5.0, 'shock_absorber': ab})
        sim.set_boat_state(sim.s.q[0:3] + [0.0, 0.0, 0.25])
        peaks[name] = max(x.tension for x in sim.run(1.5))
    assert peaks['absorber'] < 0.5 * peaks['bare']


def test_constant_tension_holds_its_setpoint_while_the_boat_heaves():
    base = load_scenario(default_scenario_path())
    sc = with_overrides(base, {
        'sea': {'spectrum': 'regular', 'height': 1.5, 'period': 8.0, 'sea_state': None},
        'ship': {'motion': 'fixed'}, 'initial': {'mode': 'waterborne', 'slack': 0.5},
        'winch': {'mode': 'hold', 'tensioning': 'constant_tension'}})
    sim = Simulation(sc)
    setpoint = sim.winch.tension_setpoint
    assert setpoint == pytest.approx(0.2 * sim.sc.working_load())
    outs = [o for o in sim.run(60.0) if o.time > 20.0]       # taken up, waves ramped in
    tension = np.array([o.tension for o in outs])
    heave = np.array([o.boat_position[2] for o in outs])
    assert np.ptp(heave) > 1.2                                # the boat rides the waves
    assert np.abs(tension / setpoint - 1.0).max() < 0.05      # within 5 % of the setpoint
    assert all(o.winch_mode == 'tension' and o.tension_setpoint == setpoint for o in outs)


def _recover(tensioning: str) -> tuple[Simulation, list]:
    base = load_scenario(default_scenario_path())
    sc = with_overrides(base, {'initial': {'mode': 'waterborne', 'slack': 1.0},
                               'winch': {'mode': 'recover', 'tensioning': tensioning,
                                         'start_delay': 10.0}})
    sim = Simulation(sc)
    phases = []
    while sim.time < 80.0 and sim.phase != 'stowed':
        o = sim.advance(0.1)
        if not phases or phases[-1] != o.phase:
            phases.append(o.phase)
    return sim, phases


def test_recovery_in_sea_state_4_with_and_without_tensioning():
    weight = None
    peaks = {}
    for tensioning in ('off', 'constant_tension'):
        sim, phases = _recover(tensioning)
        o = sim.output()
        weight = sim.control.weight
        assert o.phase == 'stowed' and not o.message, (tensioning, phases)
        assert phases[0] == 'waterborne_hooked' and 'hoisting' in phases
        assert o.payout == pytest.approx(sim.sc.winch.stow_payout, abs=0.01)
        assert o.keel_clearance > 3.0 and o.winch_mode == 'hold'
        assert o.contacts == 0
        peaks[tensioning] = o.peak_tension / weight
        events = [e.detail for e in sim.take_instructor_events()]
        assert any('recovery: stowed' in d for d in events)
    print(f'peak tension / weight, sea state 4: off {peaks["off"]:.3f}, constant tension '
          f'{peaks["constant_tension"]:.3f}')
    assert peaks['constant_tension'] < peaks['off']
    assert peaks['constant_tension'] < 1.5


def _released_afloat(**winch):
    base = load_scenario(default_scenario_path())
    sc = with_overrides(base, {'sea': {'spectrum': 'calm'},
                               'boat': {'propulsion': {'autopilot': False}},
                               'winch': winch})
    sim = Simulation(sc)
    while sim.phase != 'released' and sim.time < 60.0:
        sim.advance(0.1)
    assert sim.phase == 'released'
    return sim


def test_hook_on_is_refused_out_of_reach_with_the_distance_then_recovers_to_the_stow():
    from rescue_sim.model.winch import HOIST, HOLD, LOWER, RECOVER
    sim = _released_afloat()
    assert sim.command(RECOVER, 0.0, True)[1].startswith('refused: the hook is not on')
    sim.command(LOWER, 1.0)                       # pay out 3 m of empty fall: out of reach
    sim.advance(4.0)
    sim.command(HOLD)
    sim.advance(0.5)
    ok, why = sim.hook_on()
    assert not ok and re.search(r'the hook is \d+\.\d\d m from the boat', why) \
        and 'winch.hook_reach 1.00 m' in why
    sim.command(HOIST, 0.8)                       # haul the empty fall back up a little
    sim.advance(3.6)
    sim.command(HOLD)
    sim.advance(0.5)
    ok, why = sim.hook_on()
    assert ok, why
    o = sim.output()
    assert o.hooked and o.phase == 'waterborne_hooked'
    assert sim.command(RECOVER, 0.0, True)[0]
    while sim.phase != 'stowed' and sim.time < 150.0:
        o = sim.advance(0.5)
    assert o.phase == 'stowed' and o.payout == pytest.approx(sim.sc.winch.stow_payout, abs=0.01)
    assert o.keel_clearance > 3.0
    details = [e.detail for e in sim.take_instructor_events()]
    assert any('hook on: refused' in d for d in details)
    assert any(d.startswith('hooked on at') for d in details)


def test_headless_hook_on_at_connects_the_released_boat_once():
    from rescue_sim.model.winch import HOLD, LOWER
    sim = _released_afloat(hook_on_at=25.0, mode='autopilot')
    sim.command(LOWER, 0.3)                       # some slack on the empty fall first
    sim.advance(1.0)
    sim.command(HOLD)
    sim.advance(30.0 - sim.time)
    o = sim.output()
    assert o.hooked and o.hook_state == 'armed' and o.phase == 'waterborne_hooked'
    assert sum('hooked on at 25.00 s' in e.detail for e in sim.take_instructor_events()) == 1
