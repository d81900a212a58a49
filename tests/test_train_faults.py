"""A training run's directory under faults (issue 32, items 6 and 7): one training per directory (an
OS lock that dies with its holder, the holder named) and a damaged checkpoint (the resume falls back
to the previous one and says so, or stops with one line naming the files). Tiny runs on a real
apartment: one environment in this process, 10-step episodes (one decision each), tiny networks."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest
import torch

from mjmultion.agents.replay import read_chunk
from mjmultion.agents.training import CHECKPOINT, PREVIOUS, TrainConfig, Trainer, TrainingError, train
from mjmultion.commands.train import main

REPO = Path(__file__).resolve().parents[1]
# test_learning.py's tiny run without its held-out evaluation: the oracle's prior for 3 decisions, then the policy's
TINY = TrainConfig(workers=0, prior_decisions=3, batch_size=4, eval_episodes=0, max_steps=10,
                   checkpoint_minutes=100.0, ks=(2,), fresh=0.0, view_size=24, hidden_dim=16)
RUN = dict(progress=False, device="cpu")


pytestmark = pytest.mark.usefixtures("one_torch_thread")  # tests/conftest.py


def _listing(out: Path) -> dict:
    return {p.relative_to(out).as_posix(): p.stat().st_size for p in sorted(out.rglob("*"))}


def _counts(path: Path) -> dict:
    return torch.load(path, map_location="cpu", weights_only=False)["count"]


def _cut(path: Path) -> None:
    """The file cut short to half its length (a write that never finished)."""
    data = path.read_bytes()
    path.write_bytes(data[:len(data) // 2])


@pytest.mark.slow  # a training process of its own (about 10 s alone); CI runs -m slow
def test_a_second_training_into_a_run_directory_is_refused_while_the_first_lives(tmp_path, capsys):
    out = tmp_path / "run"
    holder = subprocess.Popen(  # a training that has started: its Trainer holds the directory
        [sys.executable, "-c", "import time; from mjmultion.agents.training import TrainConfig, Trainer; "
         f"t = Trainer({str(out)!r}, TrainConfig.from_dict({TINY.to_dict()!r}), device='cpu'); "
         "print('locked', flush=True); time.sleep(120)"],
        cwd=REPO, stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "locked"
        before, lock = _listing(out), (out / ".lock").read_text()
        assert set(before) == {".lock", "config.json", "replay"} and lock.startswith(f"pid {holder.pid} on ")
        for resume in (True, False):  # with --resume or without: the holder is named, not "already holds a run"
            with pytest.raises(TrainingError, match=f"in use by another training run \\(pid {holder.pid} on .+ "
                                                    "since .+: -c\\); wait for it to finish or use another --out"):
                train(out, TINY, steps=2, resume=resume, **RUN)
        assert main(["--out", str(out), "--resume", "--steps", "2", "--no-progress", "--device", "cpu"]) == 2
        err = capsys.readouterr().err
        assert f"mjmultion train: error: {out} is in use by another training run (pid {holder.pid} on " in err, err
        assert "Traceback" not in err
        assert _listing(out) == before and (out / ".lock").read_text() == lock  # nothing written beside the holder
    finally:
        os.kill(holder.pid, signal.SIGKILL)  # dies without a word: the kernel releases its lock
        holder.wait()
    counts = train(out, TINY, steps=1, resume=True, **RUN)  # nothing checkpointed yet: from nothing
    assert counts["decisions"] == 1 and _counts(out / CHECKPOINT)["decisions"] == 1
    assert (out / ".lock").read_text().startswith(f"pid {os.getpid()} on ")
    # the run released the lock at its end: the directory is free again (a Trainer holds it until run ends)
    trainer = Trainer(out, TINY, resume=True, device="cpu")
    with pytest.raises(TrainingError, match=f"in use by another training run \\(pid {os.getpid()} on "):
        Trainer(out, TINY, resume=True, device="cpu")
    trainer.close()
    Trainer(out, TINY, resume=True, device="cpu").close()


@pytest.mark.slow  # three training runs (10-30 s beside other work); CI runs -m slow
def test_a_damaged_checkpoint_resumes_from_the_previous_one_and_says_so(tmp_path, capsys):
    out = tmp_path / "run"
    ckpt, prev = out / CHECKPOINT, out / PREVIOUS
    train(out, TINY, steps=3, **RUN)  # the first checkpoint: the oracle's 3 decisions, prior chunk 0
    train(out, TINY, steps=5, resume=True, **RUN)  # the second: the first one is kept as checkpoint.prev.pt
    assert _counts(prev)["decisions"] == 3 and _counts(ckpt)["decisions"] == 5
    assert _counts(prev)["chunks_online"] == 0 and _counts(ckpt)["chunks_online"] == 1
    stale = out / "replay" / "online_00000.npz"  # the second sitting's chunk, which the previous did not know
    assert len(read_chunk(stale)["view"]) == 2
    capsys.readouterr()

    _cut(ckpt)
    trainer = Trainer(out, TINY, resume=True, device="cpu")
    err = capsys.readouterr().err
    assert err.startswith("resuming from checkpoint.prev.pt (3 decisions, ") and err.count("\n") == 1, err
    assert ": checkpoint.pt is damaged (RuntimeError: " in err, err
    assert trainer.resumed_from == prev and trainer.count["decisions"] == 3
    # the replay is the previous checkpoint's: its prior chunk, not the later online chunk still on disk
    assert (trainer.prior.size, trainer.online.size) == (3, 0) and stale.is_file()
    again = trainer.run(steps=4, progress=False)
    assert again["decisions"] == 4
    # the resumed run's chunk replaced the stale one; the damaged checkpoint was replaced, not kept as the
    # previous: checkpoint.prev.pt is still the good one resumed from
    assert len(read_chunk(stale)["view"]) == 1
    assert _counts(ckpt)["decisions"] == 4 and _counts(prev)["decisions"] == 3
    capsys.readouterr()

    # checkpoint.pt gone (killed between the two renames) or its replay chunk cut short: the previous one
    ckpt.rename(tmp_path / "aside.pt")
    Trainer(out, TINY, resume=True, device="cpu").close()
    assert capsys.readouterr().err == "resuming from checkpoint.prev.pt (3 decisions, " \
        f"{_counts(prev)['updates']} updates): checkpoint.pt is missing\n"
    (tmp_path / "aside.pt").rename(ckpt)
    Trainer(out, TINY, resume=True, device="cpu").close()
    assert capsys.readouterr().err.startswith("resuming from checkpoint.pt (4 decisions, ")
    _cut(stale)
    trainer = Trainer(out, TINY, resume=True, device="cpu")
    trainer.close()
    err = capsys.readouterr().err
    assert err.startswith("resuming from checkpoint.prev.pt (3 decisions, ") and err.count("\n") == 1, err
    assert ": checkpoint.pt cannot be resumed (its replay chunk replay/online_00000.npz is damaged (" in err, err
    assert (trainer.prior.size, trainer.online.size) == (3, 0)

    # neither loads: one line naming both files, no traceback from torch
    _cut(ckpt)
    _cut(prev)
    with pytest.raises(TrainingError) as refused:
        Trainer(out, TINY, resume=True, device="cpu")
    message = str(refused.value)
    assert message.startswith(f"cannot resume {out}: no checkpoint loads: checkpoint.pt is damaged (RuntimeError: ")
    assert "; checkpoint.prev.pt is damaged (" in message and "\n" not in message
    assert refused.value.__cause__ is None and refused.value.__context__ is None
    assert main(["--out", str(out), "--resume", "--steps", "9", "--no-progress", "--device", "cpu"]) == 2
    err = capsys.readouterr().err
    assert err == f"mjmultion train: error: {message}\n"
