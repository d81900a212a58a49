"""Faults of the evaluation tool: a killed evaluation, two runs into one directory, damaged and errored rows.

Each test reproduces a failure found by a hostile test (issue 9) on the smallest shipped home with
short episodes of the random agent.
"""

from __future__ import annotations

import csv
import io
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from mjmultion.evaluation.evaluate import evaluate
from mjmultion.evaluation.store import COLUMNS, CSV_NAME, EvaluationError, ResultStore, Settings, read_rows

REPO = Path(__file__).resolve().parents[1]
# rows only: no tables.md or report.html (its gallery replays episodes; test_report.py checks it)
SMALL = dict(ks=[2], scenes=["Alderbrook"], max_steps=4, size=(80, 60), progress=False, write_tables=False)


def _children(pid: int) -> list[int]:
    """Processes whose parent is pid (from /proc)."""
    out = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
                out.append(int(entry.name))
    return out


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"  # a zombie has exited (nobody reaped it yet)


def _wait_for(condition, timeout: float, what: str) -> None:
    end = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > end:
            raise AssertionError(f"timed out after {timeout} s waiting for {what}")
        time.sleep(0.2)


@pytest.mark.slow  # an evaluation process of its own, killed (10-30 s beside other work); CI runs -m slow
def test_workers_die_with_a_killed_evaluation(tmp_path):
    out = tmp_path / "killed"
    parent = subprocess.Popen(
        [sys.executable, str(REPO / "tools" / "evaluate.py"), "--agents", "random", "--k", "2", "--scenes",
         "Alderbrook", "--episodes-per-scene", "40", "--max-steps", "60", "--workers", "2", "--no-progress",
         "--size", "80x60", "--out", str(out)], cwd=REPO, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
        start_new_session=True)
    children: list[int] = []
    try:
        # the workers are running episodes once rows arrive
        _wait_for(lambda: (out / CSV_NAME).is_file() and len((out / CSV_NAME).read_text().splitlines()) > 2,
                  120, "the first rows")
        children = _children(parent.pid)  # the two workers and multiprocessing's resource tracker
        assert len(children) >= 2, children
        parent.send_signal(signal.SIGKILL)
        parent.wait()
        _wait_for(lambda: not any(_alive(c) for c in children), 15, f"processes {children} to end")
    finally:
        if parent.poll() is None:
            parent.kill()
        for c in children + _children(parent.pid):
            if _alive(c):  # a failure leaves them orphaned: end them here
                os.kill(c, signal.SIGKILL)


def test_a_second_evaluation_into_the_same_directory_is_refused_while_the_first_lives(tmp_path):
    out = tmp_path / "busy"
    holder = subprocess.Popen(
        [sys.executable, "-c", "import sys, time; from pathlib import Path; "
         "from mjmultion.evaluation.store import ResultStore, Settings; "
         f"s = ResultStore(Path({str(out)!r}), Settings()); print('locked', flush=True); time.sleep(120)"],
        cwd=REPO, stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "locked"
        with pytest.raises(EvaluationError, match=f"in use by another evaluation \\(pid {holder.pid} on "):
            evaluate(out, ["random"], episodes_per_scene=1, **SMALL)
        assert not (out / CSV_NAME).exists()  # nothing was written beside the holder
    finally:
        holder.kill()
        holder.wait()
    evaluate(out, ["random"], episodes_per_scene=1, **SMALL)  # the lock died with its holder
    assert len(read_rows(out)) == 1


def test_damaged_and_errored_rows_are_run_again_and_said(tmp_path, capsys):
    out = tmp_path / "eval"
    evaluate(out, ["random"], episodes_per_scene=4, **SMALL)
    clean = (out / CSV_NAME).read_text().splitlines()
    assert len(clean) == 5
    rows = list(csv.reader(clean))
    lines = list(clean)
    lines[2] = ",".join(rows[2][:6])  # a damaged line in the middle (cut short)
    rows[3][COLUMNS.index("error")] = "RuntimeError: a bug since fixed"  # an episode that crashed
    buf = io.StringIO()
    csv.writer(buf, lineterminator="").writerow(rows[3])
    lines[3] = buf.getvalue()
    (out / CSV_NAME).write_text("\n".join(lines) + "\n")
    capsys.readouterr()
    evaluate(out, ["random"], episodes_per_scene=5, **SMALL)
    err = capsys.readouterr().err
    assert "1 new, 2 retried (1 had recorded an error, 1 had a damaged line), 2 already there kept" in err, err
    assert "1 damaged line(s) dropped from episodes.csv" in err, err
    again = (out / CSV_NAME).read_text().splitlines()
    assert len(again) == 6 and again[0] == clean[0]
    assert set(clean) <= set(again)  # the reruns reproduce the original rows bit for bit
    assert ResultStore(out, Settings(max_steps=4, width=80, height=60)).damaged == 0


def test_a_bad_seed_and_a_foreign_directory_are_refused(tmp_path):
    with pytest.raises(EvaluationError, match="seed must be a non-negative integer, not -1"):
        evaluate(tmp_path / "a", ["random"], seed=-1, episodes_per_scene=1, **SMALL)
    rollout_dir = tmp_path / "rollout"
    rollout_dir.mkdir()
    for name in ("metrics.json", "trajectory.png"):
        (rollout_dir / name).write_text("{}")
    with pytest.raises(EvaluationError, match="holds other files \\(metrics.json, trajectory.png\\)"):
        evaluate(rollout_dir, ["random"], episodes_per_scene=1, **SMALL)
    assert sorted(p.name for p in rollout_dir.iterdir()) == ["metrics.json", "trajectory.png"]


@pytest.mark.slow  # full episodes of two agents (10-30 s beside other work); CI runs -m slow
def test_a_request_beyond_the_episode_file_and_a_summary_of_more_are_said(tmp_path, capsys):
    out = tmp_path / "eval"
    evaluate(out, ["random"], episodes_per_scene=500, **{**SMALL, "max_steps": 1, "write_tables": True})
    err = capsys.readouterr().err
    assert "note: Alderbrook has 200 2-ON test episodes, not 500: running 200" in err, err
    assert len(read_rows(out)) == 200
    evaluate(out, ["frontier"], episodes_per_scene=1, **{**SMALL, "max_steps": 1, "write_tables": True})
    err = capsys.readouterr().err
    assert "cover all 201 episodes" in err and "200 of them from earlier requests" in err, err
