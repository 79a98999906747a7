"""Campaign execution backends with clean interruption: Dask, a process pool, or serial.

Every backend streams outcomes to a callback as tasks finish (so the caller can persist each
one at once) and leaves no process behind:

* ``processes``: a :class:`concurrent.futures.ProcessPoolExecutor` whose workers ignore SIGINT
  (the client decides), die with their parent (Linux ``PR_SET_PDEATHSIG`` plus a portable
  watchdog thread polling the parent pid, so even a SIGKILLed client leaves no orphan), and are
  terminated on any exception or interrupt in the client;
* ``dask``: an existing scheduler (``scheduler`` address) or a ``LocalCluster`` owned by the
  call; pending futures are cancelled and the cluster closed on interrupt (its worker processes
  watch their nanny and exit when it goes);
* ``serial``: in-process loop.

``auto`` resolves to ``dask`` when ``dask.distributed`` is importable (the ``campaign`` extra),
else ``processes``; :func:`resolve_backend` says which and why. SIGTERM is turned into
:class:`Interrupted` (a KeyboardInterrupt) while a campaign runs, so ``kill`` cleans up like
Ctrl-C.
"""

from __future__ import annotations

import contextlib
import logging
import os
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from typing import Any

log = logging.getLogger(__name__)

BACKENDS = ("auto", "dask", "processes", "serial")
DASK_HINT = "pip install 'uvswarm[campaign]'"

OnResult = Callable[[int, Any], None]


class Interrupted(KeyboardInterrupt):
    """The campaign was stopped by a signal (``signum``)."""

    def __init__(self, signum: int) -> None:
        super().__init__(f"interrupted by signal {signum}")
        self.signum = signum


def have_dask() -> bool:
    """True when ``dask.distributed`` can be imported."""
    try:
        import dask.distributed  # noqa: F401
    except ImportError:
        return False
    return True


def resolve_backend(backend: str, scheduler: str | None = None) -> tuple[str, str]:
    """(backend that will run, why). Raises ValueError for an unknown or unavailable one."""
    if backend not in BACKENDS:
        raise ValueError(f"backend must be one of {', '.join(BACKENDS)} (got {backend!r})")
    if scheduler and backend not in ("auto", "dask"):
        raise ValueError(f"scheduler {scheduler!r} needs backend 'dask' or 'auto' "
                         f"(got {backend!r})")
    if backend == "auto":
        if have_dask():
            return "dask", "auto: dask.distributed is installed"
        if scheduler:
            raise ValueError(f"scheduler {scheduler!r} given but dask.distributed is not "
                             f"installed: {DASK_HINT}")
        return "processes", f"auto: dask.distributed is not installed ({DASK_HINT})"
    if backend == "dask" and not have_dask():
        raise ValueError(f"backend 'dask' needs dask.distributed: {DASK_HINT}")
    return backend, "requested"


@contextlib.contextmanager
def sigterm_as_interrupt() -> Iterator[None]:
    """Within the block SIGTERM (and SIGINT) raise :class:`Interrupted` in the main thread."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def handler(signum: int, _frame: Any) -> None:
        raise Interrupted(signum)

    old = {s: signal.signal(s, handler) for s in (signal.SIGTERM, signal.SIGINT)}
    try:
        yield
    finally:
        for s, h in old.items():
            signal.signal(s, h)


def _die_with_parent(parent_pid: int) -> None:
    """Pool worker initializer: ignore SIGINT (the client decides), default SIGTERM (a forked
    worker would otherwise inherit the client's raising handler and survive terminate()), and
    exit when the parent process is gone."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    if sys.platform.startswith("linux"):
        try:
            import ctypes

            libc = ctypes.CDLL(None, use_errno=True)
            PR_SET_PDEATHSIG = 1
            libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
        except (OSError, AttributeError):  # pragma: no cover - exotic libc
            pass

    def watch() -> None:
        while True:
            if os.getppid() != parent_pid:
                os._exit(1)
            time.sleep(0.5)

    threading.Thread(target=watch, name="uvswarm-parent-watch", daemon=True).start()
    if os.getppid() != parent_pid:  # parent died before the watchdog started
        os._exit(1)


def _reap_pool(pool: ProcessPoolExecutor) -> None:
    """Cancels pending work and terminates every worker process of ``pool`` now."""
    procs = list((getattr(pool, "_processes", None) or {}).values())
    pool.shutdown(wait=False, cancel_futures=True)
    terminate = getattr(pool, "terminate_workers", None)  # Python >= 3.14
    if terminate is not None:
        with contextlib.suppress(Exception):
            terminate()
    for p in procs:
        with contextlib.suppress(Exception):
            p.terminate()
    for p in procs:
        p.join(timeout=5.0)
        if p.is_alive():
            p.kill()
            p.join(timeout=5.0)


def _run_serial(tasks: Sequence[Any], fn: Callable[[Any], Any], on_result: OnResult) -> None:
    for k, t in enumerate(tasks):
        on_result(k, fn(t))


def _run_pool(tasks: Sequence[Any], fn: Callable[[Any], Any], n_workers: int,
              on_result: OnResult) -> None:
    pool = ProcessPoolExecutor(max_workers=n_workers, initializer=_die_with_parent,
                               initargs=(os.getpid(),))
    try:
        futs = {pool.submit(fn, t): k for k, t in enumerate(tasks)}
        for f in as_completed(futs):
            on_result(futs[f], f.result())
    except BaseException:
        _reap_pool(pool)
        raise
    pool.shutdown(wait=True)


@contextlib.contextmanager
def _quiet_dask_logs() -> Iterator[None]:
    """Dask's loggers default to INFO and would print through the CLI's root handler."""
    lg = logging.getLogger("distributed")
    level = lg.level
    lg.setLevel(logging.WARNING)
    try:
        yield
    finally:
        lg.setLevel(level)


def _run_dask(tasks: Sequence[Any], fn: Callable[[Any], Any], scheduler: str | None,
              n_workers: int, on_result: OnResult) -> None:
    from dask.distributed import Client, LocalCluster
    from dask.distributed import as_completed as dask_completed

    with _quiet_dask_logs():
        cluster = None
        if scheduler:
            client = Client(scheduler)
        else:
            cluster = LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True,
                                   dashboard_address=":0")  # any free port: never collide
            client = Client(cluster)
        futures: list[Any] = []
        try:
            futures = client.map(fn, list(tasks), pure=False)
            index = {f.key: k for k, f in enumerate(futures)}
            for fut, out in dask_completed(futures, with_results=True):
                on_result(index[fut.key], out)
        finally:
            with contextlib.suppress(Exception):
                if futures:
                    client.cancel(futures)
            client.close()
            if cluster is not None:
                cluster.close()


def execute(tasks: Sequence[Any], fn: Callable[[Any], Any], on_result: OnResult,
            backend: str, scheduler: str | None = None, n_workers: int = 1) -> None:
    """Runs ``fn(task)`` for every task on the (resolved) backend and calls
    ``on_result(index, output)`` in the client as each finishes. ``fn`` must be picklable for
    the pool and Dask backends."""
    if not tasks:
        return
    if backend == "serial" or (backend == "processes" and n_workers == 1):
        _run_serial(tasks, fn, on_result)
    elif backend == "dask":
        _run_dask(tasks, fn, scheduler, n_workers, on_result)
    elif backend == "processes":
        _run_pool(tasks, fn, n_workers, on_result)
    else:
        raise ValueError(f"execute() needs a resolved backend, got {backend!r}")
