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
The winch as a machine and the instructor's faults, against closed forms.

A rigid boom on a still ship in a calm sea, no air drag: the boat hangs on the wire alone
(k = EA / l0), so each fault's consequence has a closed form (issue "The trainee's equipment
and the instructor's faults", item 6).
"""
import math

import numpy as np
import pytest

from rescue_sim.model import scenario_from_dict, Simulation
from rescue_sim.model.winch import HOLD, LOWER, RELEASE

G = 9.81


def _sim(faults=(), winch=None, height=7.0, **blocks):
    data = {'sea': {'spectrum': 'calm'}, 'ship': {'motion': 'fixed'},
            'boom': {'model': 'rigid'}, 'boat': {'drag_coefficient_air': 0.0},
            'initial': {'height_above_water': height}, 'output_rate': 200.0,
            'winch': {'mode': 'hold', **(winch or {})}, 'faults': list(faults)}
    for k, v in blocks.items():
        data.setdefault(k, {}).update(v)
    return Simulation(scenario_from_dict(data))


def _series(sim, duration):
    outs = sim.run(duration)
    return (np.array([o.time for o in outs]), np.array([o.payout_speed for o in outs]),
            np.array([o.tension for o in outs]), outs)


def test_brake_and_governor_failure_accelerate_the_payout_at_g_m_r2_over_m_r2_plus_j():
    sim = _sim([{'type': 'brake_failure', 'at': 0.5}, {'type': 'governor_failure', 'at': 0.5}])
    t, v, _, _ = _series(sim, 1.6)
    m, r, j = sim.sc.boat.mass, sim.sc.winch.drum_radius, sim.sc.winch.drum_inertia
    expected = G * m * r ** 2 / (m * r ** 2 + j)
    window = (t > 0.7) & (t < 1.6)
    slope = np.polyfit(t[window], v[window], 1)[0]
    assert slope == pytest.approx(expected, rel=0.01)
    assert abs(expected - G) > 0.05 * G          # the drum's inertia is visible in the test


@pytest.mark.parametrize('load_factor', [1.0, 1.3])
def test_brake_failure_alone_runs_at_the_governors_steady_speed(load_factor):
    weight = 2120.0 * G
    sim = _sim([{'type': 'brake_failure', 'at': 0.2}],
               winch={'working_load': load_factor * weight})
    t, v, _, _ = _series(sim, 3.0)
    w = sim.winch
    # G(v) = W (v^2 - ve^2) / (vg^2 - ve^2) = m g at the steady speed.
    steady = math.sqrt(w.engage_speed ** 2 + weight / w.working_load
                       * (w.governor_speed ** 2 - w.engage_speed ** 2))
    assert np.mean(v[t > 2.0]) == pytest.approx(steady, rel=0.005)
    assert np.ptp(v[t > 2.0]) < 0.01 * steady
    if load_factor == 1.0:
        assert steady == pytest.approx(sim.sc.winch.max_speed)   # the default governor speed


def test_wire_snag_peak_force_is_the_spring_mass_estimate():
    speed = 1.0
    sim = _sim([{'type': 'wire_snag', 'at': 3.0, 'duration': 1.0}], winch={'mode': 'manual'},
               sling={'damping_ratio': 0.0})
    sim.command(LOWER, speed)
    sim.run(2.9)
    assert sim.winch.speed == pytest.approx(speed)
    l0 = sim.winch.payout + 0.1 * speed             # the payout when the drum is blocked
    k = sim.system.sling.stiffness(l0)
    m = sim.sc.boat.mass
    _, _, tension, outs = _series(sim, 0.6)
    expected = m * G + speed * math.sqrt(k * m)
    assert tension.max() == pytest.approx(expected, rel=0.03)
    assert all(o.payout_speed == 0.0 for o in outs if 3.0 < o.time < 3.5)
    events = sim.take_instructor_events()
    assert any(e.kind == 'consequence' and 'drum blocked' in e.detail for e in events)


def test_premature_release_falls_for_sqrt_2h_over_g_to_the_water():
    sim = _sim([{'type': 'premature_release', 'at': 0.5}], height=5.0)
    keel0 = sim.output().keel_clearance
    _series(sim, 2.0)
    events = sim.take_instructor_events()
    opened = [e for e in events if 'hook opened on load' in e.detail]
    struck = [e for e in events if 'struck the water' in e.detail]
    assert len(opened) == 1 and opened[0].time == pytest.approx(0.5, abs=1e-9)
    assert f'keel {keel0:.1f} m above water' in opened[0].detail
    fall = struck[0].time - opened[0].time
    assert fall == pytest.approx(math.sqrt(2 * keel0 / G), rel=0.005)


def test_brake_slip_creeps_where_brake_and_governor_balance_the_load():
    weight = 2120.0 * G
    sim = _sim([{'type': 'brake_slip', 'at': 0.2, 'severity': 0.5}])
    t, v, _, _ = _series(sim, 3.0)
    w = sim.winch
    brake = 0.5 * w.brake_capacity
    # m g = B + G(v): the brake's remaining friction plus the governor carry the weight.
    creep = math.sqrt(w.engage_speed ** 2 + (weight - brake) / w.working_load
                      * (w.governor_speed ** 2 - w.engage_speed ** 2))
    assert np.mean(v[t > 2.0]) == pytest.approx(creep, rel=0.005)
    assert creep < 0.9 * w.governor_speed


def test_a_brake_slipping_under_a_hold_is_slipping_not_a_lowering():
    # The winch holds; the slipping brake pays the wire out at its creep: the phase says
    # slipping, and the lowering-speed criterion takes none of it as a slow lowering.
    from rescue_sim.record.assessment import Assessor, Sample
    sim = _sim([{'type': 'brake_slip', 'at': 0.2, 'severity': 0.5}])
    a = Assessor.for_scenario(sim.sc)
    outs = sim.run(3.0)
    for o in outs:
        a.add(Sample.from_output(o))
    phases = {o.phase for o in outs if o.time > 1.0}
    assert phases == {'slipping'} and all(o.payout_speed > 0.1 for o in outs if o.time > 1.0)
    assert outs[0].phase == 'hanging' and outs[0].winch_mode == 'hold'
    speed = next(c for c in a.criteria() if c.name == 'lowering_speed')
    assert math.isnan(speed.value) and speed.detail == 'no lowering yet'
    # Lowering on the trainee's lever is a lowering; a hold that holds is hanging.
    from rescue_sim.model.launch_control import hanging_phase
    from rescue_sim.model.winch import LEVER
    assert hanging_phase(LEVER, 0.5) == 'lowering' and hanging_phase(LEVER, 0.0) == 'hanging'
    assert hanging_phase(LOWER, 0.0) == 'lowering' and hanging_phase(HOLD, 0.0) == 'hanging'
    assert hanging_phase(HOLD, 0.01) == 'slipping'


def test_a_light_brake_slip_still_holds_the_boat():
    sim = _sim([{'type': 'brake_slip', 'at': 0.2, 'severity': 0.2}])   # 1.2 x the load
    _, v, _, _ = _series(sim, 2.0)
    assert np.all(v == 0.0)


def test_sudden_hold_shocks_the_wire_and_the_brake_slips_below_a_rigid_arrest():
    sim = _sim(winch={'mode': 'manual'}, sling={'damping_ratio': 0.0})
    sim.command(LOWER, 1.0)
    sim.run(3.0)
    paid = sim.winch.payout
    k, m = sim.system.sling.stiffness(paid), sim.sc.boat.mass
    sim.command(HOLD)
    _, v, tension, _ = _series(sim, 1.0)
    assert tension.max() > 1.3 * m * G                         # a shock, not a ramp
    # The brake slips at its capacity (plus the drum's inertia while it slows), so the peak
    # stays well below the blocked drum's m g + v sqrt(k m).
    assert tension.max() < 0.8 * (m * G + 1.0 * math.sqrt(k * m))
    assert sim.winch.payout > paid + 0.01 and v[-1] == 0.0


def test_faults_refused_with_the_field_named_and_the_run_goes_on():
    from rescue_sim.model import ScenarioError
    with pytest.raises(ScenarioError, match=r'faults\[0\]\.type'):
        _sim([{'type': 'gremlins', 'at': 1.0}])
    with pytest.raises(ScenarioError, match=r'faults\[1\]\.severity'):
        _sim([{'type': 'brake_slip'}, {'type': 'brake_slip', 'severity': 2.0}])
    sim = _sim()
    ok, why = sim.inject_fault('gremlins', 1.0, 0.0)
    assert not ok and why.startswith('type: unknown fault')
    ok, why = sim.inject_fault('brake_slip', float('nan'), 0.0)
    assert not ok and why.startswith('severity:')
    t0 = sim.time
    sim.run(0.1)
    assert sim.time > t0
    assert sim.inject_fault('hook_fails_to_open', 1.0, 0.0)[0]
    sim.run(0.1)
    assert [e.kind for e in sim.take_instructor_events()] == ['refused', 'refused', 'injected']


def test_hook_fails_to_open_and_interlock_failure():
    sim = _sim([{'type': 'interlock_failure', 'at': 0.0}], winch={'mode': 'manual'},
               height=3.0)
    sim.run(0.1)
    assert sim.output().hook_state == 'armed'               # reads waterborne in the air
    ok, why = sim.command(RELEASE)
    assert ok and 'on load' in why
    assert any('interlock read waterborne' in e.detail for e in sim.take_instructor_events())
    sim = _sim(winch={'mode': 'manual'})
    sim.inject_fault('hook_fails_to_open', 1.0, 0.0)
    sim.inject_fault('interlock_failure', 1.0, 0.0)
    sim.run(0.1)
    assert not sim.command(RELEASE)[0] and sim.output().hooked
    assert sim.clear_faults() == 2
    sim.run(0.1)
    assert sim.output().hook_state == 'locked'


def _afloat(**propulsion):
    sim = _sim(height=0.5, winch={'mode': 'manual'},
               boat={'propulsion': {'thrust_lag': 0.0, **propulsion}})
    sim.set_boat_state(sim.s.q[0:3] - [0, 0, 0.8], hooked=False)
    sim.run(4.0)                                   # settle afloat
    return sim


def test_thrust_accelerates_the_floating_boat_at_t_over_m_plus_added_mass():
    sim = _afloat()
    assert sim.output().phase == 'released' and abs(sim.output().keel_clearance) < 1.0
    v0 = sim.output().boat_velocity.copy()
    assert sim.helm(1.0, 0.0)[0]
    out = sim.advance(0.05)
    t = sim.sc.boat.propulsion.max_thrust
    a_surge = sim.system.hull.added_mass[0]
    accel = (out.boat_velocity[0] - v0[0]) / 0.05
    assert accel == pytest.approx(t / (sim.sc.boat.mass + a_surge), rel=0.02)


def test_thrust_lags_the_throttle_by_one_minus_exp():
    sim = _afloat(thrust_lag=2.0)
    sim.helm(0.5, 0.0)
    sim.run(2.0)
    assert sim.output().thrust == pytest.approx(0.5 * 4000.0 * (1 - math.exp(-1.0)), rel=1e-9)
    ok, why = sim.helm(1.5, 0.0)
    assert not ok and why.startswith('throttle:')
    ok, why = sim.helm(0.0, 2.0)
    assert not ok and why.startswith('steering:') and 'max_steering' in why
    before = sim.output().thrust
    sim.inject_fault('engine_failure', 1.0, 0.0)
    sim.run(10.0)
    assert sim.output().thrust == pytest.approx(before * math.exp(-5.0), rel=1e-6)


def test_autopilot_drives_away_from_the_side_after_the_release():
    from rescue_sim.model import load_scenario, with_overrides
    from rescue_sim.messages.resources import default_scenario_path
    base = load_scenario(default_scenario_path())
    ends = {}
    for auto in (False, True):
        sim = Simulation(with_overrides(base, {'boat': {'propulsion': {'autopilot': auto}}}))
        outs = sim.run(25.0)
        released = [o for o in outs if o.phase == 'released']
        assert released, 'the default launch releases'
        ends[auto] = (released[0].clearance, outs[-1].clearance, outs[-1].thrust)
    assert ends[True][2] == pytest.approx(4000.0, rel=0.01) and ends[False][2] == 0.0
    assert ends[True][1] > ends[False][1] + 10.0     # ten metres further from the side


@pytest.mark.parametrize('case', ['free', 'slipping brake', 'constant tension', 'governor'])
def test_the_compiled_drum_step_solves_the_drum_equation_of_its_mode(case):
    # winch module doc: m_d (v1 - v0) / h = T - B + M - G, the wire's tension T at the step's
    # mean payout l0 + h (v0 + v1) / 2 and speed (v0 + v1) / 2 (linearized in the step).
    from rescue_sim.model.sling import axial_tension
    from rescue_sim.model.winch import drum_step, TENSION
    sim = _sim()
    w, d = sim.winch, sim.winch.drum
    ea, zc, damping = sim._wire_law()
    h, v0, mode, target = 1e-4, 0.0, HOLD, 0.0      # (a short step: the wire stays taut)
    w.faults.governor = case == 'governor'
    w.faults.brake_scale = {'free': 0.0, 'slipping brake': 0.3}.get(case, 0.0)
    if case == 'constant tension':
        mode, v0 = TENSION, -0.1
    if case == 'governor':
        v0 = 0.95 * w.governor_speed
    length, rate = w.payout + 0.01, 0.05            # the wire stretched 1 cm, opening
    v1, payout, _, _, mean, wire, brake, gov, motor, slipping = drum_step(
        d, h, length, rate, True, mode, target, 0.0, v0, w.payout, 0.0)
    ahead = length + h * rate
    tension = axial_tension(ahead, rate, w.payout + 0.5 * h * (v0 + v1), 0.5 * (v0 + v1),
                            ea, zc, damping)
    assert tension > 0.5 * sim.sc.boat.mass * G                 # a loaded wire
    expected = {'free': 0.0, 'slipping brake': 0.3 * w.brake_capacity,
                'constant tension': w.tension_setpoint, 'governor': 0.0}[case]
    governor = 0.0
    if case == 'governor':   # G(v) = W (v^2 - ve^2) / (vg^2 - ve^2), linearized about v0
        ve, vg = w.engage_speed, w.governor_speed
        span = vg ** 2 - ve ** 2
        governor = w.working_load * ((v0 ** 2 - ve ** 2) + 2 * v0 * (v1 - v0)) / span
        assert gov == pytest.approx(governor, rel=1e-9)
        assert v1 > v0 > ve
    assert w.drum_mass * (v1 - v0) / h == pytest.approx(tension - expected - governor,
                                                        rel=1e-4, abs=1e-3 * tension)
    assert mean == pytest.approx(0.5 * (v0 + v1), rel=1e-12)
    assert payout == pytest.approx(w.payout + mean * h, rel=1e-12)
    assert wire == pytest.approx(tension, rel=1e-4)
    assert abs(brake) == pytest.approx(expected if case == 'slipping brake' else 0.0, abs=1e-9)
    assert slipping == (mode == HOLD)                 # (held, the drum moved: it slipped)
    assert motor == pytest.approx(-w.tension_setpoint if case == 'constant tension' else 0.0)
