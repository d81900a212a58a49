"""The learner: policy view and goals, n-step folding, SAC, replay, policy files, the decision-level
environment and the trainer (tiny runs on real apartments), and the research tools that read runs.
SAC's TD target and updates are unit-tested in test_sac.py, the recipes in test_recipes.py, the
shipped policies' actions in test_policy_actions.py."""

from __future__ import annotations

import csv
import dataclasses
import json

import numpy as np
import pytest
import torch

import mjmultion
from mjmultion import catalog
from mjmultion.agents import make_agent
from mjmultion.agents.base import GoalRequest, MapSnapshot
from mjmultion.agents.decision import DecisionEnv
from mjmultion.agents.learned import PolicyError, load_policy, save_policy
from mjmultion.agents.replay import NStep, ReplayBuffer, read_chunk
from mjmultion.agents.sac import SAC, SACConfig
from mjmultion.agents.training import TrainConfig, Trainer, TrainingError, train
from mjmultion.agents.view import GoalDecoder, ViewConfig, policy_view
from mjmultion.geometry import GridSpec
from mjmultion.mapping.semantic_map import EXPLORED, NUM_CHANNELS, OBSTACLES
from mjmultion.runner import run_episode

TRAIN_SCENE = "Bramley"
SMALL = SACConfig(view_size=24, hidden_dim=16)  # networks for tests that need any trained-looking file
# a tiny training run: the recipe's oracle prior for 3 decisions, one environment in this process, episodes
# of 10 steps (one decision each), tiny networks and batches
TINY = dict(workers=0, prior_decisions=3, batch_size=4, eval_episodes=1, max_steps=10, checkpoint_minutes=100.0,
            ks=(2,), fresh=0.0, view_size=24, hidden_dim=16)


pytestmark = pytest.mark.usefixtures("one_torch_thread")  # tests/conftest.py


