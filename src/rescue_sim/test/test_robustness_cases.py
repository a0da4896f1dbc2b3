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

"""The valid scenarios that used to end in a fault or a traceback, as fixed tests."""
import subprocess
import sys

import numpy as np
import pytest

from rescue_sim.model import load_scenario, scenario_from_dict, ScenarioError, Simulation

CALM_HOLD = {'sea': {'spectrum': 'calm'}, 'ship': {'motion': 'fixed'},
             'winch': {'mode': 'hold'}}


def _scenario(**blocks):
    data = {k: dict(v) for k, v in CALM_HOLD.items()}
    for k, v in blocks.items():
        data.setdefault(k, {}).update(v)
    return scenario_from_dict(data)


def test_large_deflection_boom_hangs_still_from_its_static_equilibrium():
    # W = P L^2 / EI ~ 1.9: the wire to the keel at 3 m is shorter than the winch's hoist
    # limit; it used to be lengthened to that limit at the first step (slack, then a snatch
    # that Newton could not follow).
    sc = _scenario(boom={'length': 5.0, 'elevation': 0.0, 'nodes': 16,
                         'second_moment': 1.3e-6, 'area': 2.0e-3},
                   initial={'distance_boat_widths': None, 'height_above_water': 3.0})
    sim = Simulation(sc)
    start = sim.output()
    outs = sim.run(3.0)
    assert all(o.phase == 'hanging' for o in outs)
    weight = sim.system.mass * sim.system.g
    tension = np.array([o.tension for o in outs])
    assert np.max(np.abs(tension - weight)) < 1e-3 * weight
    drift = np.max(np.abs(outs[-1].boom_nodes - start.boom_nodes))
    assert drift < 1e-5


def test_close_in_swing_with_the_default_boom_strikes_and_keeps_stepping():
    # At 0.2 boat widths the boom is short and stiff: its explicit stability bound is below
    # the Hertz contact sub-step, which used to blow the boom up at the switch to contact.
    # The strike loads the wire past the brake's 1.5 x working load (it slips a few cm with
    # the default); a brake three times as strong keeps the winch out of the picture.
    sc = _scenario(initial={'distance_boat_widths': 0.2, 'height_above_water': 2.0,
                            'swing_angle': 0.3}, winch={'brake_factor': 3.0})
    sim = Simulation(sc)
    assert sim.dt_contact <= sim.stable_step()
    outs = sim.run(4.0)
    assert sim.tracker.count > 0
    speeds = np.array([np.linalg.norm(o.boat_velocity) for o in outs])
    assert np.all(np.isfinite(speeds)) and speeds.max() < 3.0
    assert all(o.phase == 'hanging' for o in outs)


def test_a_start_inside_the_ship_is_refused_naming_the_key():
    sc = _scenario(initial={'distance_boat_widths': 0.2, 'swing_angle': -0.5})
    with pytest.raises(ScenarioError, match='initial.swing_angle'):
        Simulation(sc)


def test_a_keel_above_the_loaded_boom_tip_is_refused_naming_the_key():
    sc = _scenario(boom={'length': 5.0, 'elevation': 0.0, 'second_moment': 1.3e-6,
                         'area': 2.0e-3},
                   initial={'distance_boat_widths': None, 'height_above_water': 5.0})
    with pytest.raises(ScenarioError, match='initial.height_above_water'):
        Simulation(sc)


def test_a_wire_that_hangs_the_keel_under_water_is_refused_naming_the_key():
    # sling.length sets the start instead of initial.height_above_water: a 200 m wire put the
    # keel 193 m down, and check said ok while the run faulted at t = 0.
    for length in (200.0, 10.0):
        with pytest.raises(ScenarioError, match=r'sling\.length.*below still water') as err:
            Simulation(_scenario(sling={'length': length}))
        most = float(str(err.value).split('about ')[1].split(' m')[0])
        out = Simulation(_scenario(sling={'length': most})).advance(1.0)   # the bound runs
        keel = out.keel_clearance
        assert np.isfinite(keel) and keel > -0.5 and out.phase == 'hanging'
    # The height itself may be 0 (the keel at the water, to the last digit either side).
    assert Simulation(_scenario(initial={'height_above_water': 0.0})).advance().keel_clearance \
        == pytest.approx(0.0, abs=1e-3)


