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

"""Scenario files: defaults from the paper's tables, strict errors naming the key path."""
import math
from pathlib import Path
import subprocess
import sys

import pytest

from rescue_sim.model import load_scenario, scenario_from_dict, ScenarioError

CONFIG = Path(__file__).resolve().parents[1] / 'config'


def test_defaults_are_the_papers_tables():
    sc = scenario_from_dict({})
    assert sc.boat.mass == 2120.0
    assert sc.boat.inertia == [2023.0, 4785.0, 4975.0]
    assert sc.boat.cross_section_areas == [2.3, 4.8, 9.3]
    assert (sc.boat.length, sc.boat.beam, sc.boat.height) == (4.6, 2.2, 1.1)
    assert sc.ship.length_pp == 126.0 and sc.ship.beam == 20.8 and sc.ship.draft == 4.4
    assert sc.contact.restitution == 0.8
    assert sc.contact.youngs_modulus_boat == 55e9 and sc.contact.youngs_modulus_ship == 200e9
    # Displacement trusted from the geometry, not Table 2's 14,680 t.
    assert sc.ship_displacement() == pytest.approx(0.68 * 126 * 20.8 * 4.4 * 1025, rel=1e-12)


def test_initial_gap_is_two_boat_widths():
    sc = scenario_from_dict({})
    assert sc.initial_gap() == pytest.approx(2.0 * 2.2, abs=1e-12)
    sc5 = scenario_from_dict({'initial': {'distance_boat_widths': 2.5}})
    assert sc5.initial_gap() == pytest.approx(5.5, abs=1e-12)


def test_sea_state_table_fills_height_and_period():
    sc = scenario_from_dict({'sea': {'sea_state': 5}})
    assert sc.sea_height_period() == (3.25, 9.7)


def test_regular_wave_period_from_wavelength():
    sc = load_scenario(CONFIG / 'paper_exp1.yaml')
    h, t = sc.sea_height_period()
    assert h == 3.0
    # Deep water: T = sqrt(2 pi L / g).
    assert t == pytest.approx(math.sqrt(2 * math.pi * 245 / 9.81), rel=1e-12)


@pytest.mark.parametrize('name', ['default.yaml', 'paper_exp1.yaml', 'paper_exp2.yaml'])
def test_shipped_scenarios_load(name):
    sc = load_scenario(CONFIG / name)
    assert sc.duration > 0


@pytest.mark.parametrize('data, path', [
    ({'boat': {'mass': -5.0}}, 'boat.mass'),
    ({'boat': {'mass': 'heavy'}}, 'boat.mass'),
    ({'boat': {'mass': float('nan')}}, 'boat.mass'),
    ({'boat': {'inertia': [1.0, 2.0]}}, 'boat.inertia'),
    ({'boat': {'inertai': [1.0, 2.0, 3.0]}}, 'boat.inertai'),
    ({'sea': {'spectrum': 'stormy'}}, 'sea.spectrum'),
    ({'sea': {'sea_state': 12}}, 'sea.sea_state'),
    ({'sea': {'spectrum': 'regular', 'sea_state': None, 'height': 20.0, 'period': 3.0}},
     'sea.height'),
    ({'winch': {'on_load_release': 'yes'}}, 'winch.on_load_release'),
    ({'duration': float('inf')}, 'duration'),
    ({'dureation': 3.0}, 'dureation'),
    ({'boom': {'length': 8.0}}, 'boom.length'),
])
def test_bad_values_name_the_key(data, path):
    with pytest.raises(ScenarioError) as err:
        scenario_from_dict(data)
    assert err.value.path == path
    assert path in str(err.value)


def test_typo_suggests_the_key():
    with pytest.raises(ScenarioError, match="did you mean 'mass'"):
        scenario_from_dict({'boat': {'mas': 2000.0}})


def test_bad_file_exits_nonzero_with_key_path(tmp_path):
    bad = tmp_path / 'bad.yaml'
    bad.write_text('boat:\n  mass: -1\n')
    proc = subprocess.run([sys.executable, '-m', 'rescue_sim.cli.main', 'check', str(bad)],
                          capture_output=True, text=True,
                          env={**__import__('os').environ,
                               'PYTHONPATH': str(Path(__file__).resolve().parents[1])})
    assert proc.returncode != 0
    assert 'boat.mass' in proc.stderr


