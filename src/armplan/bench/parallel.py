"""Benchmark jobs run serially, in worker processes, or on a dask.distributed cluster.

A job is ``fn(item, **kwargs)`` returning a picklable result, which ``keep`` receives in the
calling process as each job finishes (in completion order; the caller restores its own order).
Worker processes are spawned, not forked: the parent's OMPL, Pinocchio and OpenMP state does not
survive a fork reliably. Ctrl-C keeps what finished and cancels the rest; any other error
cancels the rest and is raised.
"""

from __future__ import annotations

import multiprocessing
from collections.abc import Callable, Mapping, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from typing import Any

from ..errors import InvalidArgumentError, MissingDependencyError
from .report import Progress, run_interruptible

__all__ = ["run_jobs"]


def run_jobs(
    fn: Callable[..., Any],
    items: Sequence[Any],
    keep: Callable[[Any], None],
    *,
    label: str,
    progress: bool = False,
    workers: int = 1,
    dask: str | None = None,
    kwargs: Mapping[str, Any] | None = None,
    worker_kwargs: Mapping[str, Any] | None = None,
) -> bool:
    """Every ``fn(item, **kwargs)``: here (``workers`` 1), in ``workers`` spawned processes, or
    on the dask scheduler at ``dask``; ``worker_kwargs`` are added away from this process.
    True when Ctrl-C stopped it."""
    args = dict(kwargs or {})
    if dask is not None:
        return _on_dask(fn, items, keep, label, progress, dask, {**args, **(worker_kwargs or {})})
    if workers > 1:
        return _in_processes(
            fn, items, keep, label, progress, workers, {**args, **(worker_kwargs or {})}
        )
    return run_interruptible(items, lambda item: keep(fn(item, **args)), label, progress)


def _in_processes(
    fn: Callable[..., Any],
    items: Sequence[Any],
    keep: Callable[[Any], None],
    label: str,
    progress: bool,
    workers: int,
    args: Mapping[str, Any],
) -> bool:
    bar = Progress(len(items), f"{label} ({workers} workers)", progress)
    pool = ProcessPoolExecutor(max_workers=workers, mp_context=multiprocessing.get_context("spawn"))
    try:
        futures = [pool.submit(fn, item, **args) for item in items]
        for count, future in enumerate(as_completed(futures), 1):
            keep(future.result())
            bar.update(count)
    except KeyboardInterrupt:
        pool.shutdown(wait=False, cancel_futures=True)
        return True
    except BaseException:
        pool.shutdown(wait=False, cancel_futures=True)
        raise
    pool.shutdown()
    return False


def _on_dask(
    fn: Callable[..., Any],
    items: Sequence[Any],
    keep: Callable[[Any], None],
    label: str,
    progress: bool,
    address: str,
    args: Mapping[str, Any],
) -> bool:
    try:
        from distributed import Client
        from distributed import as_completed as dask_completed
    except ImportError:
        raise MissingDependencyError(
            "running on a dask scheduler needs dask.distributed: pip install 'armplan[distributed]'"
        ) from None
    try:
        client = Client(address, timeout=10)
    except (OSError, ValueError) as exc:  # refused or timed out; not an address at all
        raise InvalidArgumentError(
            f"cannot reach the dask scheduler at {address!r}: {exc}"
        ) from None
    bar = Progress(len(items), f"{label} (dask {address})", progress)
    futures = client.map(fn, items, pure=False, **args)
    try:
        for count, future in enumerate(dask_completed(futures), 1):
            keep(future.result())
            bar.update(count)
    except KeyboardInterrupt:
        client.cancel(futures)
        return True
    except BaseException:
        client.cancel(futures)
        raise
    finally:
        client.close()
    return False
