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

"""Safe-distance study: deterministic launches, identical on a process pool and on Dask."""
import pytest

from rescue_sim.apps.study import dist_key, make_tasks, run_tasks, summarize


def _tasks():
    # Two distances either side of touching in sea state 5, short launches.
    return make_tasks([5], [0.5, 3.0], [1, 2], 14.0)


@pytest.mark.slow
def test_pool_and_dask_give_identical_results():
    distributed = pytest.importorskip('distributed')
    tasks = _tasks()
    pool = run_tasks(tasks, workers=2)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  host='127.0.0.1', dashboard_address=None) as cluster:
        dask = run_tasks(tasks, dask=cluster.scheduler_address)
    assert pool == dask
    assert run_tasks(tasks, dask='local', workers=2) == pool    # --dask local --workers 2
    summary = summarize(pool, [0.5, 3.0])[0]
    assert summary['runs'] == 4
    # Close to the side the boat touches in sea state 5; far out it never does.
    assert summary['contact_probability'][dist_key(0.5)] > 0
    assert summary['contact_probability'][dist_key(3.0)] == 0
    assert summary['safe_distance_boat_widths'] == 3.0


def test_bad_sweep_input_is_refused_before_any_work():
    from rescue_sim.model import ScenarioError
    with pytest.raises(ScenarioError, match='sea.sea_state'):
        make_tasks([12], [1.0], [1], 10.0)
    with pytest.raises(ScenarioError, match='initial.distance_boat_widths'):
        make_tasks([4], [-1.0], [1], 10.0)


def test_dist_keys():
    assert [dist_key(d) for d in (1.0, 1.25, 2.5, 3.0)] == ['1.0', '1.25', '2.5', '3.0']


@pytest.mark.parametrize('k, n', [(0, 20), (10, 20), (20, 20), (3, 100), (1, 7)])
def test_wilson_interval_matches_scipy(k, n):
    from scipy.stats import binomtest

    from rescue_sim.apps.study import wilson_interval
    ref = binomtest(k, n).proportion_ci(confidence_level=0.95, method='wilson')
    lo, hi = wilson_interval(k, n)
    assert lo == pytest.approx(ref.low, abs=1e-12) and hi == pytest.approx(ref.high, abs=1e-12)


def test_safe_distance_rule_and_its_interval():
    from rescue_sim.apps.study import safe_distance, straddling
    # 0/20 has an upper bound of 0.161: never below 5 %; 0/100 has 0.037.
    counts = {1.0: (12, 20), 1.5: (2, 100), 2.0: (0, 100), 2.5: (0, 100), 3.0: (0, 20)}
    rule = safe_distance(counts, 0.05)
    assert rule['safe'] is None                     # 3.0 with 20 seeds cannot be shown safe
    assert rule['interval'] == [1.5, None]
    counts[3.0] = (0, 100)
    rule = safe_distance(counts, 0.05)
    assert rule['safe'] == 2.0 and rule['interval'] == [1.5, 2.0]
    assert straddling(counts, 0.05) == [1.5]        # 2/100: [0.006, 0.070]


def test_adaptive_study_adds_seeds_only_where_undecided_and_resumes(tmp_path):
    from rescue_sim.apps.study import RunStream, run_study
    base = make_tasks([5], [0.5], [1], 14.0)[0].base
    path = tmp_path / 'runs.jsonl'
    stream = RunStream(path, base, resume=False)
    full = run_study([5], [0.5, 3.0], [1], 14.0, base, adaptive=True, batch=1,
                     max_seeds=3, workers=1, stream=stream)
    stream.close()
    seeds = {d: sorted(r['seed'] for r in full if r['distance'] == d) for d in (0.5, 3.0)}
    # far out no run touches, and 0/n straddles 5 % until max_seeds
    assert seeds[3.0] == [1, 2, 3]
    assert path.read_text().count('\n') == 1 + len(full)
    # an interrupted study: drop the last two runs from the file; a resume runs only those
    lines = path.read_text().splitlines()
    path.write_text('\n'.join(lines[:-2]) + '\n')
    stream = RunStream(path, base, resume=True)
    assert len(stream.done) == len(full) - 2
    resumed = run_study([5], [0.5, 3.0], [1], 14.0, base, adaptive=True, batch=1,
                        max_seeds=3, workers=1, stream=stream)
    stream.close()
    assert resumed == full
    assert path.read_text().count('\n') == 1 + len(full)
    with pytest.raises(ValueError, match='another base scenario'):
        RunStream(path, {**base, 'seed': 99}, resume=True)


