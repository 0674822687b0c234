"""The executor of ``--cluster``: batches on a Dask distributed cluster.

``--cluster ADDRESS`` connects to a running scheduler (``dask scheduler`` on one machine,
``dask worker ADDRESS`` on the others, each with this project installed); ``--cluster
local`` starts a ``LocalCluster`` of ``--workers`` single-threaded worker processes on this
machine for the run.  A task is :func:`verifier.modelcheck.executors.run_batch` of one batch:
the worker function and its ``init`` travel as names and plain values, the worker builds the
model from the registry, and refuses to run when its sources differ from the client's
(:func:`verifier.modelcheck.executors.code_fingerprint`).

Faults: when a worker dies, the scheduler runs its tasks again on another worker (Dask's own
bookkeeping; a task that kills :data:`ALLOWED_FAILURES` workers is given up, and the run
stops with an error); the results come back to the client, which alone writes them, once
per item.  At most a few tasks per worker thread are in flight (:data:`IN_FLIGHT`), so the
scheduler never holds a whole box and an interrupted client loses at most those.

Batch size (:meth:`DaskExecutor.batch_size`): a task costs about :data:`TASK_OVERHEAD`
seconds of scheduling and transfer (measured, ``benchmarks/bench_cluster.py``); a batch of
:data:`BATCH` configurations keeps that under 1% for a configuration of the nine-robot 4x4
sweep, while a box is still cut into many more batches than workers (load balance).
"""

from __future__ import annotations

import logging
import uuid

from .executors import Executor, LocalPool, run_batch

TASK_OVERHEAD = 0.01
"""Seconds of wall time per task on a 2-process LocalCluster of this (loaded, 2-core) machine:
400 empty tasks took 3.8 s (``benchmarks/bench_cluster.py``, results/checker/cluster.md).
Against 16 configurations of about 0.1 s each, 0.6%."""

BATCH = 16
"""Configurations per task (at most; fewer when a box has few configurations per worker)."""

IN_FLIGHT = 4
"""Tasks submitted ahead per worker thread."""

ALLOWED_FAILURES = 3
"""Workers a task may take down with it before the run gives up (Dask's
``distributed.scheduler.allowed-failures``)."""


class ClusterError(RuntimeError):
    """No cluster to run on: ``distributed`` missing, scheduler unreachable, no workers."""


class DaskExecutor(Executor):
    """Batches on a Dask cluster: ``address`` of a running scheduler (``tcp://host:8786``)
    or ``"local"`` (a LocalCluster of ``workers`` processes, one thread each)."""

    def __init__(self, address: str, workers: int = 1, connect_timeout: float = 10.0, wait_workers: float = 60.0):
        try:
            import dask
            from distributed import Client, LocalCluster
        except ImportError:
            raise ClusterError("--cluster needs the 'distributed' package: pip install -e '.[cluster]'") from None
        dask.config.set({"distributed.scheduler.allowed-failures": ALLOWED_FAILURES})
        self._cluster = None
        self.address = address
        try:
            if address == "local":
                self._cluster = LocalCluster(n_workers=max(1, int(workers)), threads_per_worker=1, processes=True,
                                             dashboard_address=None, silence_logs=logging.ERROR)
                self.client = Client(self._cluster)
            else:
                self.client = Client(address, timeout=connect_timeout)
        except (OSError, TimeoutError) as exc:
            self.close()
            raise ClusterError(f"cannot reach the Dask scheduler at {address}: {exc}") from None
        try:
            self.client.wait_for_workers(1, timeout=wait_workers)
        except TimeoutError:
            self.close()
            raise ClusterError(f"the Dask scheduler at {address} has no worker after {wait_workers:g} s") from None
        self.workers = self.threads()
        self.label = (f"LocalCluster of {self.workers} processes" if self._cluster is not None
                      else f"Dask cluster {address} ({self.workers} worker threads)")

    def threads(self) -> int:
        """Worker threads the scheduler has now."""
        return max(1, sum(self.client.nthreads().values()))

    def worker_pids(self) -> dict:
        """Worker address -> process id (for the fault tests)."""
        import os

        return self.client.run(os.getpid)

    def batch_size(self, items: int) -> int:
        return max(1, min(BATCH, items // (8 * self.workers)))

    def map(self, fn, init, batch_list, ordered=False):
        from concurrent.futures import CancelledError

        from distributed import KilledWorker, as_completed

        batch_list = list(batch_list)
        tag = uuid.uuid4().hex[:8]
        index: dict = {}
        done = as_completed()
        submitted = 0

        def submit_more():
            nonlocal submitted
            limit = IN_FLIGHT * self.workers
            while submitted < len(batch_list) and len(index) < limit:
                i = submitted
                f = self.client.submit(run_batch, fn, init, batch_list[i], key=f"batch-{tag}-{i}", pure=False)
                index[f.key] = (i, f)
                done.add(f)
                submitted += 1

        held: dict = {}
        next_out = 0
        finished = 0
        try:
            submit_more()
            for f in done:
                i, _ = index.pop(f.key)
                try:
                    res = f.result()  # a task's own exception is raised here, as it would be locally
                except KilledWorker:
                    raise ClusterError(f"a task of {len(batch_list[i])} items took down {ALLOWED_FAILURES} workers; "
                                       f"what came back before is kept") from None
                except (CancelledError, OSError) as exc:
                    raise ClusterError(f"lost the Dask scheduler at {self.address}: {type(exc).__name__}; "
                                       f"what came back before is kept") from None
                f.release()
                finished += 1
                if finished % 64 == 0:
                    self.workers = self.threads()  # workers may join or leave during a run
                submit_more()
                if not ordered:
                    yield i, res
                    continue
                held[i] = res
                while next_out in held:
                    yield next_out, held.pop(next_out)
                    next_out += 1
        finally:
            left = [f for _, f in index.values()]
            if left:
                self.client.cancel(left)

    def close(self) -> None:
        client = getattr(self, "client", None)
        if client is not None:
            try:
                client.close()
            except Exception:  # closing a client whose scheduler is gone
                pass
        if self._cluster is not None:
            try:
                self._cluster.close()
            except Exception:
                pass
            self._cluster = None


def make_executor(workers: int = 1, cluster: str | None = None) -> Executor:
    """The executor of ``--workers K`` (a local pool) and ``--cluster ADDRESS|local``."""
    if not cluster:
        return LocalPool(workers)
    return DaskExecutor(cluster, workers)