def test_run_and_check_report_a_set_up_error_in_one_line(tmp_path):
    path = tmp_path / 'inside.yaml'
    path.write_text('initial: {distance_boat_widths: 0.2, swing_angle: -0.5}\n'
                    'sea: {spectrum: calm}\nship: {motion: fixed}\nduration: 1\n')
    for cmd in ('check', 'run'):
        out = subprocess.run([sys.executable, '-m', 'rescue_sim.cli.main', cmd, str(path)],
                             capture_output=True, text=True, timeout=120)
        assert out.returncode == 2, out.stderr
        lines = out.stderr.strip().splitlines()
        assert len(lines) == 1 and 'initial.swing_angle' in lines[0], out.stderr
        assert 'Traceback' not in out.stderr


def test_a_recorded_run_reports_a_set_up_error_or_an_existing_bag_in_one_line(tmp_path):
    bad, good, bag = tmp_path / 'inside.yaml', tmp_path / 'ok.yaml', tmp_path / 'bag'
    bad.write_text('initial: {distance_boat_widths: 0.2, swing_angle: -0.5}\n'
                   'sea: {spectrum: calm}\nship: {motion: fixed}\nduration: 1\n')
    good.write_text('sea: {spectrum: calm}\nship: {motion: fixed}\nduration: 1\n')
    for scenario, key in ((bad, 'initial.swing_angle'), (good, '--bag')):
        out = subprocess.run([sys.executable, '-m', 'rescue_sim.cli.main', 'run', str(scenario),
                              '--bag', str(bag)], capture_output=True, text=True, timeout=120)
        assert out.returncode == 2, out.stderr
        lines = out.stderr.strip().splitlines()
        assert len(lines) == 1 and key in lines[0], out.stderr
        if key == '--bag':
            assert 'exists already' in lines[0] and list(bag.iterdir()) == []
        else:
            assert not bag.exists()            # the run never started: no bag
            bag.mkdir()


def test_numbers_in_exponent_form_are_numbers(tmp_path):
    path = tmp_path / 'exp.yaml'
    path.write_text('boom: {youngs_modulus: 2.1e11, second_moment: 2e-4}\n'
                    'sling: {youngs_modulus: 1E+11}\ncontact: {substep: .5e-5}\n')
    sc = load_scenario(path)
    assert sc.boom.youngs_modulus == 2.1e11 and sc.boom.second_moment == 2e-4
    assert sc.sling.youngs_modulus == 1e11 and sc.contact.substep == 5e-6
    assert isinstance(sc.seed, int)


@pytest.mark.parametrize('text, key', [('boat: {mass: 1e99}\n', 'boat.mass'),
                                       ('boat: {mass: .nan}\n', 'boat.mass'),
                                       ('boom: {nodes: 1e3}\n', 'boom.nodes')])
def test_out_of_range_exponent_numbers_are_refused_naming_the_key(tmp_path, text, key):
    path = tmp_path / 'bad.yaml'
    path.write_text(text)
    with pytest.raises(ScenarioError, match=key):
        load_scenario(path)


def test_a_heavily_bent_boom_whipping_back_after_the_release_keeps_stepping():
    # Found by the property test: W ~ 5.7, the boat released in a sea-state-6 regular sea;
    # the unloaded boom springs back, its compression makes the chain Jacobian indefinite at
    # the 5 ms step and the unpivoted LU met a zero pivot (ZeroDivisionError). Now the step
    # is halved instead.
    sc = scenario_from_dict({
        'duration': 8.0, 'seed': 7140,
        'sea': {'sea_state': 6, 'spectrum': 'regular', 'direction': -1.466442965341845},
        'ship': {'motion': 'waves'},
        'initial': {'distance_boat_widths': 0.3140541196549742, 'swing_angle': 1 / 3,
                    'height_above_water': 1.3},
        'boom': {'model': 'flexible', 'side': 'port', 'nodes': 10, 'elevation': 0.15034475,
                 'second_moment': 1.37272708499756e-07},
        'winch': {'mode': 'autopilot', 'start_delay': 0.0}})
    sim = Simulation(sc)
    outs = sim.run(8.0)
    assert sim.phase == 'released'
    assert all(np.isfinite(o.boat_position).all() for o in outs)
    assert sim.free.carry.info[4] > 0                # the step was halved on the way


