"""ltlkit.parallel.run_many and ltlkit.progress.ProgressBar, with a small stand-in job."""

from __future__ import annotations

import functools
import io
import random

import pytest

from ltlkit.errors import LtlkitError
from ltlkit.parallel import default_workers, run_many
from ltlkit.progress import ProgressBar, format_duration


def seeded_job(seed: int) -> tuple[int, float]:
    """A stand-in for a simulation: a pure function of its seed."""
    rng = random.Random(seed)
    return seed, sum(rng.random() for _ in range(1000))


def scaled_job(scale: float, seed: int) -> float:
    return scale * random.Random(seed).random()


def failing_job(seed: int) -> int:
    if seed == 3:
        raise ValueError("seed 3 fails")
    return seed


class FakeTTY(io.StringIO):
    def isatty(self) -> bool:
        return True


SEEDS = list(range(7))
EXPECTED = [seeded_job(s) for s in SEEDS]


def test_serial_run_is_the_list_comprehension() -> None:
    assert run_many(seeded_job, SEEDS, workers=1, progress=False) == EXPECTED


def test_process_pool_keeps_input_order_and_values() -> None:
    assert run_many(seeded_job, SEEDS, workers=2, progress=False) == EXPECTED


def test_partial_jobs_run_on_the_pool() -> None:
    job = functools.partial(scaled_job, 2.0)
    assert run_many(job, [1, 2, 3], workers=2, progress=False) == [job(1), job(2), job(3)]


def test_empty_parameters_give_no_results() -> None:
    assert run_many(seeded_job, [], progress=False) == []


def test_bad_worker_count_is_an_error() -> None:
    with pytest.raises(LtlkitError, match="workers"):
        run_many(seeded_job, SEEDS, workers=0)


@pytest.mark.parametrize("workers", [1, 2])
def test_job_error_propagates_with_a_note(workers: int) -> None:
    with pytest.raises(ValueError, match="seed 3 fails") as info:
        run_many(failing_job, range(6), workers=workers, progress=False)
    assert any("job 3" in note for note in getattr(info.value, "__notes__", []))


def test_default_workers_is_at_most_the_jobs() -> None:
    assert default_workers(1) == 1
    assert 1 <= default_workers(1000) <= 1000


def test_progress_bar_draws_on_a_tty_only() -> None:
    tty, pipe = FakeTTY(), io.StringIO()
    run_many(seeded_job, SEEDS, workers=1, stream=tty, label="sim")
    run_many(seeded_job, SEEDS, workers=1, stream=pipe)
    assert "sim |" in tty.getvalue() and "7/7 100%" in tty.getvalue()
    assert tty.getvalue().endswith("\n")
    assert pipe.getvalue() == ""


def test_progress_off_draws_nothing_even_on_a_tty() -> None:
    tty = FakeTTY()
    run_many(seeded_job, SEEDS, workers=1, stream=tty, progress=False)
    assert tty.getvalue() == ""


def test_progress_bar_line_counts_and_estimates() -> None:
    now = [0.0]
    bar = ProgressBar(4, stream=FakeTTY(), width=8, clock=lambda: now[0])
    now[0] = 10.0
    bar.advance()
    assert bar.line() == "|##......| 1/4  25% 0:10, ~0:30 left"
    bar.advance(10)
    assert bar.done == 4 and "~" not in bar.line()


def test_progress_bar_with_a_delay_draws_nothing_for_quick_work() -> None:
    """With ``delay``, work done sooner leaves no trace; later work draws (no estimate
    when ``estimate=False``) and is erased at the end."""
    now = [0.0]
    quick, slow = FakeTTY(), FakeTTY()
    with ProgressBar(100, stream=quick, delay=1.0, erase=True, clock=lambda: now[0]) as bar:
        now[0] = 0.5
        bar.advance()
    assert quick.getvalue() == ""
    now[0] = 0.0
    with ProgressBar(100, stream=slow, delay=1.0, erase=True, estimate=False,
                     clock=lambda: now[0]) as bar:
        now[0] = 2.0
        bar.advance(3)
        assert "3/100" in slow.getvalue() and "left" not in slow.getvalue()
    assert slow.getvalue().endswith("\r\x1b[K")


def test_format_duration() -> None:
    assert format_duration(0) == "0:00"
    assert format_duration(61.4) == "1:01"
    assert format_duration(3725) == "1:02:05"


@pytest.mark.parametrize("address", ["bogus://127.0.0.1:8786", "tcp://127.0.0.1:port"])
def test_malformed_scheduler_address_is_a_clear_error(address: str) -> None:
    pytest.importorskip("dask.distributed")
    with pytest.raises(LtlkitError, match="bad Dask scheduler address"):
        run_many(seeded_job, SEEDS, scheduler=address, progress=False)


def test_missing_distributed_extra_is_a_clear_error(monkeypatch: pytest.MonkeyPatch) -> None:
    import sys

    monkeypatch.setitem(sys.modules, "dask.distributed", None)
    with pytest.raises(LtlkitError, match=r"ltlkit\[distributed\]"):
        run_many(seeded_job, SEEDS, scheduler="tcp://127.0.0.1:8786", progress=False)


def test_dask_cluster_gives_the_local_results() -> None:
    distributed = pytest.importorskip("dask.distributed")
    local = run_many(seeded_job, SEEDS, workers=2, progress=False)
    with distributed.LocalCluster(
        n_workers=1, threads_per_worker=2, processes=False, dashboard_address=None
    ) as cluster:
        remote = run_many(seeded_job, SEEDS, scheduler=cluster.scheduler_address, progress=False)
    assert remote == local == EXPECTED


def test_dask_job_error_propagates_with_a_note() -> None:
    distributed = pytest.importorskip("dask.distributed")
    with distributed.LocalCluster(
        n_workers=1, threads_per_worker=1, processes=False, dashboard_address=None
    ) as cluster:
        with pytest.raises(ValueError, match="seed 3 fails") as info:
            run_many(failing_job, range(6), scheduler=cluster.scheduler_address, progress=False)
    assert any("job 3" in note for note in getattr(info.value, "__notes__", []))
