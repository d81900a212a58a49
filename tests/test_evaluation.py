"""Rollouts (video, trajectory figure, metrics) and the resumable, parallel evaluation tool."""

from __future__ import annotations

import csv
import json
import math

import numpy as np
import pytest

from mjmultion import catalog
from mjmultion.evaluation.evaluate import evaluate, parse_pair
from mjmultion.evaluation.rollout import rollout
from mjmultion.evaluation.store import COLUMNS, EvaluationError, pair_sequence, read_rows
from mjmultion.scene.scene import load_scene
from mjmultion.task.geodesics import scene_geodesics

STEPS = 10  # the random agent's step limit: the rows, tables and resumes do not need long episodes
SIZE = (80, 60)  # frames of the evaluations (and their gallery replays): no agent here looks at them
SCENES = ["Alderbrook", "Cedarvale"]
# where a test reads only the rows and the summary: no tables.md and report.html (whose gallery replays
# episodes); base_eval, the pair and the command lines write them, test_report.py checks the report
ROWS_ONLY = dict(write_tables=False)


# ---- test agents ---------------------------------------------------------------------------------
class GreedyAgent:
    """Walks down the ground-truth geodesic field of the nearest remaining target (finds things fast)."""

    name = "greedy"
    privileged = False  # it reads the geodesics itself, not the task's ground truth

    def __init__(self, seed=0):
        pass

    def reset(self, info, timestep, truth=None):
        self.geo = scene_geodesics(load_scene(info.scene, "test"))
        self.fields = {c: self.geo.class_field(c) for c in info.targets}

    def act(self, timestep):
        obs = timestep.observation
        x, y, yaw = (float(v) for v in obs["pose"])
        remaining = [c.name for c in catalog.CLASSES if obs["targets"][c.id - 1] > 0]
        field = np.minimum.reduce([self.fields[c] for c in remaining])
        grid, best, heading = self.geo.grid, np.inf, 0.0
        for a in np.linspace(-math.pi, math.pi, 24, endpoint=False):
            r, c = grid.to_cell(x + 0.3 * math.cos(a), y + 0.3 * math.sin(a))
            if grid.contains(r, c) and field[r, c] < best:
                best, heading = field[r, c], a
        d = math.atan2(math.sin(heading - yaw), math.cos(heading - yaw))
        return 1 if abs(d) < math.radians(20) else (2 if d > 0 else 3)

    def finish(self, timestep):
        pass


def greedy_factory(seed):
    return GreedyAgent(seed)


class BoomAgent:
    """Raises on its third action."""

    name = "boom"
    privileged = False

    def reset(self, info, timestep, truth=None):
        self.n = 0

    def finish(self, timestep):
        pass

    def act(self, timestep):
        self.n += 1
        if self.n == 3:
            raise RuntimeError("boom on step 3\nsecond line")
        return 2


def boom_factory(seed):
    return BoomAgent()


class Counter:
    """A 'random' that counts how many episodes were built (in-process runs only)."""

    def __init__(self):
        self.n = 0

    def __call__(self, seed):
        from mjmultion.agents import make_agent

        self.n += 1
        return make_agent("random", seed)


def _rowset(rows):
    return {tuple(r[c] for c in COLUMNS) for r in rows}


# ---- rollout ------------------------------------------------------------------------------------
def test_rollout_marks_finds_in_order(tmp_path):
    rep = rollout("greedy", "Cedarvale", 2, episode=0, out=tmp_path, video=False, max_steps=40, size=SIZE,
                  agent_factories={"greedy": greedy_factory})
    r = rep["result"]
    assert r.success and r.found_order == ("tv", "couch") and r.targets == ("couch", "tv")
    doc = json.loads((tmp_path / "metrics.json").read_text())
    assert [f["class"] for f in doc["trajectory"]["found"]] == ["tv", "couch"]
    assert not (tmp_path / "rollout.mp4").exists() and (tmp_path / "trajectory.png").is_file()


# ---- evaluate -----------------------------------------------------------------------------------
BASE = dict(ks=[2, 3], scenes=SCENES, episodes_per_scene=2, max_steps=STEPS, pair="random:random", size=SIZE,
            progress=False)


@pytest.fixture(scope="module")
def base_eval(tmp_path_factory):
    out = tmp_path_factory.mktemp("eval")
    summary = evaluate(out, ["random"], **BASE)
    return out, summary


