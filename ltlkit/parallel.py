"""Run a list of pure jobs: on local worker processes, or on a Dask cluster (the
simulator's seeded runs, the planner's robots).

:func:`run_many` maps a job over its parameters and returns the results in input
order.  Each job must be a pure function of its parameters (the seed among them),
so where it runs cannot change what it returns: the local pool and a Dask cluster
give identical results for the same parameters.

- Local (default): a :class:`concurrent.futures.ProcessPoolExecutor` with the
  ``spawn`` start method, the same on every platform and safe beside threads; the job
  and its parameters must be picklable, the job a module-level function (or a
  :func:`functools.partial` of one).  ``workers=1`` runs in this process.
- ``scheduler="tcp://host:port"``: a :class:`dask.distributed.Client` connected to
  that scheduler (the ``ltlkit[distributed]`` extra, imported only then).  The workers
  must be able to import the job's module.

A progress bar (:class:`ltlkit.progress.ProgressBar`) is drawn on standard error while
the jobs run, when ``progress`` is true and standard error is a terminal.
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import Future, ProcessPoolExecutor, as_completed
from typing import Any, TextIO, TypeVar

from ltlkit.errors import LtlkitError
from ltlkit.progress import ProgressBar

__all__ = ["run_many", "default_workers", "DISTRIBUTED_HINT"]

P = TypeVar("P")
R = TypeVar("R")

DISTRIBUTED_HINT = "install the extra: pip install 'ltlkit[distributed]'"
CONNECT_TIMEOUT = 10.0  # s to reach a Dask scheduler


def default_workers(n_jobs: int) -> int:
    """Worker processes for ``n_jobs`` jobs: the usable CPUs, at most one per job."""
    try:
        cpus = len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        cpus = os.cpu_count() or 1
    return max(1, min(cpus, n_jobs))


def run_many(
    job: Callable[[P], R],
    params_list: Iterable[P],
    *,
    workers: int | None = None,
    scheduler: str | None = None,
    progress: bool = True,
    label: str = "runs",
    stream: TextIO | None = None,
) -> list[R]:
    """``[job(p) for p in params_list]``, computed in parallel, in input order.

    Parameters
    ----------
    job : a picklable function of one argument.
    params_list : the arguments, one job each (typically frozen values holding a seed).
    workers : local worker processes (default: :func:`default_workers`); 1 runs the
        jobs one after the other in this process.  Ignored with ``scheduler``.
    scheduler : address of a Dask distributed scheduler (``tcp://host:port``).
    progress : draw a progress bar on ``stream`` (default standard error) if it is a TTY.

    Raises
    ------
    LtlkitError
        ``workers`` < 1, ``scheduler`` given without the ``distributed`` extra, or a
        scheduler that cannot be reached.  An exception raised by a job propagates
        unchanged, with a note naming the job's index and parameters.
    """
    params = list(params_list)
    if workers is not None and workers < 1:
        raise LtlkitError(f"workers must be at least 1, not {workers}", key="workers")
    if not params:
        return []
    with ProgressBar(len(params), label=label, stream=stream, enabled=progress) as bar:
        if scheduler is not None:
            return _run_dask(job, params, scheduler, bar)
        n = default_workers(len(params)) if workers is None else min(workers, len(params))
        if n == 1:
            return _run_serial(job, params, bar)
        return _run_pool(job, params, n, bar)


def _annotate(exc: BaseException, index: int, params: Any) -> BaseException:
    exc.add_note(f"in job {index} of run_many, parameters {params!r}")
    return exc


def _run_serial(job: Callable[[P], R], params: Sequence[P], bar: ProgressBar) -> list[R]:
    out: list[R] = []
    for i, p in enumerate(params):
        try:
            out.append(job(p))
        except Exception as exc:
            raise _annotate(exc, i, p) from None
        bar.advance()
    return out


def _run_pool(
    job: Callable[[P], R], params: Sequence[P], workers: int, bar: ProgressBar
) -> list[R]:
    context = multiprocessing.get_context("spawn")
    results: list[Any] = [None] * len(params)
    pool = ProcessPoolExecutor(max_workers=workers, mp_context=context)
    try:
        index: dict[Future[R], int] = {pool.submit(job, p): i for i, p in enumerate(params)}
        for future in as_completed(index):
            i = index[future]
            try:
                results[i] = future.result()
            except Exception as exc:
                raise _annotate(exc, i, params[i]) from None
            bar.advance()
    except BaseException:
        pool.shutdown(wait=True, cancel_futures=True)
        raise
    pool.shutdown(wait=True)
    return results


def _run_dask(
    job: Callable[[P], R], params: Sequence[P], address: str, bar: ProgressBar
) -> list[R]:
    try:
        from dask.distributed import Client
        from dask.distributed import as_completed as dask_completed
    except ImportError as exc:
        raise LtlkitError(
            f"running on a Dask scheduler needs dask.distributed ({exc}); {DISTRIBUTED_HINT}"
        ) from None
    _check_address(address)
    try:
        client = Client(address, timeout=CONNECT_TIMEOUT, set_as_default=False)
    except (OSError, TimeoutError, ValueError) as exc:
        raise LtlkitError(f"cannot reach the Dask scheduler at {address}: {exc}") from None
    with client:
        futures = client.map(job, params, pure=False)
        index = {f.key: i for i, f in enumerate(futures)}
        for future in dask_completed(futures, loop=client.loop):
            if future.status == "error":
                i = index[future.key]
                try:
                    future.result()
                except Exception as exc:
                    raise _annotate(exc, i, params[i]) from None
            bar.advance()
        return list(client.gather(futures))


def _check_address(address: str) -> None:
    """Reject a malformed scheduler address before a client is made for it."""
    from distributed.comm import get_address_host_port, parse_address
    from distributed.comm.registry import get_backend

    try:
        scheme, _ = parse_address(address)
        get_backend(scheme)
        if scheme in ("tcp", "tls"):
            get_address_host_port(address)
    except ValueError as exc:
        raise LtlkitError(
            f"bad Dask scheduler address '{address}' (expected tcp://host:port): {exc}"
        ) from None