def _request(channels, pose=(0.0, 0.0, 0.0), m=680) -> GoalRequest:
    grid = GridSpec(-m // 2 * 0.05, -m // 2 * 0.05, m, m, 0.05)
    return GoalRequest(MapSnapshot(channels, grid), np.asarray(pose, float), ("bed",), (), catalog.multi_hot(["bed"]),
                       0, 0, 0.0)


def test_policy_view_pools_the_local_window_and_the_whole_map():
    ch = np.zeros((NUM_CHANNELS, 680, 680), np.uint8)
    ch[OBSTACLES, 340 + 100, 340 - 60] = 1  # 5 m up, 3 m left of the robot, inside the 12 m window
    ch[EXPLORED, 5, 670] = 1  # a far corner: only in the whole-map stack
    view = policy_view(_request(ch).map, (0.0, 0.0, 0.0), ViewConfig(size=48))
    assert view.shape == (2 * NUM_CHANNELS, 48, 48) and view.dtype == np.uint8
    r, c = np.argwhere(view[OBSTACLES])[0]
    assert (r, c) == ((120 + 100) // 5, (120 - 60) // 5)  # window origin 340 - 120, pooled by 5
    assert not view[EXPLORED].any() and view[NUM_CHANNELS + EXPLORED].sum() == 1
    assert view[NUM_CHANNELS + OBSTACLES].sum() == 1
    moved = policy_view(_request(ch).map, (1.0, 0.0, 0.0), ViewConfig(size=48))  # 1 m right: the window follows
    assert tuple(np.argwhere(moved[OBSTACLES])[0]) == ((120 + 100) // 5, (120 - 80) // 5)
    with pytest.raises(ValueError, match="multiple"):
        ViewConfig(size=50)
    with pytest.raises(TypeError, match="goal"):
        ViewConfig(goal="frontier")  # one goal parameterisation, the paper's point


def test_the_decoder_puts_the_point_in_the_local_window_and_back():
    req = _request(np.zeros((NUM_CHANNELS, 680, 680), np.uint8))
    point = GoalDecoder(ViewConfig())
    assert tuple(np.argwhere(point.decode([-1.0, -1.0], req))[0]) == (220, 220)
    assert tuple(np.argwhere(point.decode([1.0, 1.0], req))[0]) == (459, 459)
    goal = point.decode([0.5, -0.25], req)
    assert goal.sum() == 1 and np.array_equal(point.decode(point.encode(goal, req), req), goal)
    far = np.zeros_like(goal)
    far[340, 660] = True  # 16 m to the right: beyond the window, brought to its edge
    assert np.allclose(point.encode(far, req), [1.0, 0.0], atol=0.01)
    for bad in ([1.5, 0.0], [np.nan, 0.0], [0.0]):
        with pytest.raises(ValueError, match="2 finite numbers"):
            point.decode(bad, req)
    with pytest.raises(ValueError, match="empty goal"):
        point.encode(np.zeros_like(goal), req)


def test_n_step_folding_discounts_by_steps_and_stops_at_a_real_end():
    g = 0.9
    fold = NStep(n=2, gamma=g)
    v = np.zeros((1, 1, 1), np.uint8)
    t = np.zeros(16, np.float32)
    assert fold.push(v, t, [0, 0], 1.0, 25, v, t, False, False) == []
    (_, _, _, ret, steps, terminated, nv, _), = fold.push(v, t, [0, 0], 2.0, 50, v + 1, t, False, False)
    assert ret == pytest.approx(1.0 + g * 2.0) and steps == 75 and terminated == 0.0 and nv.max() == 1
    out = fold.push(v, t, [0, 0], 4.0, 25, v + 2, t, True, False)  # terminated: flush, no bootstrap
    assert [o[3] for o in out] == pytest.approx([2.0 + g ** 2 * 4.0, 4.0]) and [o[4] for o in out] == [75, 25]
    assert [o[5] for o in out] == [1.0, 1.0]
    fold = NStep(n=3, gamma=g)
    out = fold.push(v, t, [0, 0], 1.0, 10, v, t, False, True)  # truncated: flushed, bootstrapped
    assert out[0][4] == 10 and out[0][5] == 0.0


def test_sac_learns_a_one_step_bandit():
    """Reward -|a - a*|^2, every transition terminal: the critic fits it and the actor's mean moves to a*."""
    cfg = SACConfig(arch="paper", in_channels=2, view_size=10, hidden_dim=32, batch_size=32, pad=1, lr=5e-3,
                    actor_update_every=1)
    sac = SAC(cfg, seed=0)
    rng = np.random.default_rng(0)
    best = np.array([0.6, -0.4])
    buf = ReplayBuffer((2, 10, 10), capacity=2000)
    for _ in range(2000):
        a = rng.uniform(-1, 1, 2)
        v = np.zeros((2, 10, 10), np.uint8)
        buf.add(v, np.zeros(16), a, -float(np.sum((a - best) ** 2)), 25, True, v, np.zeros(16))
    first = sac.update(buf.sample(32, rng))["critic_loss"]
    for _ in range(100):
        out = sac.update(buf.sample(32, rng))
    mean = sac.act(np.zeros((1, 2, 10, 10), np.uint8), np.zeros((1, 16)), sample=False)[0]
    assert out["critic_loss"] < 0.2 * first
    assert np.abs(mean - best).max() < 0.2


def test_random_shift_crops_the_edge_padded_view_at_the_drawn_offset():
    from mjmultion.agents.sac import random_shift

    rng = np.random.default_rng(0)
    views = (rng.random((9, 10, 12, 3)) < 0.5).astype(np.uint8)
    out = random_shift(views, 2, np.random.default_rng(1))
    off = np.random.default_rng(1).integers(0, 5, (9, 2))  # the same draw
    padded = np.pad(views, ((0, 0), (2, 2), (2, 2), (0, 0)), mode="edge")
    for i in range(9):
        assert np.array_equal(out[i], padded[i, off[i, 0]:off[i, 0] + 10, off[i, 1]:off[i, 1] + 12])
    assert out.dtype == np.float32 and not np.array_equal(out, views)
    assert np.array_equal(random_shift(views, 0, rng), views)


def test_the_log_std_bound_caps_the_actors_spread():
    """DrQ's soft bound: with a high end of 0 the std before the tanh stays <= 1 however large the MLP's output."""
    cfg = SACConfig(arch="paper", in_channels=2, view_size=10, hidden_dim=64, log_std_bounds=(-10.0, 0.0))
    sac = SAC(cfg, seed=0)
    with torch.no_grad():
        sac.actor.mlp[-1].bias.fill_(50.0)  # the raw log-std far above any bound
        _, std = sac.actor(sac.conv(torch.zeros(3, 2, 10, 10)), torch.zeros(3, 16))
    assert torch.all(std <= 1.0) and torch.all(std > 0.99)
    assert TrainConfig(log_std_max=0.0).sac().log_std_bounds == (-10.0, 0.0)
    for bad in (-10.0, float("nan")):
        with pytest.raises(ValueError, match="log_std_bounds must be"):
            TrainConfig(log_std_max=bad).validate()


def test_the_process_bonus_is_sams_and_a_number():
    TrainConfig(process_bonus=0.0).validate()
    with pytest.raises(ValueError, match="msemexp has none"):
        TrainConfig(agent="msemexp", process_bonus=0.0).validate()
    with pytest.raises(ValueError, match="process_bonus must be"):
        TrainConfig(process_bonus=-1.0).validate()


def test_replay_buffer_budget_wraps_and_round_trips():
    per = 2 * 4 * 8 * 8 + 2 * 16 * 4 + 2 * 4 + 3 * 4  # two views, two targets, the action, reward, steps, terminated
    buf = ReplayBuffer((4, 8, 8), capacity=10 ** 6, budget=5 * per)
    assert buf.capacity == 5
    for i in range(7):
        v = np.full((4, 8, 8), i % 2, np.uint8)
        buf.add(v, np.zeros(16), [i, 0], float(i), 25, i == 6, v, np.zeros(16))
    assert buf.size == 5 and sorted(buf.reward[:, 0]) == [2, 3, 4, 5, 6]
    assert buf.terminated[:, 0].sum() == 1 and set(buf.steps[:, 0]) == {25}
    batch = buf.sample(3, np.random.default_rng(0))
    assert batch["view"].shape == (3, 8, 8, 4) and batch["reward"].shape == (3, 1) and batch["steps"].shape == (3, 1)
    with pytest.raises(ValueError, match="holds no transition"):
        ReplayBuffer((4, 8, 8), budget=10)


def test_policy_files_round_trip_and_bad_files_are_refused(tmp_path):
    sac = SAC(SMALL, seed=1)
    path = save_policy(tmp_path / "sam.pt", sac, "sam", ViewConfig(size=24))
    policy = load_policy(path, "sam")
    view = np.random.default_rng(0).integers(0, 2, (40, 24, 24)).astype(np.uint8)
    t = catalog.multi_hot(["bed", "tv"])
    assert np.allclose(policy.act(view, t), sac.act(view[None], t[None], sample=False)[0], atol=1e-6)
    assert path.stat().st_size < 20 * 2 ** 20
    with pytest.raises(PolicyError, match="missing.pt does not exist"):
        load_policy(tmp_path / "missing.pt", "sam")
    cut = tmp_path / "cut.pt"
    cut.write_bytes(path.read_bytes()[:5000])
    with pytest.raises(PolicyError, match="cut.pt cannot be read"):
        load_policy(cut, "sam")
    with pytest.raises(PolicyError, match="holds a 'sam' policy, not a 'psm' one"):
        load_policy(path, "psm")
    from mjmultion.mapping import MapConfig

    with pytest.raises(PolicyError, match="map layout"):
        load_policy(path, "sam", MapConfig(size=480))
    torch.save({"sac": {}}, tmp_path / "ckpt.pt")
    with pytest.raises(PolicyError, match="not a mjmultion-policy file"):
        load_policy(tmp_path / "ckpt.pt", "sam")
    with pytest.raises(PolicyError, match="psm.pt does not exist"):
        make_agent("psm", policy=tmp_path / "psm.pt")


def test_a_learned_agent_runs_an_evaluation_episode(tmp_path):
    path = save_policy(tmp_path / "sam.pt", SAC(SMALL, seed=2), "sam", ViewConfig(size=24))
    env = mjmultion.load("Alderbrook", k=2, episode=0, max_steps=30)
    result, traj = run_episode(env, make_agent("sam", seed=0, policy=path))
    assert result.timesteps == 30 or result.success
    env2 = mjmultion.load("Alderbrook", k=2, episode=0, max_steps=30)
    _, traj2 = run_episode(env2, make_agent("sam", seed=0, policy=path))
    assert traj.actions == traj2.actions  # deterministic in evaluation mode


def test_decision_env_runs_whole_decisions_and_adds_up():
    env = DecisionEnv([TRAIN_SCENE], ks=(2,), seed=3, max_steps=80, teacher="frontier")
    obs, info = env.reset()
    assert env.observation_space.contains(obs) and info["k"] == 2
    steps, total, rewards = 0, 0.0, []
    while True:
        obs, r, term, trunc, info = env.step(env.teacher_action())
        assert env.observation_space.contains(obs)
        steps += info["steps"]
        total += r
        rewards.append(r)
        if term or trunc:
            break
    assert steps == info["timesteps"] and (trunc == (steps == 80)) and term != trunc
    assert len(rewards) > 2
    with pytest.raises(RuntimeError, match="call reset"):
        env.step(np.zeros(2, np.float32))
    with pytest.raises(ValueError, match="unknown reward"):
        DecisionEnv([TRAIN_SCENE], reward="dense")
    with pytest.raises(ValueError, match="unknown teacher"):
        DecisionEnv([TRAIN_SCENE], teacher="human")
    env.close()


def _ground_truth_dtg(env: DecisionEnv) -> dict:
    """The remaining classes' distances from the robot's pose now, from the scene's geodesics."""
    task = env.env.task
    x, y, _ = task._base.pose()
    return {c: task.geo.dtg(c, x, y) for c in task.state.remaining}


@pytest.mark.slow  # whole episodes of decisions (10-30 s beside other work); CI runs -m slow
def test_the_decision_bonus_is_paid_once_per_decision_from_real_distances():
    """bonus_per="decision": the same decisions earn the no-bonus reward plus alpha * n / N, with n and N
    counted from ground-truth distances at the decision's start and end."""
    kw = dict(ks=(3,), seed=3, max_steps=50, teacher="frontier")
    per_decision = DecisionEnv([TRAIN_SCENE], bonus_per="decision", **kw)
    without = DecisionEnv([TRAIN_SCENE], process_bonus=0.0, **kw)
    per_decision.reset(), without.reset()
    start, paid = _ground_truth_dtg(per_decision), 0
    while True:
        action = per_decision.teacher_action()
        assert np.array_equal(action, without.teacher_action())  # the same episode, decision for decision
        _, r, term, trunc, _ = per_decision.step(action)
        _, r0, term0, trunc0, _ = without.step(action)
        end = _ground_truth_dtg(per_decision)
        n = sum(c not in end or start[c] - end[c] > 1e-9 for c in start)
        assert r - r0 == pytest.approx(0.1 * n / len(start))
        paid += n > 0
        assert (term, trunc) == (term0, trunc0)
        if term or trunc:
            break
        start = end
    assert paid > 1
    with pytest.raises(ValueError, match="unknown bonus_per"):
        DecisionEnv([TRAIN_SCENE], bonus_per="episode")
    with pytest.raises(ValueError, match="psm's reward has none"):
        DecisionEnv([TRAIN_SCENE], reward="psm", bonus_per="decision")
    with pytest.raises(ValueError, match="msemexp.s reward has none"):
        TrainConfig(agent="msemexp", bonus_per="decision").validate()
    per_decision.close(), without.close()


def test_the_decision_env_is_registered_with_gymnasium():
    import gymnasium

    env = gymnasium.make("MjMultiON-Decision-v0", scenes=[TRAIN_SCENE], ks=(2,), seed=5, max_steps=30)
    obs, _ = env.reset()
    assert obs["map"].shape == (40, 48, 48)
    obs, r, term, trunc, info = env.step(env.action_space.sample())
    assert info["steps"] >= 1 and isinstance(r, float)
    env.close()


def test_psm_decisions_encode_only_the_current_class():
    env = DecisionEnv([TRAIN_SCENE], ks=(3,), reward="psm", seed=4, max_steps=40)
    obs, _ = env.reset()
    assert obs["targets"].sum() == 1.0
    sam = DecisionEnv([TRAIN_SCENE], ks=(3,), reward="sam", seed=4, max_steps=40)
    assert sam.reset()[0]["targets"].sum() == 3.0
    env.close()
    sam.close()


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    """(run directory, config, counts) of one tiny run of 6 decisions (3 of the oracle's prior data,
    then the policy's), evaluated at its end; tests that change it work on a copy."""
    out = tmp_path_factory.mktemp("tiny") / "run"
    cfg = TrainConfig(**TINY)
    return out, cfg, train(out, cfg, steps=6, progress=False, device="cpu")


def test_a_tiny_training_run_writes_its_checkpoint_policy_replay_and_logs(tiny_run, tmp_path):
    out, cfg, counts = tiny_run
    assert counts["decisions"] == 6 and counts["updates"] > 0 and counts["episodes"] >= 1
    for name in ("config.json", "checkpoint.pt", "policy.pt", "scalars.csv"):
        assert (out / name).is_file(), name
    assert list(out.glob("events.out.tfevents.*"))
    tags = {row["tag"] for row in csv.DictReader(open(out / "scalars.csv"))}
    assert {"losses/critic_loss", "eval/success", "eval/g_spl", "charts/decisions_per_hour"} <= tags
    assert json.loads((out / "config.json").read_text()) == cfg.to_dict()
    policy = load_policy(out / "policy.pt", "sam")
    assert policy.meta["decisions"] == 6 and policy.meta["config"] == cfg.to_dict() and policy.meta["device"] == "cpu"
    # the prior phase's transitions (the oracle's actions) in a chunk of their own, the policy's in another
    prior, online = (read_chunk(out / "replay" / f"{name}_00000.npz") for name in ("prior", "online"))
    for chunk in (prior, online):
        assert len(chunk["view"]) == len(chunk["steps"]) > 0 and chunk["view"].max() == 1
        assert set(np.unique(chunk["terminated"])) <= {0.0, 1.0} and chunk["steps"].min() >= 1
        assert np.abs(chunk["action"]).max() <= 1.0
    assert len(prior["view"]) == 3 and len(np.unique(prior["action"], axis=0)) > 1  # 10 steps: each one episode
    # the curves and the table of runs read what the run logged
    plot = _tool("plot_training")
    assert plot.main([str(out), "--out", str(tmp_path / "c.png"), "--table", str(tmp_path / "t.md")]) == 0
    import cv2

    assert cv2.imread(str(tmp_path / "c.png")).shape[1] > 800
    row = (tmp_path / "t.md").read_text().splitlines()[2]
    assert row.startswith("| run | sam |") and "| 6 |" in row and "view_size=24" in row
    # --x decisions / env_steps: the same curves against the decisions (env steps) each point was logged at
    logged = [r for r in csv.DictReader(open(out / "scalars.csv")) if r["tag"] == "losses/critic_loss"]
    assert plot.read_scalars(out, "decisions")["losses/critic_loss"][0] == [float(r["decisions"]) for r in logged]
    assert plot.read_scalars(out)["losses/critic_loss"][0] == [float(r["train_hours"]) for r in logged]
    assert plot.read_scalars(out, "env_steps")["losses/critic_loss"][0] == [float(r["env_steps"]) for r in logged]


@pytest.mark.slow  # a second training run (10-30 s beside other work); CI runs -m slow
def test_a_tiny_run_resumes_with_its_counts_and_refuses_another_config(tiny_run, tmp_path):
    import shutil

    src, cfg, counts = tiny_run
    out = tmp_path / "run"
    shutil.copytree(src, out)
    # held-out evaluations follow the training time across resumes: a run whose last evaluation lies
    # more than eval_minutes of training back evaluates at its first decision after a resume
    trainer = Trainer(out, cfg, resume=True, device="cpu")
    assert {k: trainer.count[k] for k in counts} == counts
    assert trainer.count["eval_seconds"] == trainer.count["train_seconds"]  # the last sitting ended with one
    assert trainer.prior.size + trainer.online.size == sum(len(read_chunk(p)["view"])
                                                           for p in (out / "replay").glob("*.npz"))
    assert trainer.prior.size >= cfg.batch_size // 2 and len(trainer._sample()["view"]) == cfg.batch_size
    trainer.count["eval_seconds"] -= cfg.eval_minutes * 60 + 1
    again = trainer.run(steps=8, progress=False)
    assert again["decisions"] == 8 and again["updates"] > counts["updates"] and again["starts"] == 2
    evals = [int(r["decisions"]) for r in csv.DictReader(open(out / "scalars.csv")) if r["tag"] == "eval/success"]
    assert evals == [6, 7, 8]
    # a budget of low-level steps: the run stops at the first decision that reaches it
    last = train(out, cfg, env_steps=again["env_steps"] + 1, resume=True, progress=False, device="cpu")
    assert last["decisions"] == 9 and last["env_steps"] >= again["env_steps"] + 1
    with pytest.raises(TrainingError, match="another config.*n_step=1 \\(run: 3\\)"):
        Trainer(out, dataclasses.replace(cfg, n_step=1), resume=True)
    with pytest.raises(TrainingError, match="already holds a run"):
        Trainer(out, cfg)
    with pytest.raises(TrainingError, match="nothing to resume"):
        Trainer(tmp_path / "empty", cfg, resume=True)
    old = tmp_path / "old"  # a run of an earlier version with an option this one dropped
    old.mkdir()
    (old / "config.json").write_text(json.dumps({**cfg.to_dict(), "goal": "blob"}))
    with pytest.raises(TrainingError, match="earlier version.*goal='blob'"):
        Trainer(old, cfg, resume=True)


def test_reward_scale_scales_the_stored_rewards_and_the_entropy_target_reaches_sac(tiny_run, tmp_path):
    """The same prior decisions (the oracle's, the same episodes) stored with rewards scaled by 0.5."""
    src, cfg, _ = tiny_run
    train(tmp_path / "b", dataclasses.replace(cfg, reward_scale=0.5, eval_episodes=0), steps=2, progress=False,
          device="cpu")
    a, b = (read_chunk(d / "replay" / "prior_00000.npz") for d in (src, tmp_path / "b"))
    n = len(b["view"])
    assert n >= 1 and np.array_equal(a["action"][:n], b["action"]) and np.array_equal(a["steps"][:n], b["steps"])
    assert np.abs(a["reward"][:n]).max() > 0 and np.allclose(b["reward"], 0.5 * a["reward"][:n])
    assert SAC(dataclasses.replace(cfg, target_entropy=-4.0).sac()).target_entropy == -4.0
    assert SAC(cfg.sac()).target_entropy == -2.0


def test_a_nan_loss_stops_the_run_naming_the_checkpoint(tmp_path, monkeypatch):
    cfg = TrainConfig(**{**TINY, "eval_episodes": 0})
    trainer = Trainer(tmp_path / "run", cfg)
    monkeypatch.setattr(trainer.sac, "update", lambda batch: {"critic_loss": float("nan")})
    with pytest.raises(TrainingError, match="critic_loss is nan at update 1 .*last good checkpoint is none"):
        trainer.run(steps=40, progress=False)


def test_evaluate_records_the_policy_files_and_refuses_another_under_the_same_name(tmp_path):
    from mjmultion.evaluation.evaluate import evaluate
    from mjmultion.evaluation.store import EvaluationError

    a = save_policy(tmp_path / "a.pt", SAC(SMALL, seed=1), "sam", ViewConfig(size=24))
    b = save_policy(tmp_path / "b.pt", SAC(SMALL, seed=2), "sam", ViewConfig(size=24))
    out = tmp_path / "eval"
    kw = dict(ks=[2], split="test", scenes=["Alderbrook"], episodes_per_scene=1, max_steps=15, progress=False)
    summary = evaluate(out, ["sam"], policies={"sam": str(a)}, **kw)
    assert [s["episodes"] for s in summary["sam"].values()] == [1]
    recorded = json.loads((out / "config.json").read_text())["policies"]["sam"]
    assert recorded["path"] == str(a) and len(recorded["sha256"]) == 16
    # a file inside the repository is recorded relative to it, so that another clone names the same file
    from mjmultion.agents.learned import default_policy_path
    from mjmultion.evaluation.evaluate import recorded_path

    assert recorded_path(default_policy_path("sam")) == "assets/policies/sam.pt"
    with pytest.raises(EvaluationError, match="another policy"):
        evaluate(out, ["sam"], policies={"sam": str(b)}, **kw)
    with pytest.raises(EvaluationError, match="nope.pt does not exist"):
        evaluate(tmp_path / "eval2", ["sam"], policies={"sam": str(tmp_path / "nope.pt")}, **kw)
    with pytest.raises(EvaluationError, match="frontier acts from no file"):
        evaluate(tmp_path / "eval3", ["frontier"], policies={"frontier": str(a)}, **kw)


def test_an_interrupt_writes_a_checkpoint_first(tmp_path, monkeypatch):
    cfg = TrainConfig(**{**TINY, "eval_episodes": 0})
    trainer = Trainer(tmp_path / "run", cfg)
    real, calls = trainer.sac.update, []

    def update(batch):
        calls.append(1)
        if len(calls) == 2:
            raise KeyboardInterrupt
        return real(batch)

    monkeypatch.setattr(trainer.sac, "update", update)
    with pytest.raises(KeyboardInterrupt):
        trainer.run(steps=100, progress=False)
    state = torch.load(tmp_path / "run" / "checkpoint.pt", weights_only=False)
    assert state["count"]["updates"] == 1 and state["count"]["decisions"] >= 2
    resumed = Trainer(tmp_path / "run", cfg, resume=True)
    assert resumed.count["decisions"] == state["count"]["decisions"] and resumed.prior.size > 0


def test_train_command_refuses_bad_input_and_removed_options(tmp_path, capsys):
    from mjmultion.commands.train import main

    def refused(*args) -> str:
        assert main(["--out", str(tmp_path / "r"), *args]) == 2
        return capsys.readouterr().err

    for budget in (["--steps", "0"], ["--env-steps", "-5"]):
        with pytest.raises(SystemExit):
            main(["--out", str(tmp_path / "r"), *budget])
        assert "must be positive" in capsys.readouterr().err
    assert "prior_decisions >= 1" in refused("--steps", "5", "--prior-decisions", "0")
    assert "nothing to resume" in refused("--steps", "5", "--out", str(tmp_path / "none"), "--resume")
    assert "reward_scale must be a positive number" in refused("--steps", "5", "--reward-scale", "0")
    assert "psm's reward has none" in refused("--agent", "psm", "--bonus-per", "decision", "--steps", "5")
    for flag in ("--goal", "--reach", "--anchor-weight", "--bc-weight", "--aux-weight", "--label-every",
                 "--pretrain-epochs", "--prior-utd", "--shift-actions", "--centre"):
        with pytest.raises(SystemExit):
            main(["--out", str(tmp_path / "r"), flag, "1"])
        assert "unrecognized arguments" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["--agent", "dqn", "--out", str(tmp_path / "r")])
    assert "invalid choice: 'dqn'" in capsys.readouterr().err
    assert not (tmp_path / "r").exists()  # nothing written for a refused run


# the second shipped set's SAM (blob goals), replaced by the point-goal SAM
PREVIOUS_SAM = "previous/sam_c58d415b9e3b9753"


def test_the_shipped_policies_load_and_share_everything_but_the_reward():
    from mjmultion.agents.learned import POLICY_DIR, default_policy_path

    docs = {}
    for agent in ("sam", "psm", "msemexp"):
        path = default_policy_path(agent)
        assert path.is_file() and path.stat().st_size <= 20 * 2 ** 20
        policy = load_policy(path, agent)
        docs[agent] = json.loads(path.with_suffix(".json").read_text())
        assert docs[agent]["agent"] == agent and policy.meta["decisions"] == docs[agent]["trained"]["decisions"]
        assert docs[agent]["config"]["goal"] == "point"  # the paper's goal, the only one this version decodes
    # the paper's claim is that the reward makes the difference: same settings, seed and budget.
    # bonus_per is part of SAM's reward (where its n / N is paid); PSM and M-SemExp have no n / N.
    reward_keys = {"agent", "bonus_per"}
    configs = [{k: v for k, v in d["config"].items() if k not in reward_keys} for d in docs.values()]
    assert configs[0] == configs[1] == configs[2]
    # one budget in env steps, the previous SAM's 93,595 (a point goal's decisions differ in length
    # by agent): each run stopped at the first decision that reached it
    budget = json.loads((POLICY_DIR / f"{PREVIOUS_SAM}.json").read_text())["trained"]["env_steps"]
    assert all(budget <= d["trained"]["env_steps"] < budget + 100 for d in docs.values())
    assert sorted(p.stem for p in POLICY_DIR.glob("*.pt")) == ["msemexp", "psm", "sam"]  # what the README uses


def test_the_shipped_sam_is_the_previous_sams_recipe_with_the_papers_goal():
    """assets/policies/sam.pt: the previous shipped SAM's config but for the paper's point goal, given
    the previous SAM's env steps as its budget; loaded with make_agent("sam", policy=...)."""
    from mjmultion.agents.learned import POLICY_DIR

    path = POLICY_DIR / "sam.pt"
    doc, sam = (json.loads((POLICY_DIR / f"{n}.json").read_text()) for n in ("sam", PREVIOUS_SAM))
    agent = make_agent("sam", seed=0, policy=path)
    assert agent.source.policy.meta["decisions"] == doc["trained"]["decisions"]
    changed = {k: (sam["config"][k], v) for k, v in doc["config"].items()
               if k in sam["config"] and sam["config"][k] != v}  # options added since it shipped were off
    assert changed == {"goal": ("blob", "point")} and doc["run"] == "sam_point"
    assert sam["trained"]["env_steps"] <= doc["trained"]["env_steps"] < sam["trained"]["env_steps"] + 100


def test_make_agent_loads_the_shipped_sam_policy_and_acts_with_it():
    from mjmultion.agents.learned import default_policy_path

    env = mjmultion.load("Alderbrook", k=2, episode=1, max_steps=26)
    agent = make_agent("sam", seed=0)
    assert agent.source.policy.path.resolve() == default_policy_path("sam").resolve()
    result, traj = run_episode(env, agent)
    assert len(traj.actions) == result.timesteps <= 26
    assert agent.source.policy.meta["updates"] >= 1000  # a trained actor, not networks as initialised


def _tool(name: str):
    """A command's module: mjmultion.commands.NAME (ablations: the compare command's), or tools/NAME.py."""
    import importlib
    import importlib.util
    from pathlib import Path

    try:
        module = importlib.import_module(f"mjmultion.commands.{ {'ablations': 'compare'}.get(name, name)}")
        if hasattr(module, "main"):
            return module
    except ImportError:
        pass
    spec = importlib.util.spec_from_file_location(name, Path(__file__).resolve().parents[1] / "tools" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_ablation_table_pairs_each_run_with_the_baseline_on_the_same_episodes(tmp_path):
    ablations = _tool("ablations")
    run = tmp_path / "runs" / "sam_reach33"
    run.mkdir(parents=True)
    (run / "config.json").write_text(json.dumps({**TrainConfig().to_dict(), "goal": "residual", "reach": 0.33}))
    (run / "scalars.csv").write_text("wall_time,train_hours,decisions,env_steps,tag,value\n1,0.5,3000,50000,x,1\n")
    ev = tmp_path / "val"
    ev.mkdir()
    (ev / "config.json").write_text(json.dumps({"policies": {"sam": {"path": str(run / "policy.pt")}}}))
    head = "agent,k,scene,episode,success,g_spl,error\n"
    lines = [f"frontier,{k},S,{i},1,0.4,\n" for k in (2, 3) for i in range(3)]
    lines += [f"sam,{k},S,{i},1,{0.5 + 0.01 * i},\n" for k in (2, 3) for i in range(3)]
    lines += ["sam,2,S,9,0,0.0,\n", "sam,3,S,5,,,RuntimeError: boom\n"]  # unpaired; an error row is left out
    (ev / "episodes.csv").write_text(head + "".join(lines))
    reference = {**TrainConfig().to_dict(), "goal": "residual"}
    text = ablations.table([ev], "frontier", reference)
    row = next(line for line in text.splitlines() if line.startswith("| sam_reach33"))
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[1] == "reach=0.33" and cells[2] == "3000" and cells[3] == "7"
    assert cells[-1] == "6" and cells[-2] == "+11.0 ± 0.4"  # 10, 11, 12 twice: mean 11, s.d. 0.89, s.e. 0.37
    torch.save({"meta": {"decisions": 3012}}, run / "policy.pt")  # the count the policy was written at wins
    row = next(line for line in ablations.table([ev], "frontier", reference).splitlines()
               if line.startswith("| sam_reach33"))
    assert [c.strip() for c in row.strip("|").split("|")][2] == "3012"
    row = next(line for line in ablations.table([ev], "frontier", reference, episodes=(1, 2)).splitlines()
               if line.startswith("| sam_reach33"))
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[3] == "4" and cells[-1] == "4" and cells[-2] == "+11.5 ± 0.3"  # episodes 1 and 2 only: 11, 12
    text = ablations.table([ev], "frontier", reference, k=3)  # --k 3: the 3-ON episodes only, one k's columns
    row = next(line for line in text.splitlines() if line.startswith("| sam_reach33"))
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert "G-SPL 3-ON" in text and "2-ON" not in text
    assert cells[3] == "3" and cells[-1] == "3" and cells[-2] == "+11.0 ± 0.6"  # 10, 11, 12: s.d. 1, s.e. 0.58
    with pytest.raises(SystemExit, match="no agent named 'frontier'"):
        ablations.table([ev], "frontier", reference, k=4)  # nothing ran 4-ON
    assert ablations.episode_range("2-3") == (2, 3) and ablations.episode_range("4") == (4, 4)
    for bad in ("3-2", "-1", "a-b", ""):
        with pytest.raises(SystemExit):
            ablations.main([str(ev), "--episodes", bad])
    with open(ev / "episodes.csv", "a") as f:  # a paired agent (--pair sam:psm) is named by its run and its leader
        f.write("".join(f"psm@sam,{k},S,{i},1,0.3,\n" for k in (2, 3) for i in range(3)))
    row = next(line for line in ablations.table([ev], "frontier", reference).splitlines() if "order" in line)
    assert row.startswith("| psm (in sam_reach33's order) | - | - | 6 |") and "-10.0 ± 0.0" in row
    more = tmp_path / "val_more"  # the same run's other episodes elsewhere: one row over both
    more.mkdir()
    (more / "config.json").write_text((ev / "config.json").read_text())
    (more / "episodes.csv").write_text(head + "sam,2,S,3,1,0.5,\nsam,2,S,0,0,0.0,\n")
    text = ablations.table([ev, more], "frontier", reference)
    assert text.count("| sam_reach33 |") == 1
    row = next(line for line in text.splitlines() if line.startswith("| sam_reach33"))
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[3] == "8" and cells[-2] == "+11.0 ± 0.4"  # episode 3 added; episode 0 stays the first directory's
    with pytest.raises(SystemExit, match="no agent named 'oracle'"):
        ablations.table([ev], "oracle", reference)
    with pytest.raises(SystemExit, match="not an evaluation directory"):
        ablations.table([tmp_path / "runs"], "frontier", reference)


def test_the_breakdown_splits_a_paired_g_spl_difference_by_path_length_and_find(tmp_path):
    breakdown = _tool("breakdown")
    head = "agent,k,scene,episode,success,g,g_spl,found_order,found_steps,extra,error\n"

    def row(agent, i, g_spl, steps, order):
        found = json.dumps(dict(zip(order, steps))).replace('"', '""')
        extra = json.dumps({"g_order": ["a", "b"], "collisions": i}).replace('"', '""')
        order = json.dumps(order).replace('"', '""')
        return f'{agent},2,S,{i},1,{2.0 + i},{g_spl},"{order}","{found}","{extra}",\n'

    lines = [row("x", i, 0.5 + 0.1 * (i % 3), [10, 30], ["a", "b"]) for i in range(6)]
    lines += [row("y", i, 0.5, [20, 30], ["b", "a"]) for i in range(6)]
    lines += ["y,2,S,9,,,,,,,RuntimeError: boom\n"]  # an error row is left out
    ev = tmp_path / "ev"
    ev.mkdir()
    (ev / "episodes.csv").write_text(head + "".join(lines))
    text = breakdown.breakdown(breakdown.read_episodes(ev, "x"), breakdown.read_episodes(ev, "y"), ("x", "y"))
    assert text.startswith("6 paired episodes; G-SPL of x minus y: +10.0 ± 3.7 points")  # 0, 10, 20 twice
    assert "| short: 2.0-3.0 | 2 | +5.0 ± 5.0 |" in text and "| long: 6.0-7.0 | 2 | +15.0 ± 5.0 |" in text
    assert "| first | 6 | 10.0 | 20.0 | -10.0 ± 0.0 |" in text  # x finds a at 10, y b at 20; both the other at 30
    assert "| 2 (after 1) | 6 | 20.0 | 10.0 | +10.0 ± 0.0 |" in text
    assert "| x | 100% | 2.5 |" in text and "| y | 0% | 2.5 |" in text
    with pytest.raises(SystemExit, match="no agent 'z' in .*; it has x, y"):
        breakdown.read_episodes(ev, "z")
    with pytest.raises(SystemExit, match="share 0 episodes"):
        breakdown.breakdown(breakdown.read_episodes(ev, "x"), breakdown.read_episodes(ev, "x", k=3), ("x", "x"))
    for bad in ("nodir", ":x", f"{ev}:"):
        with pytest.raises(SystemExit):
            breakdown.main([bad, f"{ev}:y"])
    # the shipped evaluation: the overall difference is the ablation table's paired one on the same episodes
    from pathlib import Path

    docs = Path(__file__).resolve().parents[1] / "docs" / "eval"
    a, b = breakdown.read_episodes(docs, "sam", k=2), breakdown.read_episodes(docs, "frontier", k=2)
    mean, se, n = _tool("ablations").paired({k: {"g_spl": float(r["g_spl"])} for k, r in a.items()},
                                             {k: {"g_spl": float(r["g_spl"])} for k, r in b.items()})
    first = breakdown.breakdown(a, b, ("sam", "frontier")).splitlines()[0]
    assert first == f"{n} paired episodes; G-SPL of sam minus frontier: {mean:+.1f} ± {se:.1f} points" and n == 200


def test_a_replaced_shipped_policy_keeps_its_name_and_settings_in_the_ablation_table(tmp_path):
    """ship_policy.py keeps the .json of the policy it replaces; an evaluation that ran the old file
    (its recorded sha256) is then named for it, not for the policy shipped now."""
    from mjmultion.agents.learned import policy_sha

    ship, ablations = _tool("ship_policy"), _tool("ablations")
    shipped = tmp_path / "policies"
    shipped.mkdir()
    dest = shipped / "sam.pt"

    def doc(decisions, goal):
        return json.dumps({"agent": "sam", "config": {**TrainConfig().to_dict(), "goal": goal},
                           "trained": {"decisions": decisions}})

    dest.write_bytes(b"old policy")
    (shipped / "sam.json").write_text(doc(3000, "residual"))
    old = policy_sha(dest)
    kept = ship.archive(dest, shipped / "sam.json", shipped / "previous")
    assert kept == shipped / "previous" / f"sam_{old}.json" and json.loads(kept.read_text())["sha256"] == old
    dest.write_bytes(b"new policy")  # what ship_policy.py then copies over it
    (shipped / "sam.json").write_text(doc(5423, "blob"))
    now = ablations.trained_with(dest, policy_sha(dest))
    assert now[0] == "sam (shipped)" and now[1]["goal"] == "blob" and now[2] == "5423"
    name, config, decisions = ablations.trained_with(dest, old)
    assert (name, config["goal"], decisions) == ("sam (shipped earlier)", "residual", "3000")
    assert ablations.trained_with(dest, "0" * 16) == (f"sam (shipped earlier, sha256 {'0' * 16})", None, "?")
    assert ship.archive(shipped / "psm.pt", shipped / "psm.json", shipped / "previous") is None  # nothing shipped yet
    # a run directory removed since its evaluation (a copy of it in docs/): named for the shipped file it matches
    (shipped / "sam.json").write_text(json.dumps({**json.loads(doc(5423, "blob")), "run": "sam_blobc",
                                                  "sha256": policy_sha(dest)}))
    assert ablations.shipped_by_sha(policy_sha(dest), shipped)["run"] == "sam_blobc"
    assert ablations.shipped_by_sha(old, shipped)["trained"]["decisions"] == 3000
    assert ablations.shipped_by_sha("0" * 16, shipped) is None
    real = ablations.shipped_by_sha(json.loads((ablations.ROOT / "assets/policies/sam.json").read_text())["sha256"])
    assert ablations.trained_with(tmp_path / "gone" / "policy.pt", real["sha256"])[:1] == (real["run"],)


def test_ablations_reads_a_relative_policy_path_from_the_repository(tmp_path, monkeypatch):
    """evaluate records a shipped file as assets/policies/NAME.pt: ablations.py names it the same from
    any working directory (the repository's file, not one relative to where it runs)."""
    ablations = _tool("ablations")
    ev = tmp_path / "ev"
    ev.mkdir()
    sha = json.loads((ablations.ROOT / "assets/policies/sam.json").read_text())["sha256"]
    record = {"path": "assets/policies/sam.pt", "sha256": sha}
    (ev / "config.json").write_text(json.dumps({"policies": {"sam": record}}))
    (ev / "episodes.csv").write_text("agent,k,scene,episode,success,g_spl,error\nsam,2,S,0,1,0.5,\n")
    monkeypatch.chdir(tmp_path)
    assert [r["name"] for r in ablations.read_rows(ev)] == ["sam (shipped)"]


def test_ship_policy_refuses_a_name_of_another_agent(tmp_path, capsys):
    """A sam run may ship as sam.pt or beside it (sam_long.pt), never as another agent's file."""
    run = tmp_path / "run"
    save_policy(run / "policy.pt", SAC(SMALL), "sam", ViewConfig(size=24))
    (run / "config.json").write_text(json.dumps(TrainConfig(view_size=24, hidden_dim=16).to_dict()))
    ship = _tool("ship_policy")
    for name in ("psm", "psm_3h", "sam_", "sam_3h.pt", "samx"):
        with pytest.raises(SystemExit):
            ship.main([str(run), "--name", name])
        assert "--name must be 'sam' or begin with 'sam_'" in capsys.readouterr().err
    with pytest.raises(SystemExit):  # SAM over the map prior is an agent of its own
        ship.main([str(run), "--name", "sam_prior"])
    assert "'sam_prior' is another learned agent's own name" in capsys.readouterr().err