def test_rows_summary_tables(base_eval):
    out, summary = base_eval
    rows = read_rows(out)
    assert len(rows) == 2 * 2 * 2 * 2  # (random, random@random) x k x scenes x episodes
    with open(out / "episodes.csv", newline="") as f:
        assert tuple(next(csv.reader(f))) == COLUMNS
    assert {r["agent"] for r in rows} == {"random", "random@random"}
    assert all(int(r["timesteps"]) <= STEPS for r in rows)
    doc = json.loads((out / "summary.json").read_text())
    assert doc == summary and set(doc) == {"random", "random@random"}
    for by_k in doc.values():
        assert set(by_k) == {"2", "3"}
        for s in by_k.values():
            assert {"success", "sub_success", "timesteps", "path_length", "g_spl", "spl", "episodes"} <= set(s)
            assert s["episodes"] == 4
    config = json.loads((out / "config.json").read_text())
    assert config["max_steps"] == STEPS and config["split"] == "test" and config["format_version"] == 1
    md = (out / "tables.md").read_text()
    for title in ("Table II", "Table III", "Table IV", "Table I", "paper, Gibson", "Per scene"):
        assert title in md
    per_scene = md.split("## Per scene")[1].split("##")[0]
    assert "| Method | k | Alderbrook | Cedarvale |" in per_scene  # 2 episodes per scene and k
    assert per_scene.count("(2) |") >= 4


def test_pair_rows_follow_a_found_order(tmp_path):
    out = tmp_path / "pair"
    evaluate(out, [], ks=[2], scenes=["Cedarvale"], episodes_per_scene=2, max_steps=40, pair="greedy:random",
             size=SIZE, agent_factories={"greedy": greedy_factory}, progress=False)
    rows = {(r["agent"], r["episode"]): r for r in read_rows(out)}
    assert len(rows) == 4
    a0, b0 = rows[("greedy", "0")], rows[("random@greedy", "0")]
    assert json.loads(a0["found_order"]) == ["tv", "couch"]
    assert json.loads(b0["sequence"]) == ["tv", "couch"]  # A's order, not the episode's (couch, tv)
    for ep in ("0", "1"):
        a, b = rows[("greedy", ep)], rows[("random@greedy", ep)]
        assert tuple(json.loads(b["sequence"])) == pair_sequence(a)
        assert json.loads(b["sequence"])[:len(json.loads(a["found_order"]))] == json.loads(a["found_order"])
    assert "greedy vs random@greedy" in (out / "tables.md").read_text()


def test_table_one_gives_the_paired_difference_over_the_episodes_both_completed():
    from mjmultion.evaluation.tables import paired_table
    from mjmultion.task.metrics import EpisodeResult

    def row(agent, i, steps, metres, success=True):
        return EpisodeResult(agent, 2, "S", str(i), ("chair", "bed"), {}, steps, metres, 5.0, success=success)

    rows = [row("a", 0, 100, 10.0), row("b@a", 0, 150, 14.0), row("a", 1, 120, 12.0), row("b@a", 1, 130, 13.0),
            row("a", 2, 90, 9.0), row("b@a", 2, 600, 50.0, success=False)]  # not both completed: left out
    table, n_pairs, n_both, diff = paired_table(rows, "b@a", 2)
    assert (n_pairs, n_both) == (3, 2) and "| **All** | 2 / 3 | 140.0 | 110.0 | 13.50 | 11.00 |" in table
    # differences -50 and -10: mean -30, standard error 20; a's 110 steps are 21% fewer than b@a's 140
    assert diff.startswith("Per episode, a minus b@a: -30.0 ± 20.0 timesteps (-21% of b@a's mean), -2.50 ± 1.50 m")
    assert paired_table(rows[:2], "b@a", 2)[3] == ""  # one pair: no standard error


def test_rerun_runs_nothing_and_resume_reruns_only_missing(base_eval, tmp_path):
    src, summary = base_eval
    out = tmp_path / "copy"
    out.mkdir()
    for name in ("episodes.csv", "config.json"):
        (out / name).write_bytes((src / name).read_bytes())
    before = (out / "episodes.csv").read_bytes()
    counter = Counter()
    again = evaluate(out, ["random"], agent_factories={"random": counter}, **BASE, **ROWS_ONLY)
    assert counter.n == 0 and again == summary and (out / "episodes.csv").read_bytes() == before
    # interruption: the last row is lost (and a half-written line left behind)
    lines = before.decode().splitlines(keepends=True)
    (out / "episodes.csv").write_text("".join(lines[:-1]) + lines[-1][:17])
    again = evaluate(out, ["random"], agent_factories={"random": counter}, **BASE, **ROWS_ONLY)
    assert counter.n == 1 and again == summary
    assert _rowset(read_rows(out)) == _rowset(read_rows(src))


