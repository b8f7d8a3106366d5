"""Many robots with their own tasks: the same plans in this process, on local worker
processes and on a Dask cluster (docs/planning.md, "Many robots")."""

from __future__ import annotations

import pytest

from ltlkit.planning.mission import plan
from ltlkit.spec import parse_mission

ROBOTS = 8  # PARALLEL_FROM: from this many on, plan() uses a pool by default


def _mission() -> str:
    text = (
        'name = "many"\n[workspace.grid]\nrows = 6\ncolumns = 7\n'
        "[workspace.grid.atoms]\n"
        "a = [[0, 6], [5, 0]]\nb = [[5, 6]]\nc = [[2, 3], [3, 3]]\n"
    )
    tasks = ["GF a & GF b", "F(a & F b) & G !c", "GF b & G !c", "F c & GF a"]
    for i in range(ROBOTS):
        text += (
            f'[[robots]]\nname = "R{i}"\nstart = "r{i % 6}c{i % 7}"\n'
            f'task = "{tasks[i % len(tasks)]}"\nspeed = {0.5 + i / 10}\n'
        )
    return text


def test_plans_are_the_same_in_a_pool_as_in_this_process() -> None:
    mission = parse_mission(_mission(), file="many.toml")
    here = plan(mission, workers=1)
    pooled = plan(mission, workers=2)
    assert here.ok and here == pooled
    assert [p.robot for p in pooled.robots.values()] == [f"R{i}" for i in range(ROBOTS)]


def test_plans_are_the_same_on_a_dask_cluster() -> None:
    distributed = pytest.importorskip("distributed")
    mission = parse_mission(_mission(), file="many.toml")
    with distributed.LocalCluster(
        n_workers=1, threads_per_worker=1, processes=False, dashboard_address=None
    ) as cluster:
        remote = plan(mission, scheduler=cluster.scheduler_address)
    assert remote == plan(mission, workers=1)
