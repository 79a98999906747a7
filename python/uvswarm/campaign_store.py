"""Crash-safe campaign storage: one JSON line per finished task, appended, flushed and fsynced.

A campaign directory holds ``runs.jsonl``: every line is one task's outcome
``{"id": ..., "task": ..., "metrics": ..., "error": ...}``, written by the client as soon as the
task finishes. A process killed at any instant (even SIGKILL) loses at most the line being
written; :func:`read_finished` ignores a torn last line and :class:`RunStore` cuts it off before
appending, so a resumed campaign skips exactly the task ids already on disk and every id ends up
in the file once. Summaries (tables, JSON) are replaced atomically by :func:`atomic_write_text`
(temp file in the same directory, fsync, ``os.replace``): a reader sees the old or the new
file, never a truncated one.
"""

from __future__ import annotations

import json
import logging
import os
import tempfile
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

log = logging.getLogger(__name__)

RUNS_FILE = "runs.jsonl"


def _file_mode() -> int:
    """0o666 minus the process umask: what ``open()`` would create (mkstemp uses 0o600)."""
    um = os.umask(0)
    os.umask(um)
    return 0o666 & ~um


def atomic_write_text(path: str | Path, text: str) -> Path:
    """Writes ``text`` to ``path`` through a temp file + fsync + rename (atomic on POSIX)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        if hasattr(os, "fchmod"):
            os.fchmod(fd, _file_mode())
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise
    _fsync_dir(path.parent)
    return path


def _fsync_dir(d: Path) -> None:
    """Makes a rename durable (best effort: not every platform can open a directory)."""
    try:
        fd = os.open(d, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def read_finished(path: str | Path) -> dict[str, dict[str, Any]]:
    """Task id -> record of every complete line of a runs file (first occurrence wins).

    A torn or unparsable line (the process died while writing it) is skipped with a warning;
    a missing file reads as empty."""
    path = Path(path)
    out: dict[str, dict[str, Any]] = {}
    if not path.is_file():
        return out
    with path.open("rb") as f:
        for lineno, raw in enumerate(f, start=1):
            if not raw.endswith(b"\n"):
                log.warning("%s:%d: ignoring a torn last line (interrupted write)", path, lineno)
                break
            try:
                rec = json.loads(raw)
            except (ValueError, UnicodeDecodeError):
                log.warning("%s:%d: ignoring an unreadable line", path, lineno)
                continue
            if not isinstance(rec, dict) or not isinstance(rec.get("id"), str):
                log.warning("%s:%d: ignoring a line without a task id", path, lineno)
                continue
            if rec["id"] in out:
                log.warning("%s:%d: duplicate task id %r ignored", path, lineno, rec["id"])
                continue
            out[rec["id"]] = rec
    return out


def _cut_torn_tail(path: Path) -> None:
    """Truncates the file after its last newline (removes a half-written record)."""
    with path.open("rb+") as f:
        size = f.seek(0, os.SEEK_END)
        if size == 0:
            return
        pos = size
        while pos > 0:
            step = min(65536, pos)
            f.seek(pos - step)
            chunk = f.read(step)
            k = chunk.rfind(b"\n")
            if k >= 0:
                end = pos - step + k + 1
                break
            pos -= step
        else:
            end = 0
        if end != size:
            log.warning("%s: cutting %d bytes of a torn last record", path, size - end)
            f.truncate(end)
            f.flush()
            os.fsync(f.fileno())


class RunStore:
    """Appends task records to ``<out_dir>/runs.jsonl`` (one fsynced line each).

    Use as a context manager. ``fresh=True`` discards earlier results; otherwise they are
    kept and reported by :attr:`finished` so the caller can skip those task ids."""

    def __init__(self, out_dir: str | Path, fresh: bool = False) -> None:
        self.dir = Path(out_dir)
        self.dir.mkdir(parents=True, exist_ok=True)
        self.path = self.dir / RUNS_FILE
        if fresh and self.path.exists():
            self.path.unlink()
        if self.path.exists():
            _cut_torn_tail(self.path)
        self.finished: dict[str, dict[str, Any]] = read_finished(self.path)
        self._f = self.path.open("a", encoding="utf-8")
        _fsync_dir(self.dir)

    def append(self, record: Mapping[str, Any]) -> None:
        """Writes one record (must carry a string ``id`` not yet stored) durably."""
        rid = record.get("id")
        if not isinstance(rid, str):
            raise ValueError(f"record id must be a string (got {rid!r})")
        if rid in self.finished:
            raise ValueError(f"task id {rid!r} is already stored in {self.path}")
        line = json.dumps(record, allow_nan=False, separators=(",", ":"))
        self._f.write(line + "\n")
        self._f.flush()
        os.fsync(self._f.fileno())
        self.finished[rid] = dict(record)

    def records(self, ids: Iterable[str]) -> list[dict[str, Any]]:
        """Stored records of ``ids`` in that order (ids not stored are skipped)."""
        return [self.finished[i] for i in ids if i in self.finished]

    def close(self) -> None:
        if not self._f.closed:
            self._f.close()

    def __enter__(self) -> RunStore:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
