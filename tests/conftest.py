"""Shared test helpers.

`run_command` runs a subcommand's `main` in this process, as `mjmultion NAME` and `tools/NAME.py`
run it (test_cli.py checks that both reach that same `main`): a second interpreter importing torch
and the package costs 1-3 s a call on two cores, which added up to a minute of the suite. Tests
that need a process of its own (a kill, a lock held by another process, a Ray cluster) still start one.
"""

from __future__ import annotations

import importlib
import signal
from dataclasses import dataclass

import pytest


@dataclass
class Ran:
    """What a command left: its exit status and what it printed (as subprocess.CompletedProcess)."""

    returncode: int
    stdout: str
    stderr: str


@pytest.fixture
def run_command(capsys):
    """run_command(NAME, *ARGS) -> Ran: `mjmultion NAME ARGS...` in this process.

    The exit status is main's return value, or that of a SystemExit (argparse's errors: 2; a message:
    1, the message printed to stderr as the interpreter prints it). Any other exception propagates
    and fails the test: where a subprocess would have printed a traceback, the test sees it."""

    def run(name: str, *args) -> Ran:
        module = importlib.import_module(f"mjmultion.commands.{name}")
        capsys.readouterr()
        sigterm = signal.getsignal(signal.SIGTERM)  # the tools install their own; the suite keeps pytest's
        message = ""
        try:
            code = module.main([str(a) for a in args])
        except SystemExit as done:
            code = done.code
            if code is not None and not isinstance(code, int):
                message, code = f"{code}\n", 1
        finally:
            signal.signal(signal.SIGTERM, sigterm)
        out = capsys.readouterr()
        return Ran(0 if code is None else int(code), out.out, out.err + message)

    return run


@pytest.fixture
def one_torch_thread():
    """One torch thread: beside other processes on two cores, two OpenMP threads spin and crawl.
    The learner's test files use it for every test (pytestmark = pytest.mark.usefixtures(...))."""
    import torch

    n = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(n)