def test_different_evaluation_is_refused(base_eval, tmp_path):
    out, _ = base_eval
    with pytest.raises(EvaluationError, match="different evaluation.*seed"):
        evaluate(out, ["random"], **{**BASE, "pair": None}, seed=1)
    with pytest.raises(EvaluationError, match="max_steps"):
        evaluate(out, ["random"], **{**BASE, "pair": None, "max_steps": STEPS + 1})
    foreign = tmp_path / "foreign"
    foreign.mkdir()
    (foreign / "config.json").write_text((out / "config.json").read_text())
    (foreign / "episodes.csv").write_text("name,score\nx,1\n")
    with pytest.raises(EvaluationError, match="columns"):
        evaluate(foreign, ["random"], **{**BASE, "pair": None})
    orphan = tmp_path / "orphan"
    orphan.mkdir()
    (orphan / "episodes.csv").write_text((out / "episodes.csv").read_text())
    with pytest.raises(EvaluationError, match="config.json"):
        evaluate(orphan, ["random"], **{**BASE, "pair": None})


def test_crashing_episode_is_recorded(tmp_path):
    out = tmp_path / "boom"
    summary = evaluate(out, ["boom", "random"], ks=[2], scenes=["Alderbrook"], episodes_per_scene=2,
                       max_steps=STEPS, size=SIZE, agent_factories={"boom": boom_factory}, progress=False,
                       **ROWS_ONLY)
    rows = read_rows(out)
    assert len(rows) == 4
    boom = [r for r in rows if r["agent"] == "boom"]
    assert all(r["error"] == "RuntimeError: boom on step 3" and r["success"] == "0" for r in boom)
    assert all(r["timesteps"] == "2" for r in boom)  # two actions went through
    assert all(r["error"] == "" and r["timesteps"] == str(STEPS) for r in rows if r["agent"] == "random")
    assert summary["boom"]["2"]["errors"] == 2 and summary["boom"]["2"]["success"] == 0.0


@pytest.mark.slow  # the same evaluation again on two worker processes (10-30 s beside other work); CI runs -m slow
def test_workers_do_not_change_results(base_eval, tmp_path):
    src, summary = base_eval
    out = tmp_path / "w2"
    # base_eval's k = 2 half (8 episodes, the pair's included) on two worker processes
    again = evaluate(out, ["random"], workers=2, **{**BASE, "ks": [2]}, **ROWS_ONLY)
    assert len(read_rows(out)) == 8
    assert _rowset(read_rows(out)) == _rowset(r for r in read_rows(src) if r["k"] == "2")
    assert again == {agent: {"2": by_k["2"]} for agent, by_k in summary.items()}


def test_pair_parsing():
    assert parse_pair("frontier:random") == ("frontier", "random")
    for bad in ("random", "random:", ":random", "a:b:c", "random:nope"):
        with pytest.raises(EvaluationError):
            parse_pair(bad)


# ---- the command lines (run_command: tests/conftest.py) --------------------------------------------------
@pytest.mark.parametrize("args, message", [
    (["--agents", "nope"], "unknown agent"),
    (["--agents", "random", "--scenes", "Ashford"], "not in the test split; it is a train scene: evaluate it with "
                                                    "--split train"),
    (["--agents", "random", "--scenes", "Alderbrook", "--k", "5"], "split has episode files for k = 2, 3, 4"),
    (["--agents", "random", "--seed", "-1"], "seed must be a non-negative integer, not -1"),
    (["--agents", "random", "--scenes", "Elmstead", "--k", "7"], "holds only 6 goal classes"),
    (["--pair", "random"], "invalid pair"),
])
def test_evaluate_cli_bad_input(tmp_path, args, message, run_command):
    p = run_command("evaluate", *args, "--out", tmp_path / "o")
    assert p.returncode == 2, p.stderr
    assert message in p.stderr and "Traceback" not in p.stderr


def test_evaluate_cli_refuses_other_evaluation(base_eval, run_command):
    out, _ = base_eval
    p = run_command("evaluate", "--agents", "random", "--k", "2", "--out", out, "--seed", "9")
    assert p.returncode == 2 and "different evaluation" in p.stderr and "Traceback" not in p.stderr


@pytest.mark.parametrize("args, message", [
    (["--agent", "nope", "--scene", "Alderbrook", "--k", "2"], "unknown agent"),
    (["--agent", "random", "--scene", "Ashford", "--k", "2"], "not in the test split"),
    (["--agent", "random", "--scene", "Elmstead", "--k", "7"], "holds only 6 goal classes"),
    (["--agent", "random", "--scene", "Alderbrook", "--k", "2", "--episode", "999"], "episode 999 does not exist"),
])
def test_rollout_cli_bad_input(tmp_path, args, message, run_command):
    p = run_command("rollout", *args, "--out", tmp_path / "o")
    assert p.returncode == 2, p.stderr
    assert message in p.stderr and "Traceback" not in p.stderr


