"""Where the batches of a sweep run: this process, a local process pool, or a cluster.

An executor maps *batches* (lists of plain items, e.g. configuration keys ``"0,0 1,0 2,1"``)
through a *worker function* named ``"module:function"``, called as ``function(init, batch)``
on a worker and returning one result (a JSON-ready dict) per item.  ``init`` is a dict of
plain values (model name, options, scheduler, state cap, and whatever a caller adds: engine,
readings, the name of a claim ...): everything that configures a worker travels by name, so a
worker builds its model from the same registry the client uses and a new option passes
through an executor without code of its own.  Worker functions keep what they build from
``init`` (a model, an oracle) for the next batch with the same ``init``.

Two implementations:

* :class:`LocalPool`: in this process (``workers == 1``) or a forked process pool;
* :class:`verifier.modelcheck.cluster.DaskExecutor`: a Dask distributed scheduler (a running
  one by address, or a ``LocalCluster`` started for the run).

:meth:`Executor.map` yields ``(index, results)`` per batch, as batches finish
(``ordered=False``) or in submission order (``ordered=True``); closing the generator early
(a counterexample found) cancels what is left.  The caller alone writes results.
"""

from __future__ import annotations

import hashlib
import importlib
from pathlib import Path
from typing import Iterable, Iterator


def resolve(name: str):
    """``"package.module:attribute"`` -> the attribute (imported on first use)."""
    module, _, attr = name.partition(":")
    if not module or not attr:
        raise ValueError(f"worker function {name!r}: expected 'module:function'")
    obj = importlib.import_module(module)
    for part in attr.split("."):
        obj = getattr(obj, part)
    return obj


_FINGERPRINT: dict = {}


def code_fingerprint() -> str:
    """A digest of the sources that decide a verdict (``models/`` and
    ``verifier/modelcheck/`` and ``verifier/paper/``): a worker whose copy differs from the
    client's refuses to run (:func:`run_batch`), so a cluster never mixes two versions."""
    if "digest" not in _FINGERPRINT:
        root = Path(__file__).resolve().parent.parent.parent
        h = hashlib.sha256()
        for sub in ("models", "verifier/modelcheck", "verifier/paper"):
            for f in sorted((root / sub).rglob("*.py")):
                h.update(str(f.relative_to(root)).encode())
                h.update(f.read_bytes())
        _FINGERPRINT["digest"] = h.hexdigest()[:16]
    return _FINGERPRINT["digest"]


class CodeMismatch(RuntimeError):
    """A worker's sources differ from the client's."""


def run_batch(fn: str, init: dict, batch: list) -> list:
    """What a worker runs for one batch: check the code fingerprint, then ``fn(init, batch)``."""
    want = init.get("code")
    if want is not None and want != code_fingerprint():
        raise CodeMismatch(f"this worker's sources ({code_fingerprint()}) differ from the client's ({want}); "
                           f"install the same version on every machine")
    return resolve(fn)(init, batch)


def batches(items: list, size: int) -> list[list]:
    """``items`` cut into consecutive batches of ``size`` (the last one shorter)."""
    size = max(1, int(size))
    return [items[i:i + size] for i in range(0, len(items), size)]


class Executor:
    """Runs batches through a named worker function (see the module docstring)."""

    workers: int = 1
    label: str = "this process"

    def map(self, fn: str, init: dict, batch_list: Iterable[list], ordered: bool = False) -> Iterator[tuple[int, list]]:
        raise NotImplementedError

    def batch_size(self, items: int) -> int:
        """How many items one task should carry."""
        return 1

    def close(self) -> None:
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def _pool_call(args):
    i, fn, init, batch = args
    return i, run_batch(fn, init, batch)


class LocalPool(Executor):
    """``workers == 1``: batches run one after another in this process; more: a pool of
    forked processes (what ``--workers K`` has always been)."""

    def __init__(self, workers: int = 1):
        self.workers = max(1, int(workers))
        self.label = "this process" if self.workers == 1 else f"{self.workers} local processes"

    def batch_size(self, items: int) -> int:
        """One item per task in this process; with a pool, up to 8 (a task's round trip
        through the pool costs the parent, which shares the cores with the workers, about as
        much as writing its lines; at most 8 keeps the last tasks short, so that no worker
        waits long for the other at the end)."""
        return 1 if self.workers == 1 else max(1, min(8, items // (64 * self.workers)))

    def map(self, fn, init, batch_list, ordered=False):
        work = [(i, fn, init, b) for i, b in enumerate(batch_list)]
        if self.workers == 1:
            for w in work:
                yield _pool_call(w)
            return
        import multiprocessing as mp

        with mp.get_context("fork").Pool(self.workers) as pool:
            try:
                it = pool.imap(_pool_call, work, chunksize=1) if ordered else pool.imap_unordered(_pool_call, work, chunksize=1)
                for out in it:
                    yield out
            except BaseException:
                pool.terminate()
                raise

