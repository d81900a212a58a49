"""The examples a user copies (examples/): an agent of one's own and a long-term-goal source, run by
the evaluation and rollout commands on the same episodes, into the same tables and report as the
built-in agents; and the errors for a spec, file or class that cannot be used."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import pytest

from mjmultion.agents import AgentClassError, load_class, make_agent
from mjmultion.agents.modular import ModularNavigator
from mjmultion.commands import evaluate, rollout
from mjmultion.evaluation.store import read_rows

REPO = Path(__file__).resolve().parents[1]
AGENT, SOURCE = "examples/my_agent.py:MyAgent", "examples/my_goal_source.py:MyGoalSource"
STEPS = 25
EPISODE = ["--k", "2", "--scenes", "Alderbrook", "--episodes-per-scene", "1", "--max-steps", str(STEPS),
           "--size", "80x60", "--no-progress"]


def _sha(path: str) -> str:
    return hashlib.sha256((REPO / path).read_bytes()).hexdigest()[:16]


@pytest.fixture(scope="module")
def evaluated(tmp_path_factory):
    """Both examples evaluated on one Alderbrook episode by two worker processes (each imports the
    files by their paths), as a user types it from the repository."""
    out = tmp_path_factory.mktemp("mine") / "eval"
    with pytest.MonkeyPatch.context() as mp:
        mp.chdir(REPO)
        assert evaluate.main(["--agent-class", AGENT, "--goal-source", SOURCE, "--workers", "2", *EPISODE,
                              "--out", str(out)]) == 0
    return out


def test_both_examples_are_evaluated_with_the_built_in_agents_tables_and_report(evaluated):
    rows = {r["agent"]: r for r in read_rows(evaluated)}
    assert sorted(rows) == ["MyAgent", "MyGoalSource"]  # named by their classes
    for r in rows.values():
        assert not r["error"] and 0 < int(r["timesteps"]) <= STEPS and float(r["path_length"]) > 0
    tables, report = (evaluated / "tables.md").read_text(), (evaluated / "report.html").read_text()
    assert "| MyAgent |" in tables and "| MyGoalSource |" in tables
    assert "MyAgent" in report and "MyGoalSource" in report
    assert "replay failed" not in report and "does not match" not in report  # the gallery replayed both
    assert {p.name for p in (evaluated / "gallery").iterdir()} == {"MyAgent_Alderbrook_k2_ep0",
                                                                   "MyGoalSource_Alderbrook_k2_ep0"}
    assert json.loads((evaluated / "config.json").read_text())["classes"] == {
        "MyAgent": {"kind": "agent", "class": "MyAgent", "path": "examples/my_agent.py",
                    "sha256": _sha("examples/my_agent.py")},
        "MyGoalSource": {"kind": "goal source", "class": "MyGoalSource", "path": "examples/my_goal_source.py",
                         "sha256": _sha("examples/my_goal_source.py")}}


def test_a_changed_class_file_is_not_mixed_into_the_rows_of_the_old_one(evaluated, tmp_path, capsys):
    changed = tmp_path / "my_agent.py"
    changed.write_text((REPO / "examples" / "my_agent.py").read_text() + "\n# changed\n")
    before = (evaluated / "episodes.csv").read_bytes()
    assert evaluate.main(["--agent-class", f"MyAgent={changed}:MyAgent", *EPISODE, "--out", str(evaluated)]) == 2
    err = capsys.readouterr().err
    assert "ran agent MyAgent from examples/my_agent.py" in err and "the file changed" in err
    assert (evaluated / "episodes.csv").read_bytes() == before


def test_rollout_runs_a_class_and_records_its_file(tmp_path, monkeypatch):
    monkeypatch.chdir(REPO)
    out = tmp_path / "r"
    assert rollout.main(["--goal-source", f"mine={SOURCE}", "--scene", "Alderbrook", "--k", "2", "--max-steps", "10",
                         "--size", "80x60", "--no-video", "--out", str(out)]) == 0
    doc = json.loads((out / "metrics.json").read_text())
    assert doc["result"]["agent"] == "mine" and doc["result"]["timesteps"] == 10
    assert doc["agent_class"] == {"kind": "goal source", "class": "MyGoalSource", "path": "examples/my_goal_source.py",
                                  "sha256": _sha("examples/my_goal_source.py")}


def test_make_agent_builds_either_class_as_the_evaluation_does(monkeypatch):
    monkeypatch.chdir(REPO)
    agent = make_agent(AGENT, seed=3)
    assert type(agent).__name__ == "MyAgent" and agent.rng.integers(1 << 30) == make_agent(AGENT, 3).rng.integers(
        1 << 30)
    nav = make_agent(SOURCE, seed=3)
    assert isinstance(nav, ModularNavigator) and type(nav.source).__name__ == "MyGoalSource"
    assert load_class(f"{REPO / 'examples' / 'my_agent.py'}:MyAgent") is type(agent)  # one module per file version
    with pytest.raises(AgentClassError, match="has no class Nope; its classes are MyAgent"):
        make_agent("examples/my_agent.py:Nope")


BROKEN = '''
class Half:  # an Agent without act() and finish()
    name = "half"
    privileged = False

    def reset(self, info, timestep, truth=None):
        pass


class Picky:  # an Agent whose constructor wants more than an rng
    name = "picky"
    privileged = False

    def __init__(self, rng, width):
        pass

    def reset(self, info, timestep, truth=None):
        pass

    def act(self, timestep):
        return 1

    def finish(self, timestep):
        pass


def helper():
    pass
'''


@pytest.mark.parametrize("flag, spec, message", [
    ("--agent-class", "examples/nope.py:MyAgent", "no such file"),
    ("--agent-class", "examples/my_agent.py:MyAgnt", "has no class MyAgnt; its classes are MyAgent"),
    ("--agent-class", "examples/my_agent.py", "is not a class: give it as path/to/file.py:ClassName"),
    ("--agent-class", "no_such_package.mod:Thing", "cannot find module no_such_package.mod"),
    ("--agent-class", "BROKEN:Half", "Half does not implement the Agent protocol (mjmultion.agents.base.Agent): it "
                                     "lacks act(), finish()"),
    ("--agent-class", "BROKEN:helper", "helper in "),
    ("--agent-class", "BROKEN:Picky", "cannot be constructed as Picky(rng) or ()"),
    ("--agent-class", SOURCE, "does not implement the Agent protocol (mjmultion.agents.base.Agent): it lacks "
                              "act() (it is a goal source: give it as one)"),
    ("--goal-source", AGENT, "MyAgent does not implement the GoalSource protocol"),
    ("--agent-class", f"random={AGENT}", "the name random is taken (by a built-in agent)"),
    ("--agent-class", f"my@agent={AGENT}", "an agent's name may not contain '@'"),
])
def test_bad_classes_are_clear_errors_before_anything_runs(flag, spec, message, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(REPO)
    broken = tmp_path / "broken.py"
    broken.write_text(BROKEN)
    out = tmp_path / "out"
    assert evaluate.main([flag, spec.replace("BROKEN", str(broken)), *EPISODE, "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"error: {flag} ") and message in err, err
    assert not out.exists()  # refused before the output directory was made
