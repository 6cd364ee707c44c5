"""Run independent chunks of work in order: in this process, on a local dask cluster, or on an
existing dask cluster (:mod:`dask.distributed`).

One rule makes results independent of the engine: the caller splits the work into chunks that
depend on the problem only (never on the number of workers), and each chunk's result depends on
that chunk only.  The engine then changes how long it takes, not one bit of the result.

Engines
-------
* ``workers=1`` and no scheduler (default): the chunks run one after the other in this process.
* ``workers=N > 1``: a :class:`distributed.LocalCluster` of ``N`` single-threaded worker
  processes on 127.0.0.1 is started for the call and closed after it (no set-up).
* ``scheduler="tcp://HOST:PORT"`` (or the environment variable ``DASK_SCHEDULER_ADDRESS``):
  the chunks go to an existing cluster (``dask scheduler`` and ``dask worker`` on any number of
  machines, each with ``trackmodel`` installed); ``workers`` is then ignored.

The parallelism is processes only (the workers, or make's jobs): a chunk runs in one thread.
"""
from __future__ import annotations

import logging
import os
import sys
from typing import Callable, Sequence

from tqdm import tqdm

from ._tools import check_int, field_error

__all__ = ["run_chunks", "scheduler_address"]


HTTP_ADDRESS = "127.0.0.1:0"
"""Where a LocalCluster's scheduler serves HTTP (its health and metrics routes, and the
dashboard when bokeh is installed): the loopback interface on a port the system picks.  With
``dashboard_address=None`` the dashboard is off but the HTTP server still takes port 8787, and
warns ("Port 8787 is already in use") when another cluster holds it."""


def scheduler_address(scheduler: str | None = None) -> str | None:
    """The scheduler to use: ``scheduler`` if given, else ``$DASK_SCHEDULER_ADDRESS`` or None.

    Parameters
    ----------
    scheduler : str, optional
        Address ``tcp://HOST:PORT`` of a dask scheduler.

    Returns
    -------
    str or None
        The address, or None for no scheduler.
    """
    if scheduler:
        return scheduler
    return os.environ.get("DASK_SCHEDULER_ADDRESS") or None


def run_chunks(func: Callable, chunks: Sequence, *, workers: int = 1,
               scheduler: str | None = None, progress: bool = False, desc: str | None = None,
               unit: str = "chunk") -> list:
    """``[func(c) for c in chunks]``, on the engine chosen by ``workers`` and ``scheduler``.

    Parameters
    ----------
    func : callable
        A module-level (picklable) pure function of one chunk.
    chunks : sequence
        Picklable chunks.
    workers : int
        Local worker processes (1: this process; > 1: a LocalCluster for the call).
    scheduler : str, optional
        Address of an existing dask scheduler (default ``$DASK_SCHEDULER_ADDRESS``).
    progress : bool
        Show a tqdm bar on stderr (chunks done).
    desc : str, optional
        Label of the progress bar.
    unit : str
        Unit shown by the progress bar (default ``'chunk'``).

    Returns
    -------
    list
        The results in the order of ``chunks``.
    """
    if not isinstance(workers, int):   # a numpy integer was refused before: still is
        raise field_error("workers", workers, "an integer >= 1")
    check_int(workers, "workers", lo=1, integral_float=False)
    chunks = list(chunks)
    bar = None
    if progress:
        bar = tqdm(total=len(chunks), desc=desc, unit=unit, file=sys.stderr, mininterval=0.5)
    try:
        address = scheduler_address(scheduler)
        if address is None and (workers == 1 or len(chunks) <= 1):
            out = []
            for c in chunks:
                out.append(func(c))
                if bar is not None:
                    bar.update(1)
            return out
        # local imports, measured: dask.distributed costs 0.5-3.5 s (python -X importtime, on
        # the shared 2-core machine), which the in-process engine (the default) never needs
        from distributed import Client, LocalCluster, as_completed

        if address is not None:
            with Client(address, set_as_default=False) as client:
                return _gather(client, func, chunks, bar, as_completed)
        import dask

        # The nanny starts workers with MALLOC_TRIM_THRESHOLD_=65536, which also freezes glibc's
        # mmap threshold at 128 KiB: every block array of the solver is then a fresh mmap and
        # page-faults in (measured: 40x the page faults, about 1.6x the CPU time of a chunk).
        # Keep arrays up to 32 MiB on the heap instead.  The workers' statistical profiler
        # (100 stack samples a second) is of no use here either.
        env = dict(dask.config.get("distributed.nanny.pre-spawn-environ", {}))
        env.update(MALLOC_TRIM_THRESHOLD_=1 << 30, MALLOC_MMAP_THRESHOLD_=1 << 25,
                   OMP_NUM_THREADS=1, MKL_NUM_THREADS=1, OPENBLAS_NUM_THREADS=1)
        with dask.config.set({"distributed.worker.profile.enabled": False,
                              "distributed.nanny.pre-spawn-environ": env}), \
                LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                             host="127.0.0.1", dashboard_address=HTTP_ADDRESS,
                             silence_logs=logging.ERROR) as cluster, \
                Client(cluster, set_as_default=False) as client:
            return _gather(client, func, chunks, bar, as_completed)
    finally:
        if bar is not None:
            bar.close()


def _gather(client, func, chunks, bar, as_completed) -> list:
    futures = client.map(func, chunks, pure=False)
    index = {f.key: i for i, f in enumerate(futures)}
    out = [None] * len(chunks)
    for fut in as_completed(futures, loop=client.loop):
        out[index[fut.key]] = fut.result()
        if bar is not None:
            bar.update(1)
    return out
