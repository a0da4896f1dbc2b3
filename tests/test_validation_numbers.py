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

"""The key numbers of docs/validation.md, recomputed and held to what the document reports."""
import importlib.util
import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
REPORTED = json.loads((ROOT / 'docs' / 'validation.json').read_text())


@pytest.fixture(scope='module')
def validation(tmp_path_factory):
    spec = importlib.util.spec_from_file_location('run_all', ROOT / 'validation' / 'run_all.py')
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    mod.FIG = tmp_path_factory.mktemp('fig')          # do not touch the committed figures
    return mod


def test_boom_profile_error(validation):
    res = validation.boom_profile()
    rep = REPORTED['boom_profile']
    assert res['max_profile_error_static_rel'] == pytest.approx(
        rep['max_profile_error_static_rel'], rel=1e-6)
    assert res['max_profile_error_static_rel'] < 0.02     # "almost the same" (the paper)
    assert res['tip_deflection_mm'] == pytest.approx(rep['tip_deflection_mm'], rel=1e-6)


def test_experiment_2_deviation_from_the_pendulum(validation):
    res = validation.experiment('paper_exp2', fine_run=False)
    rep = REPORTED['paper_exp2']['vs_pendulum']
    for key in ('max_y', 'mean_abs_y', 'max_z', 'mean_abs_z'):
        assert res['vs_pendulum'][key] == pytest.approx(rep[key], rel=1e-6, abs=1e-9)


def test_collision_numbers(validation):
    res = validation.collision()
    rep = REPORTED['collision']
    assert res['rebound_ratio'] == pytest.approx(rep['rebound_ratio'], rel=1e-6)
    assert res['rebound_ratio'] == pytest.approx(0.8, rel=0.02)
    assert res['peak_horizontal_accel'] == pytest.approx(rep['peak_horizontal_accel'],
                                                         rel=1e-6)