def test_check_reports_the_steps_and_what_stepping_the_start_costs(tmp_path):
    # The estimate steps the real start: its sample is what was simulated, the steps those
    # the schemes took, and the whole run's wall time is the duration at the sampled rate.
    from rescue_sim.apps.runner import CostEstimate, estimate_cost
    sc = scenario_from_dict({'duration': 30.0})
    cost = estimate_cost(sc, sample=0.2, budget=60.0)
    assert cost.sampled == pytest.approx(0.2, abs=1e-9)
    assert (cost.outer_step, cost.chain_step, cost.duration) == (0.02, 0.005, 30.0)
    assert 0.0 < cost.contact_step < 1e-3
    assert cost.run_wall == pytest.approx(30.0 * cost.wall / cost.sampled, rel=1e-12)
    assert 'warning' not in CostEstimate(1.0, 0.01, 40.0, 0.02, 1e-7, 4e-5).text()
    slow = CostEstimate(0.02, 0.6, 40.0, 0.02, 1e-7, 4e-5).text()
    assert 'chain 0.1 us' in slow and 'about 20 min headless' in slow
    assert 'warning       slower than real time' in slow
    # A wall budget ends the sample early, after one output at least.
    quick = estimate_cost(sc, sample=10.0, budget=0.0)
    assert quick.sampled == pytest.approx(0.02, abs=1e-12)
    # And `check` prints it after the scenario's line.
    proc = subprocess.run([sys.executable, '-m', 'rescue_sim.cli.main', 'check',
                           str(CONFIG / 'default.yaml')], capture_output=True, text=True,
                          env={**__import__('os').environ,
                               'PYTHONPATH': str(Path(__file__).resolve().parents[1])})
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    assert lines[0].endswith(')') and ': ok (' in lines[0]
    assert lines[1].startswith('steps         outer 20 ms, chain 5 ms, contact ')
    assert lines[2].startswith('cost          real-time factor ')


def test_check_fails_a_start_that_faults_and_names_the_fault(tmp_path, monkeypatch, capsys):
    # No scenario `check` accepts is known to fault at its start (the sweeps found none), so
    # the fault is forced: `check` must say it and fail, not print "ok" and an infinite cost.
    from rescue_sim.cli.main import main
    from rescue_sim.model import SimulationFault, Simulation
    good = tmp_path / 'good.yaml'
    good.write_text('duration: 5.0\n')
    assert main(['check', str(good)]) == 0
    assert ': ok (' in capsys.readouterr().out

    def diverge(self, duration=None):
        raise SimulationFault('diverged: speed 3e+02 m/s in boat at t = 0.0200 s')
    monkeypatch.setattr(Simulation, 'advance', diverge)
    assert main(['check', str(good)]) == 1
    out, err = capsys.readouterr()
    assert 'ok' not in out and 'real-time factor' not in out
    assert 'faults at its start: diverged: speed 3e+02 m/s in boat at t = 0.0200 s' in err


def test_scenario_key_reference_is_up_to_date():
    from rescue_sim.model.scenario import schema_markdown
    doc = Path(__file__).resolve().parents[3] / 'docs' / 'scenario.md'
    assert doc.read_text() == schema_markdown(), 'run: rescue-sim keys --out docs/scenario.md'
    assert '`boat.mass` | 2120 | mass [kg]' in doc.read_text()


@pytest.mark.parametrize('thread', [False, True])
def test_the_process_leaves_with_its_output_flushed_and_its_code(thread):
    # cli.main.leave skips the interpreter's teardown: what was buffered still goes out, the
    # code is kept, and a thread still running is waited for (the normal exit).
    script = ('import sys, threading, time\n'
              'from rescue_sim.cli.main import leave\n'
              "sys.stdout.write('x' * 100000)\n"
              "threading.Thread(target=lambda: (time.sleep(0.3), print('thread done'))).start()\n"
              if thread else
              'import sys\nfrom rescue_sim.cli.main import leave\n'
              "sys.stdout.write('x' * 100000)\n")
    script += "sys.stdout.write('end')\nleave(3)\n"
    proc = subprocess.run([sys.executable, '-c', script], capture_output=True, text=True,
                          env={**__import__('os').environ,
                               'PYTHONPATH': str(Path(__file__).resolve().parents[1])})
    assert proc.returncode == 3, proc.stderr
    assert proc.stdout.startswith('x' * 100000)
    assert ('thread done' in proc.stdout) == thread
    assert proc.stdout.rstrip().endswith('thread done' if thread else 'end')
