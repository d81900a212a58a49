"""The prior agent: PONI's rule (0.5 object + 0.5 area potential at frontier cells, none within 1 m)
over a map prior, on a real episode's map; a prior file of its own is recorded by the evaluation."""

from __future__ import annotations

import numpy as np
import pytest

import mjmultion
from mjmultion.agents import make_agent
from mjmultion.agents.baselines import frontier_cells, robot_distance
from mjmultion.agents.prior_source import PriorSource
from mjmultion.prior.features import FACTOR, OUTPUTS
from mjmultion.runner import start_episode


class Peaked:
    """A stand-in prior: zero everywhere but one coarse cell of one output."""

    factor = FACTOR

    def __init__(self, output: str, cell):
        self.output, self.cell = output, cell

    def __call__(self, channels):
        s = channels.shape[1] // FACTOR
        pot = np.zeros((len(OUTPUTS), s, s), np.float32)
        pot[OUTPUTS.index(self.output)][self.cell] = 1.0
        return pot


@pytest.fixture(scope="module")
def request_():
    env = mjmultion.load("Alderbrook", k=2, episode=0, max_steps=60)
    agent = make_agent("frontier", seed=0)
    ts, _ = start_episode(env, agent)
    for _ in range(40):
        ts = env.step(agent.act(ts))
    req = agent.snapshot(ts)
    env.close()
    return req


def test_the_goal_is_the_best_frontier_cell_of_a_class_still_to_find(request_):
    frontier, _ = frontier_cells(request_)
    far = frontier & (robot_distance(request_) >= 1.5)
    cells = np.argwhere(far)
    target = tuple(cells[len(cells) // 2])
    coarse = (target[0] // FACTOR, target[1] // FACTOR)
    wanted = request_.remaining[0]
    source = PriorSource(Peaked(wanted, coarse))
    source.reset(None, np.random.default_rng(0))
    goal = source.choose(request_)
    assert goal.sum() == 1
    (r, c), = np.argwhere(goal)
    assert (r // FACTOR, c // FACTOR) == coarse and frontier[r, c]
    # a class not asked for does not pull: every cell ties at 0, and the nearest frontier cell wins
    other = next(c for c in ("chair", "couch", "bed", "toilet", "tv", "potted_plant") if c not in request_.remaining)
    source = PriorSource(Peaked(other, coarse))
    source.reset(None, np.random.default_rng(0))
    (r2, c2), = np.argwhere(source.choose(request_))
    dist = robot_distance(request_)
    assert frontier[r2, c2] and dist[r2, c2] < dist[target]


def test_the_area_potential_counts_as_much_as_the_object_one(request_):
    frontier, _ = frontier_cells(request_)
    cells = np.argwhere(frontier & (robot_distance(request_) >= 1.5))
    target = tuple(cells[-1])
    source = PriorSource(Peaked("area", (target[0] // FACTOR, target[1] // FACTOR)))
    source.reset(None, np.random.default_rng(0))
    (r, c), = np.argwhere(source.choose(request_))
    assert (r // FACTOR, c // FACTOR) == (target[0] // FACTOR, target[1] // FACTOR)
    assert source.last_potentials.shape == (len(OUTPUTS), 170, 170)


def test_the_prior_agent_needs_its_file(tmp_path):
    from mjmultion.prior.net import PriorError

    with pytest.raises(PriorError, match="nowhere.pt"):
        make_agent("prior", 0, policy=tmp_path / "nowhere.pt")


def test_an_evaluation_of_the_prior_agent_records_its_prior_file(tmp_path):
    import json

    from mjmultion.evaluation.evaluate import evaluate
    from mjmultion.evaluation.store import EvaluationError
    from mjmultion.paths import file_sha
    from mjmultion.prior.net import PriorNet, PriorNetConfig, save_prior

    path = save_prior(tmp_path / "prior.pt", PriorNet(PriorNetConfig(base=4, levels=2)))  # untrained: plumbing
    kw = dict(ks=[2], split="test", scenes=["Alderbrook"], episodes_per_scene=1, max_steps=30, progress=False)
    summary = evaluate(tmp_path / "eval", ["prior"], policies={"prior": str(path)}, **kw)
    assert [s["episodes"] for s in summary["prior"].values()] == [1]
    recorded = json.loads((tmp_path / "eval" / "config.json").read_text())["policies"]["prior"]
    assert recorded == {"path": str(path), "sha256": file_sha(path)}
    with pytest.raises(EvaluationError, match="missing.pt"):
        evaluate(tmp_path / "eval2", ["prior"], policies={"prior": str(tmp_path / "missing.pt")}, **kw)


def test_the_video_overlays_the_prior_agents_scores(request_):
    from mjmultion.agents.modular import ModularNavigator
    from mjmultion.evaluation.frames import SemanticMapPanel
    from mjmultion.mapping import SemanticMap

    frontier, _ = frontier_cells(request_)
    target = tuple(np.argwhere(frontier & (robot_distance(request_) >= 1.5))[0])
    nav = ModularNavigator(PriorSource(Peaked("area", (target[0] // FACTOR, target[1] // FACTOR))))
    assert nav.goal_scores is None  # nothing chosen yet
    nav.source.reset(None, np.random.default_rng(0))
    nav.source.choose(request_)
    scores = nav.goal_scores
    assert scores.shape == request_.map.grid.shape and scores.max() == 0.5
    smap = SemanticMap()
    smap.map[:] = request_.map.channels
    smap.grid = request_.map.grid
    bounds = (request_.pose[0] - 5, request_.pose[1] - 5, request_.pose[0] + 5, request_.pose[1] + 5)
    plain = SemanticMapPanel(bounds, 300, 300).draw(smap, np.zeros((0, 3)))
    shown = SemanticMapPanel(bounds, 300, 300).draw(smap, np.zeros((0, 3)), scores=scores)
    changed = np.any(plain != shown, axis=2)
    assert changed.any() and changed.mean() < 0.05  # only where the rule scored cells
    assert ModularNavigator(make_agent("frontier").source).goal_scores is None
