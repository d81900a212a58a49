"""The ray backends (issue 11): evaluation episodes on Ray actors, training environments on Ray actors.

Without Ray installed (the optional extra, `pip install .[distributed]`) only the first tests run:
the tools still work and the ray backend says how to install it. The subprocess test (under -m slow:
a cluster of its own, a kill) comes before the module's shared in-process Ray instance is started
(`ray_here`), so two instances never share the two cores.
"""

from __future__ import annotations

import csv
import importlib.util
import json
import os
import re
import signal
import subprocess
import sys
import time
from functools import partial
from pathlib import Path

import numpy as np
import pytest
import torch

from mjmultion.agents.training import TrainConfig, TrainingError, make_env, train
from mjmultion.evaluation.evaluate import evaluate
from mjmultion.evaluation.store import CSV_NAME, EvaluationError, read_rows

REPO = Path(__file__).resolve().parents[1]
HAVE_RAY = importlib.util.find_spec("ray") is not None
needs_ray = pytest.mark.skipif(not HAVE_RAY, reason="ray is not installed (pip install .[distributed])")

# a handful of short episodes: two agents (one random, one mapping and planning), two episodes each
EPISODES = dict(agents=["random", "frontier"], ks=[2], scenes=["Alderbrook"], episodes_per_scene=2, max_steps=20,
                size=(80, 60))
TINY = dict(workers=2, prior="none", seed_decisions=8, batch_size=8, eval_episodes=1, max_steps=40,
            checkpoint_minutes=100.0, ks=(2,), fresh=0.0, view_size=24, hidden_dim=16)  # test_learning's, 2 workers


def _rows(out: Path) -> dict:
    return {(r["agent"], r["k"], r["scene"], r["episode"]): r for r in read_rows(out)}


def _descendants(pid: int) -> list[int]:
    """Every process below pid (from /proc)."""
    parents = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                parents[int(entry.name)] = int((entry / "stat").read_text().rsplit(")", 1)[1].split()[1])
            except (OSError, ValueError, IndexError):
                continue
    out, frontier = [], [pid]
    while frontier:
        kids = [p for p, pp in parents.items() if pp in frontier]
        out += kids
        frontier = kids
    return out


