"""Safe-distance study: deterministic launches, identical on a process pool and on Dask."""
import pytest

from rescue_sim.study import dist_key, make_tasks, run_tasks, summarize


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
