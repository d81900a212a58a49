"""One writer per directory: an OS lock (``flock``) on ``DIR/.lock``, shared by the evaluation's
output directory (`evaluation.store.ResultStore`) and the training's run directory
(`agents.training.Trainer`).

`take_lock` holds an exclusive, non-blocking flock on the file and writes its holder into it
(pid, host, start time, command line); the kernel releases the lock however the holder ends
(exit, exception, SIGKILL), so a stale ``.lock`` file never blocks anyone: only a living holder
does. A second taker is refused with the holder's line. Closing the returned descriptor
(`release_lock`) releases the lock; the file stays.
"""

from __future__ import annotations

import datetime
import fcntl
import os
import socket
import sys
from collections.abc import Callable
from pathlib import Path

__all__ = ["LOCK_NAME", "take_lock", "release_lock"]

LOCK_NAME = ".lock"  # held (flock) by the process writing into the directory


def take_lock(directory: Path, busy: Callable[[str], Exception], unwritable: Callable[[OSError], Exception]) -> int:
    """Create `directory` (and its parents) if need be and lock ``directory/.lock``; return its descriptor.

    Refused with ``busy(holder)`` (holder: the line the living holder wrote, or "unknown") while
    another open lock holds it, and with ``unwritable(err)`` where the directory or the file cannot
    be created. Nothing but the lock file is written."""
    directory = Path(directory)
    try:
        directory.mkdir(parents=True, exist_ok=True)
        fd = os.open(directory / LOCK_NAME, os.O_RDWR | os.O_CREAT, 0o644)
    except OSError as err:
        raise unwritable(err) from err
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        holder = os.pread(fd, 4096, 0).decode("utf-8", errors="replace").strip() or "unknown"
        os.close(fd)
        raise busy(holder) from None
    started = datetime.datetime.now().astimezone().isoformat(timespec="seconds")
    os.ftruncate(fd, 0)
    os.pwrite(fd, f"pid {os.getpid()} on {socket.gethostname()} since {started}: {' '.join(sys.argv)}\n".encode(), 0)
    return fd


def release_lock(fd: int | None) -> None:
    """Release a lock of `take_lock` (closing its descriptor releases the flock); None: nothing held."""
    if fd is not None:
        os.close(fd)