def test_a_brake_too_weak_for_the_boat_chatters_stick_slip_without_a_fault():
    # The brake holds 0.96 of the weight: the drum sticks and slips from step to step, the
    # step size with it (the slipping drum's bound, then the outer step). The chain's
    # Jacobian, kept from the small step, used to fail Newton on the next large one.
    from scenario_space import build, launch
    data = {'duration': 3.0, 'seed': 4557,
            'sea': {'sea_state': 3, 'spectrum': 'pierson_moskowitz', 'direction': -1.7326},
            'initial': {'distance_boat_widths': 1.1, 'swing_angle': 0.0748,
                        'height_above_water': 1.205},
            'boom': {'model': 'flexible', 'side': 'port', 'nodes': 22, 'elevation': 0.3366},
            'winch': {'mode': 'autopilot', 'start_delay': 0.402, 'speed': 0.2593,
                      'drum_inertia': 1.0, 'drum_radius': 0.5155, 'brake_factor': 0.96,
                      'governor_engage': 0.88},
            '__W': 0.5}
    assert build(data).winch.brake_factor < 1.0
    kind, info = launch(data)
    assert kind == 'ok', info


@pytest.mark.parametrize('blocks, key, words', [
    # the autopilot's first LOWER used to raise CommandError mid-run (a traceback)
    ({'winch': {'speed': 5.0}}, 'winch.speed', 'exceeds winch.max_speed 1.3'),
    ({'winch': {'max_speed': 0.13}}, 'winch.max_speed', 'LSA Code 6.1.2 minimum'),
    ({'ship': {'depth': 60.0}}, 'winch.max_speed', '0.4 + 0.02 H = 1.547'),
    ({'winch': {'hoist_speed': 2.0}}, 'winch.hoist_speed', 'exceeds winch.max_speed'),
    ({'winch': {'motor_speed': 0.5}}, 'winch.hoist_speed', 'exceeds the hoist motor speed 0.5'),
    # boats no hull of their box and mass has: they diverged at t = 0
    ({'boat': {'mass': 50.0}}, 'boat.mass', 'must be >= 100'),
    ({'boat': {'mass': 21200.0}}, 'boat.mass', 'displaces 1.141e+04 kg of sea water'),
    ({'boat': {'inertia': [1e-3, 1e-3, 1e-3]}}, 'boat.inertia', 'x moment 0.001 kg m^2'),
    ({'boat': {'cross_section_areas': [2.3, 4.8, 21.0]}}, 'boat.cross_section_areas',
     "twice the hull box's face 10.12 m^2"),
    ({'boat': {'added_mass': [1e9, 0, 0, 0, 0, 0]}}, 'boat.added_mass', 'surge term 1e+09'),
])
def test_a_scenario_its_own_winch_or_hull_contradicts_is_refused_naming_the_key(blocks, key,
                                                                                words):
    data = {'sea': {'spectrum': 'calm'}, 'ship': {'motion': 'fixed'}}
    for k, v in blocks.items():
        data.setdefault(k, {}).update(v)
    with pytest.raises(ScenarioError, match=key.replace('.', r'\.')) as err:
        scenario_from_dict(data)
    assert words in str(err.value)


def test_a_boom_that_would_fold_is_refused_instead_of_solved_for_minutes():
    # W = P L^2 / EI = 5.9e4: the continuation asked for 235,000 load steps
    for mode in ('hanging', 'waterborne'):
        with pytest.raises(ScenarioError, match=r'boom\.second_moment.*W = P L\^2 / EI'):
            Simulation(_scenario(boom={'second_moment': 1e-10}, initial={'mode': mode}))


def test_the_lightest_boat_accepted_rides_the_waves_on_a_shorter_outer_step():
    from rescue_sim.model.schemes import OUTER_STEP
    default = Simulation(load_scenario(_default()))
    assert default.free.step_size == OUTER_STEP          # a real boat: unchanged
    # 100 kg, inertia a tenth of the solid box's, areas twice the faces, ten times the added
    # mass, drag 10: it diverged after water entry on the 20 ms outer step (at 11.3 s from
    # the default 5 m; from the 1 m here, released at 2.6 s, at 4.8 s). Its step is 26 us.
    light = {'mass': 100.0, 'inertia': [5.05, 18.7, 23.0],
             'cross_section_areas': [4.8, 10.1, 20.2], 'drag_coefficient_water': 10.0,
             'added_mass': [1000.0, 1000.0, 1000.0, 50.0, 187.0, 230.0]}
    sim = Simulation(scenario_from_dict({'boat': light, 'winch': {'speed': 1.0,
                                                                  'start_delay': 0.5},
                                         'initial': {'height_above_water': 1.0}}))
    assert sim.free.step_size < 0.5 * OUTER_STEP
    outs = sim.run(6.0)
    assert outs[-1].phase == 'released' and sim.s.fault == ''
    assert max(abs(o.boat_velocity).max() for o in outs) < 5.0
    draft = 100.0 / (1025.0 * 4.6 * 2.2)                   # 1 cm: it floats on the surface
    assert abs(outs[-1].keel_clearance + draft) < 0.2