def test_sensitivity_inputs_change_only_their_key(tmp_path):
    from rescue_sim.model import scenario_from_dict
    from rescue_sim.apps.study import point_safe_distance, SENSITIVITY_INPUTS, with_input
    base = make_tasks([4], [1.0], [1], 10.0)[0].base
    ref = scenario_from_dict(base)
    for name, (path, lo, hi, _) in SENSITIVITY_INPUTS.items():
        for value in (lo, hi):
            sc = scenario_from_dict(with_input(base, path, value))
            if path == 'boom.root.x':
                root = sc.boom_root()
                assert root[0] == value and root[1:] == ref.boom_root()[1:]
            else:
                block, key = path.split('.')
                assert getattr(getattr(sc, block), key) == pytest.approx(value), name
    assert base == make_tasks([4], [1.0], [1], 10.0)[0].base       # the base is not touched
    counts = {1.0: (5, 40), 1.5: (2, 40), 2.0: (3, 40), 2.5: (1, 40), 3.0: (0, 40)}
    assert point_safe_distance(counts, 0.05) == 2.5                  # 3/40 = 7.5 % at 2.0
    assert point_safe_distance({1.0: (1, 10)}, 0.05) is None


def test_envelope_refuses_bad_seas_and_its_figures_draw(tmp_path):
    from rescue_sim.model import ScenarioError
    from rescue_sim.apps.plots import envelope_figure, tornado_figure
    from rescue_sim.apps.study import envelope
    with pytest.raises(ScenarioError, match='sea.height'):
        envelope([-1.0], [8.0], 2.0, [1], 10.0)
    with pytest.raises(ScenarioError, match='sea.period'):
        envelope([2.0], [float('nan')], 2.0, [1], 10.0)
    grid = {'distance': 2.0, 'seeds': 4, 'heights': [1.0, 2.0], 'periods': [8.0, 10.0],
            'grid': [[{'contact_probability': 0.0, 'ci': [0.0, 0.6], 'runs': 4}] * 2,
                     [{'contact_probability': 0.5, 'ci': [0.15, 0.85], 'runs': 4}] * 2]}
    assert envelope_figure(grid, tmp_path / 'e.png').stat().st_size > 10_000
    cases = [{'input': 'baseline', 'level': None, 'sea_state': 4, 'safe_distance': 2.0}]
    cases += [{'input': 'ship GM', 'level': lv, 'sea_state': 4, 'safe_distance': d}
              for lv, d in (('low', 1.5), ('high', None))]
    res = {'cases': cases, 'distances': [1.0, 3.0], 'seeds': 4, 'target': 0.05}
    assert tornado_figure(res, tmp_path / 't.png').stat().st_size > 10_000


def test_scenario_error_survives_a_process_pool():
    import pickle

    from rescue_sim.model import ScenarioError
    err = pickle.loads(pickle.dumps(ScenarioError('boom.length', 3.0, 'too short')))
    assert isinstance(err, ScenarioError) and str(err) == 'boom.length: too short (got 3.0)'


def _dies_on_the_third(task):
    import os
    import time
    if task.seed == 3:
        time.sleep(0.5)                # the first two are in by then
        os._exit(1)                    # as a kill or the out-of-memory killer would end it
    return {'seed': task.seed}


def test_a_dead_worker_is_named_after_the_runs_before_it(monkeypatch):
    import rescue_sim.apps.study as study
    monkeypatch.setattr(study, 'launch_outcome', _dies_on_the_third)
    got = []
    with pytest.raises(study.WorkerDied) as err:
        run_tasks(make_tasks([4], [2.0], [1, 2, 3, 4], 1.0), workers=2, on_result=got.append)
    assert got == [{'seed': 1}, {'seed': 2}]
    assert (err.value.finished, err.value.total) == (2, 4)
    assert 'died (killed, or out of memory) after 2 of 4 runs' in str(err.value)