def _cmdline(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
    except OSError:
        return ""


def _kill(pids) -> None:
    for p in pids:
        try:
            os.kill(p, signal.SIGKILL)
        except ProcessLookupError:
            pass


def _snapshot(pid: int) -> dict[int, str]:
    return {p: _cmdline(p) for p in _descendants(pid)}


def _kill_left(snapshot: dict[int, str]) -> None:
    """End what a run left behind: the processes of the snapshot still running the same command."""
    _kill(p for p, cmd in snapshot.items() if cmd and _cmdline(p) == cmd)




@pytest.fixture(scope="module")
def baseline(tmp_path_factory):
    """The episodes on the local backend, in this process (that workers change no row is test_evaluation's)."""
    out = tmp_path_factory.mktemp("local")
    evaluate(out, workers=1, progress=False, **EPISODES)
    return out


# ---- without ray -------------------------------------------------------------------------------------------
def test_without_ray_the_ray_backends_say_how_to_install_it(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "ray", None)  # `import ray` raises ImportError
    with pytest.raises(EvaluationError, match=r"needs Ray.*pip install \.\[distributed\]"):
        evaluate(tmp_path / "eval", backend="ray", **EPISODES)
    assert not (tmp_path / "eval").exists()  # refused before anything is written
    with pytest.raises(TrainingError, match=r"needs Ray.*pip install \.\[distributed\]"):
        train(tmp_path / "run", TrainConfig(**TINY), steps=4, progress=False, backend="ray")
    assert not list((tmp_path / "run").glob("events.out.*"))


def test_backend_arguments_are_checked(tmp_path):
    with pytest.raises(EvaluationError, match="unknown backend 'spark'; backends are local, ray"):
        evaluate(tmp_path / "a", backend="spark", **EPISODES)
    with pytest.raises(EvaluationError, match="a Ray address is for the ray backend"):
        evaluate(tmp_path / "b", ray_address="10.0.0.1:6379", **EPISODES)
    with pytest.raises(TrainingError, match="give workers >= 1"):
        train(tmp_path / "c", TrainConfig(**{**TINY, "workers": 0}), steps=4, progress=False, backend="ray")


@needs_ray
def test_an_address_where_nothing_listens_is_refused_at_once(tmp_path, run_command):
    # The message is the probe's (a socket connect before ray.init), which answers at once; ray.init alone
    # would wait for minutes. The command runs in this process, before the module's own Ray: nothing of
    # Ray may be left initialised by the refusal.
    import ray

    args = ["--agents", "random", "--scenes", "Alderbrook", "--backend", "ray", "--ray-address", "127.0.0.1:9"]
    proc = run_command("evaluate", *args, "--out", tmp_path / "x")
    assert proc.returncode == 2 and "nothing answers at the Ray address 127.0.0.1:9" in proc.stderr, proc.stderr
    assert not (tmp_path / "x" / CSV_NAME).exists() and not ray.is_initialized()


# ---- a subprocess with its own Ray -----------------------------------------------------------------------
@needs_ray
@pytest.mark.slow  # 25-50 s: a Ray cluster of its own, a kill, a retry and the head's death
def test_a_killed_ray_worker_costs_a_retry_and_a_lost_cluster_ends_the_run_keeping_the_rows(baseline, tmp_path):
    """One run, two faults: a worker killed in an episode, later the head of the cluster."""
    out, err_path = tmp_path / "faults", tmp_path / "stderr.txt"
    with open(err_path, "w") as err_file:
        proc = subprocess.Popen(
            [sys.executable, str(REPO / "tools" / "evaluate.py"), "--agents", "random", "--k", "2", "--scenes",
             "Alderbrook", "--episodes-per-scene", "100", "--max-steps", str(EPISODES["max_steps"]), "--workers", "2",
             "--size", "x".join(map(str, EPISODES["size"])), "--no-progress",
             "--backend", "ray", "--out", str(out)], cwd=REPO, stdout=subprocess.DEVNULL, stderr=err_file,
            start_new_session=True)
    below: dict[int, str] = {}

    def wait_for(condition, what: str) -> None:
        end = time.monotonic() + 120
        while not condition():
            assert proc.poll() is None, f"the run ended before {what}: {err_path.read_text()}"
            assert time.monotonic() < end, f"timed out waiting for {what}"
            time.sleep(0.05)

    try:
        def busy_worker() -> bool:  # a Ray worker in the middle of an episode
            below.update(_snapshot(proc.pid))
            return any(_cmdline(p).startswith("ray::EpisodeActor.run") for p in below)

        wait_for(busy_worker, "a Ray worker running an episode")
        victim = next(p for p in below if _cmdline(p).startswith("ray::EpisodeActor.run"))
        os.kill(victim, signal.SIGKILL)
        wait_for(lambda: "running it again on another worker" in err_path.read_text(), "the retry")
        retried = re.search(r"running random k=2 Alderbrook#(\d+) died", err_path.read_text())
        assert retried, err_path.read_text()
        wait_for(lambda: ("random", "2", "Alderbrook", retried.group(1)) in _rows(out), "the retried row")
        below.update(_snapshot(proc.pid))
        head = [p for p, cmd in below.items() if _cmdline(p) == cmd and any(
            n in cmd for n in ("gcs_server", "raylet/raylet"))]
        assert len(head) == 2, [cmd[:80] for cmd in below.values()]
        kept = len(_rows(out))
        _kill(head)  # the head of the local cluster goes: to the driver, the same as a lost connection
        t = time.monotonic()
        proc.wait(timeout=90)
        took = time.monotonic() - t
    finally:
        if proc.poll() is None:
            proc.kill()
        _kill_left(below)  # the cluster's orphans (its agents outlive their raylet)
    err = err_path.read_text()
    assert proc.returncode == 1, err
    assert "error: lost the connection to a local Ray instance" in err, err
    assert "rerun the same command to resume" in err
    assert took < 55  # before Ray's own exit, a minute after it lost its head
    rows = _rows(out)
    assert kept <= len(rows) < 100  # short episodes: 100 asked, so the run is still going when its head dies
    assert len((out / CSV_NAME).read_text().splitlines()) == 1 + len(rows)  # nothing damaged, nothing twice
    local = _rows(baseline)  # random's first two episodes, on the local backend
    assert any(key in local for key in rows)
    assert all(row == local[key] for key, row in rows.items() if key in local)


# ---- in this process, on one local Ray instance ----------------------------------------------------------
@pytest.fixture(scope="module")
def ray_here():
    """A local Ray of 2 CPUs, started by `connect` as the tools start it, for this module's last tests."""
    from mjmultion.distributed import connect

    def handler(signum, frame):
        raise KeyboardInterrupt

    before = signal.signal(signal.SIGTERM, handler)
    session = connect(None, 2)
    kept = signal.getsignal(signal.SIGTERM) is handler
    signal.signal(signal.SIGTERM, before)
    yield session.ray, kept
    session.close()
    assert not session.ray.is_initialized()


@needs_ray
@pytest.mark.slow  # a local Ray instance (~4 s to start) for the two tests that share it
def test_starting_ray_keeps_the_tools_sigterm_handler(ray_here):
    assert ray_here[1]  # ray.init installs a plain exit: the tools' interrupt (message, checkpoint) would be lost


@needs_ray
@pytest.mark.slow  # ~4 s beside the shared Ray instance's start and the local baseline (~3 s)
def test_the_ray_backend_gives_the_local_backends_rows(baseline, tmp_path, ray_here, capsys):
    out = tmp_path / "ray"
    evaluate(out, workers=2, progress=False, backend="ray", **EPISODES)
    assert _rows(out) == _rows(baseline)
    for name in ("summary.json", "tables.md"):
        assert (out / name).read_text() == (baseline / name).read_text(), name
    assert (out / "report.html").is_file()
    capsys.readouterr()
    evaluate(out, workers=2, progress=False, backend="ray", **EPISODES)  # resumes: nothing left to run
    assert "0 new, 0 retried" in capsys.readouterr().err
    assert ray_here[0].is_initialized()  # a Ray the caller started is left to the caller


@needs_ray
@pytest.mark.slow  # 8-15 s: two DecisionEnv actors stepped beside SyncVectorEnv
def test_ray_vector_env_steps_as_gymnasiums_sync_vector_env(ray_here):
    from gymnasium.vector import AutoresetMode, SyncVectorEnv

    from mjmultion.agents.ray_envs import RayVectorEnv

    fns = [partial(make_env, TrainConfig(**{**TINY, "max_steps": 20}), 11 + i, "frontier") for i in range(2)]
    local, remote = SyncVectorEnv(fns, autoreset_mode=AutoresetMode.SAME_STEP), RayVectorEnv(fns)
    try:
        _same(local.reset(), remote.reset())
        rng, ends = np.random.default_rng(0), 0
        for i in range(4):  # teacher and uniform actions in turn; with 20-step episodes, ends from the second on
            if i % 2:
                actions = rng.uniform(-1, 1, (2, 2)).astype(np.float32)
            else:
                actions = np.stack(local.call("teacher_action")).astype(np.float32)
                _same(actions, np.stack(remote.call("teacher_action")).astype(np.float32))
            remote.step_async(actions)
            step = remote.step_wait()
            _same(local.step(actions), step)
            ends += int(np.sum(step[2] | step[3]))
        assert ends >= 1  # the same-step autoreset was compared too (final_obs, final_info)
    finally:
        local.close()
        remote.close()


def _same(a, b, where: str = "") -> None:
    """Equal values, types and dtypes, through tuples, dicts and object arrays."""
    assert type(a) is type(b), (where, type(a), type(b))
    if isinstance(a, (tuple, list)):
        assert len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b)):
            _same(x, y, f"{where}[{i}]")
    elif isinstance(a, dict):
        assert a.keys() == b.keys(), (where, a.keys(), b.keys())
        for key in a:
            _same(a[key], b[key], f"{where}/{key}")
    elif isinstance(a, np.ndarray) and a.dtype == object:
        assert a.shape == b.shape, where
        for i, (x, y) in enumerate(zip(a, b)):
            _same(x, y, f"{where}[{i}]")
    else:
        if isinstance(a, np.ndarray):
            assert a.dtype == b.dtype, (where, a.dtype, b.dtype)
        np.testing.assert_array_equal(a, b, err_msg=where)


@needs_ray
@pytest.mark.slow  # 8-45 s: Ray actors start and train; that they step as SyncVectorEnv is checked above (also slow)
def test_a_tiny_training_run_on_ray_actors_checkpoints(tmp_path, ray_here):
    out = tmp_path / "run"
    counts = train(out, TrainConfig(**TINY), steps=12, progress=False, backend="ray")
    assert counts["decisions"] == 12 and counts["updates"] > 0 and counts["episodes"] >= 1
    for name in ("config.json", "checkpoint.pt", "policy.pt", "scalars.csv"):
        assert (out / name).is_file(), name
    # no backend in the run's config: a resume on either backend finds the same config
    assert json.loads((out / "config.json").read_text()) == TrainConfig(**TINY).to_dict()
    assert {"eval/success", "losses/critic_loss"} <= {r["tag"] for r in csv.DictReader(open(out / "scalars.csv"))}
    assert torch.load(out / "checkpoint.pt", weights_only=False)["count"]["decisions"] == 12