def test_rollout_cli_writes_files(tmp_path, run_command):
    p = run_command("rollout", "--agent", "random", "--scene", "Alderbrook", "--k", "2", "--max-steps", "5",
                    "--size", "80x60", "--out", tmp_path)
    assert p.returncode == 0, p.stderr
    for name in ("rollout.mp4", "trajectory.png", "metrics.json"):
        assert name in p.stdout and (tmp_path / name).is_file()


def test_merging_evaluations_copies_their_rows_into_one_and_refuses_what_does_not_fit(base_eval, tmp_path,
                                                                                       run_command):
    import shutil

    from mjmultion.evaluation.merge import merge

    out, _ = base_eval  # random and random@random
    other = tmp_path / "other"
    evaluate(other, ["greedy"], ks=[2], scenes=["Cedarvale"], episodes_per_scene=2, max_steps=STEPS, size=SIZE,
             agent_factories={"greedy": greedy_factory}, progress=False, **ROWS_ONLY)
    merged = tmp_path / "merged"
    counts = merge(merged, [(out, ["random", "random@random"]), (other, ["greedy"])], gallery=False)
    assert counts == {"random": 8, "random@random": 8, "greedy": 2, "kept": 0, "errors": 0}
    assert _rowset(read_rows(merged)) == _rowset(read_rows(out)) | _rowset(read_rows(other))
    summary = json.loads((merged / "summary.json").read_text())
    assert summary["greedy"]["2"]["episodes"] == 2 and summary["random"]["3"]["episodes"] == 4
    assert "random vs random@random" in (merged / "tables.md").read_text()
    assert merge(merged, [(other, ["greedy"])], gallery=False) == {"kept": 2, "errors": 0}  # again: nothing new

    def refused(sources, message, into=None):
        target = into or tmp_path / "refused"
        with pytest.raises(EvaluationError, match=message):
            merge(target, sources, gallery=False)
        assert into is not None or not target.exists()  # a refused merge leaves no new directory

    refused([(out, ["frontier"])], "has no rows of agent 'frontier'; it has random, random@random")
    refused([(out, ["random@random"])], "random@random's sequences are random's found orders: copy random's rows")
    refused([(tmp_path, ["random"])], "is not an evaluation directory")
    longer = tmp_path / "longer"
    evaluate(longer, ["random"], ks=[2], scenes=["Cedarvale"], episodes_per_scene=1, max_steps=STEPS + 1,
             size=SIZE, progress=False, **ROWS_ONLY)
    refused([(out, ["random"]), (longer, ["random"])], "other settings")
    changed = tmp_path / "changed"  # the same episodes with another result: not mixed in
    shutil.copytree(other, changed)
    text = (changed / "episodes.csv").read_text().splitlines()
    row = text[1].split(",")
    row[COLUMNS.index("timesteps")] = str(int(row[COLUMNS.index("timesteps")]) - 1)
    (changed / "episodes.csv").write_text("\n".join([text[0], ",".join(row)] + text[2:]) + "\n")
    refused([(changed, ["greedy"])], "already holds another row", into=merged)
    refused([(other, ["greedy"]), (changed, ["greedy"])], "hold different rows")
    for directory, sha in ((other, "aaaa"), (changed, "bbbb")):  # one learned agent's rows from two policy files
        config = json.loads((directory / "config.json").read_text())
        config["policies"] = {"greedy": {"path": f"{sha}.pt", "sha256": sha}}
        (directory / "config.json").write_text(json.dumps(config))
    refused([(other, ["greedy"]), (changed, ["greedy"])], "not the same policy's")
    assert merge(merged, [(other, ["greedy"])], gallery=False) == {"kept": 2, "errors": 0}  # records aaaa
    refused([(changed, ["greedy"])], "ran agent greedy with policy aaaa.pt", into=merged)
    p = run_command("merge_evals", tmp_path / "m", f"{out}:")
    assert p.returncode == 2 and "must be DIR:AGENT" in p.stderr and "Traceback" not in p.stderr
    p = run_command("merge_evals", tmp_path / "m", f"{out}:oracle")
    assert p.returncode == 2 and "no rows of agent 'oracle'" in p.stderr and "Traceback" not in p.stderr
    p = run_command("merge_evals", tmp_path / "m", f"{out}:random,random@random", "--no-gallery")
    assert p.returncode == 0 and "rows added: 8 of random, 8 of random@random; 0 already there kept" in p.stdout