def test_a_wide_boat_launched_at_headway_enters_the_water_without_diverging():
    # beam 10 m at 8 m/s headway: the bottom's lift damps roll at rho C_L A_z |v_h| B^2 / 12
    # over I_x, about 100 1/s, which the 20 ms outer step kicked unstably (202 m/s at 10.5 s)
    from rescue_sim.model import with_overrides
    wide = {'ship': {'speed': 8.0}, 'boat': {'beam': 10.0}}
    sc = with_overrides(load_scenario(_default()), wide)
    sim = Simulation(sc)
    assert sim.free.step_size < 0.01
    outs = sim.run(20.0)
    assert outs[-1].phase == 'released' and sim.s.fault == ''
    assert max(np.linalg.norm(o.boat_omega) for o in outs) < 1.0


def test_a_boat_that_drifted_round_the_ship_s_end_meets_the_hull_from_outside():
    # The default launch left to drift found it at 2185 s: round the end (x > L/2) onto the
    # far side, then back along x; the launching side's plane saw its spheres 6.7 m "into"
    # the plating (1.5 MN, then 6.8e3 m/s). The hull now has both sides and closed ends.
    from rescue_sim.model.initial_state import floating_height
    sim = Simulation(load_scenario(_default()))
    end, half = sim.sc.ship.length_waterline / 2, sim.sc.ship.beam / 2
    z = floating_height(sim.system, end + 3.0, -20.0)
    sim.set_boat_state((end + 3.0, -20.0, z), velocity=(-1.0, 0.0, 0.0), hooked=False)
    outs = sim.run(8.0)
    assert outs[-1].boat_position[0] < end - 2.0           # back beside the ship's length
    assert sim.s.fault == '' and outs[-1].contacts == 0
    # its clearance is now to the starboard side: 20 m off, less the half beam and a sphere
    assert outs[0].clearance == pytest.approx(20.0 - half - 1.1, abs=0.3)
    assert all(0.0 < o.clearance < 9.0 for o in outs)
    # Pushed at the starboard side and at an end face, it is stopped from outside.
    for pos, vel in (((0.0, -half - 2.0), (0.0, 2.0)), ((end + 4.5, 5.0), (-2.0, 0.0))):
        sim = Simulation(load_scenario(_default()))
        z = floating_height(sim.system, *pos)
        sim.set_boat_state((*pos, z), velocity=(*vel, 0.0), hooked=False)
        outs = sim.run(3.0)
        assert sim.s.fault == '' and outs[-1].contacts >= 1
        assert outs[-1].min_clearance > -0.01                 # Hertz: millimetres
        assert np.dot(outs[-1].boat_velocity[:2], vel) <= 0.0  # it bounced back


def _default():
    from rescue_sim.messages.resources import default_scenario_path
    return default_scenario_path()


def test_a_wide_boat_starts_afloat_in_waves_for_a_recovery():
    # beam 10 m in sea state 4: the surface under the hull varies by more than the bracket of
    # the floating height allowed (brentq: "f(a) and f(b) must have different signs")
    from pathlib import Path
    from rescue_sim.model import with_overrides
    rec = Path(_default()).with_name('recovery.yaml')
    sim = Simulation(with_overrides(load_scenario(rec), {'boat': {'beam': 10.0}}))
    ev = sim.last
    # (1 % of the weight is 0.4 mm of draft on this 46 m^2 waterplane)
    assert ev.hydro.buoyancy == pytest.approx(sim.system.mass * sim.system.g, rel=1e-2)
    assert sim.output().keel_clearance < 0.0


def test_a_recovery_hoisting_slower_than_the_stow_creep_lifts_the_boat():
    # hoist_speed 0.01 m/s (the motor's top with motor_speed null): the lift's first command
    # asked for the 0.02 m/s creep and raised CommandError
    from pathlib import Path
    from rescue_sim.model import with_overrides
    rec = Path(_default()).with_name('recovery.yaml')
    sim = Simulation(with_overrides(load_scenario(rec), {'winch': {'hoist_speed': 0.01}}))
    outs = sim.run(36.0)                                  # the lift starts at 31.2 s
    lifting = [o for o in outs if o.winch_mode == 'hoist']
    assert lifting and outs[-1].phase in ('lifting', 'hoisting') and sim.s.fault == ''
    assert max(-o.payout_speed for o in lifting) == pytest.approx(0.01, rel=0.01)
