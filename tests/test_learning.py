"""The learner: policy view, goal parameterisation, n-step folding, SAC, replay, policy files,
the decision-level environment and the trainer (tiny runs on real apartments)."""

from __future__ import annotations

import csv
import dataclasses
import json
import math

import numpy as np
import pytest
import torch

import mjmultion
from mjmultion import catalog
from mjmultion.agents import make_agent
from mjmultion.agents.base import GoalRequest, MapSnapshot
from mjmultion.agents.decision import DecisionEnv
from mjmultion.agents.learned import PolicyError, load_policy, save_policy
from mjmultion.agents.sac import SAC, NStep, ReplayBuffer, SACConfig
from mjmultion.agents.training import TrainConfig, Trainer, TrainingError, train
from mjmultion.agents.view import TRUTH_SIZE, GoalDecoder, ViewConfig, policy_view, truth_view
from mjmultion.evaluation.runner import run_episode
from mjmultion.geometry import GridSpec
from mjmultion.mapping.semantic_map import EXPLORED, NUM_CHANNELS, OBSTACLES

TRAIN_SCENE = "Bramley"


@pytest.fixture(autouse=True)
def one_thread():
    """One torch thread: beside other processes on two cores, two OpenMP threads spin and crawl."""
    n = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(n)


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
    with pytest.raises(ValueError, match="multiple"):
        ViewConfig(size=50)
    with pytest.raises(ValueError, match="goal parameterisation 'nearest'"):
        ViewConfig(goal="nearest")


def test_the_truth_label_lies_in_the_views_two_frames():
    masks = np.zeros((catalog.NUM_CLASSES, 680, 680), np.uint8)
    masks[2, 340 + 100, 340 - 60] = 1  # class 3, 5 m up and 3 m left of the robot
    masks[5, 5, 670] = 1  # class 6 in a far corner: only on the whole map
    req = _request(np.zeros((NUM_CHANNELS, 680, 680), np.uint8))
    t = truth_view(masks, req.map.grid, (0.0, 0.0, 0.0), ViewConfig(size=48))
    assert t.shape == (2 * catalog.NUM_CLASSES, TRUTH_SIZE, TRUTH_SIZE) and t.dtype == np.uint8
    assert np.argwhere(t[:16]).tolist() == [[2, (120 + 100) // 20, (120 - 60) // 20]]  # window pooled by 5, then 4
    off = (15 * 48 - 680) // 2  # the whole map padded to 720 (off on each side), pooled by 15, then 4
    assert np.argwhere(t[16:]).tolist() == [[2, (440 + off) // 60, (280 + off) // 60], [5, (5 + off) // 60,
                                                                                         (670 + off) // 60]]
    with pytest.raises(ValueError, match="multiple"):
        truth_view(masks, req.map.grid, (0.0, 0.0, 0.0), ViewConfig(size=40))
    with pytest.raises(ValueError, match="view_size must be a multiple of 12"):
        TrainConfig(aux_weight=1.0, view_size=40).validate()


def test_a_decision_env_with_truth_labels_where_the_scenes_classes_are():
    env = DecisionEnv("Ashford", ks=(2,), view=ViewConfig(size=48, goal="blob", centre="action"), seed=3, truth=True)
    try:
        obs, _ = env.reset()
        assert env.observation_space.contains(obs)
        present = {catalog.class_id(c) - 1 for c in env.env.task.geo.classes()}
        whole = obs["truth"][16:].reshape(16, -1).any(1)
        assert set(np.flatnonzero(whole)) == present  # every class of the scene, and only those
        assert obs["truth"][:16].any()  # the window holds something
        obs, *_ = env.step(np.zeros(2, np.float32))
        assert np.array_equal(obs["truth"][16:].reshape(16, -1).any(1), whole)  # the whole map's frame is fixed
    finally:
        env.close()


def test_the_decoder_puts_the_point_in_the_local_window_and_snaps_to_frontiers():
    ch = np.zeros((NUM_CHANNELS, 680, 680), np.uint8)
    ch[EXPLORED, 300:380, 300:380] = 1  # an explored square around the robot: its rim is the frontier
    req = _request(ch)
    point = GoalDecoder(ViewConfig(goal="point"))
    assert tuple(np.argwhere(point.decode([-1.0, -1.0], req))[0]) == (220, 220)
    assert tuple(np.argwhere(point.decode([1.0, 1.0], req))[0]) == (459, 459)
    goal = point.decode([0.5, -0.25], req)
    assert np.array_equal(point.decode(point.encode(goal, req), req), goal)
    for bad in ([1.5, 0.0], [np.nan, 0.0], [0.0]):
        with pytest.raises(ValueError, match="2 finite numbers"):
            point.decode(bad, req)
    snap = GoalDecoder(ViewConfig(goal="frontier"))
    goal = snap.decode([1.0, 0.0], req)  # far to the right: the right edge of the explored square
    cells = np.argwhere(goal)
    assert len(cells) and cells[:, 1].min() >= 370 and np.abs(cells[:, 0] - 340).max() <= 10
    # residual: the action 0 is the nearest-frontier choice, wherever the frontier is
    ch[EXPLORED, 300:380, 300:310] = 0  # the left edge moves 10 cells closer to the robot
    req = _request(ch)
    residual = GoalDecoder(ViewConfig(goal="residual"))
    goal = residual.decode([0.0, 0.0], req)
    from mjmultion.agents.baselines import frontier_cells

    frontier, _ = frontier_cells(req)
    cells = np.argwhere(frontier)
    d2 = (cells[:, 0] - 340) ** 2 + (cells[:, 1] - 340) ** 2
    live = cells[d2 >= 20 ** 2]  # the frontier within 1 m of the robot is dropped, as the explorer does
    nearest = live[np.argmin((live[:, 0] - 340) ** 2 + (live[:, 1] - 340) ** 2)]
    assert nearest[1] < 320  # on the moved left edge
    assert goal[tuple(nearest)] and np.abs(np.argwhere(goal) - nearest).max() <= 10
    # a small step right stays near that frontier; around the robot it would reach the right edge
    assert np.argwhere(residual.decode([0.2, 0.0], req))[:, 1].max() < 330
    assert np.argwhere(GoalDecoder(ViewConfig(goal="frontier")).decode([0.2, 0.0], req))[:, 1].min() >= 370



def test_blob_goals_at_the_action_0_are_the_frontier_explorers_choices():
    """On a real apartment, decision after decision: the blob decoder's action 0 is exactly the
    goal `FrontierSource` picks, and another action picks another whole blob."""
    env = DecisionEnv([TRAIN_SCENE], ks=(2,), seed=3, max_steps=150, teacher="frontier", view=ViewConfig(goal="blob"))
    env.reset()
    compared = moved = 0
    while True:
        explorer = env.teacher.choose(env.request)
        ours = env.decoder.decode([0.0, 0.0], env.request)
        if explorer.sum() > 1:  # a blob (a single cell is the explorer's random fallback)
            assert np.array_equal(ours, explorer)
            compared += 1
            far = env.decoder.decode([-1.0, 1.0], env.request)
            assert far.sum() >= 10  # a whole blob of at least half a metre
            moved += not np.array_equal(far, explorer)
        _, _, term, trunc, _ = env.step(np.zeros(2, np.float32))
        if term or trunc:
            break
    assert compared >= 3 and moved >= 1
    env.close()


def test_the_room_oracle_teaches_blob_choices_the_policy_can_make():
    """Prior data from the room oracle: its action decodes to the very blob it chose, whenever the
    blob lies within the action's reach (the window around the explorer's choice)."""
    env = DecisionEnv([TRAIN_SCENE], ks=(2,), seed=3, max_steps=150, teacher="room_oracle",
                      view=ViewConfig(goal="blob", centre="action"))
    env.reset()
    same = 0
    while True:
        action = env.teacher_action()
        chosen = env.teacher.choose(env.request)
        if chosen.sum() > 1 and np.abs(action).max() < 1:  # a blob, within reach
            assert np.array_equal(env.decoder.decode(action, env.request), chosen)
            same += 1
        _, _, term, trunc, _ = env.step(action)
        if term or trunc:
            break
    assert same >= 3
    env.close()


def test_the_candidates_are_every_blob_the_decoder_can_choose_the_explorers_first():
    """On a real apartment: each candidate decodes to its own whole blob, the first to the frontier
    explorer's choice; the room oracle's action is one of them whenever it chose a blob in reach."""
    env = DecisionEnv([TRAIN_SCENE], ks=(2,), seed=3, max_steps=150, teacher="room_oracle",
                      view=ViewConfig(goal="blob", centre="action"), candidates=True, label_every=5)
    env.reset()
    seen = 0
    while True:
        cands = env.candidate_actions()
        action = env.teacher_action()
        if len(cands):
            assert np.abs(cands[0]).max() < 0.02  # the window's centre: the explorer's blob
            blobs = [env.decoder.decode(c, env.request) for c in cands if np.abs(c).max() < 1]
            assert all(not np.array_equal(a, b) for i, a in enumerate(blobs) for b in blobs[i + 1:])
            if env.teacher.choose(env.request).sum() > 1 and np.abs(action).max() < 1:
                assert np.linalg.norm(cands - action, axis=1).min() < 1e-6
                seen += 1
        _, _, term, trunc, _ = env.step(action)
        labels = env.take_labels()
        assert all(len(item) == 4 and item[3].shape[1:] == (2,) for item in labels)
        if term or trunc:
            break
    assert seen >= 3
    with pytest.raises(ValueError, match="goal='blob'"):
        DecisionEnv([TRAIN_SCENE], ks=(2,), teacher="room_oracle", candidates=True)
    env.close()


def test_the_view_can_share_the_actions_frame():
    """centre="action": the view's local window is centred where the action 0 leads (the nearest cell
    of the explorer's blob), not on the robot; the whole-map stack is the same."""
    ch = np.zeros((NUM_CHANNELS, 680, 680), np.uint8)
    ch[EXPLORED, 300:380, 300:380] = 1
    ch[EXPLORED, 300:380, 300:310] = 0  # the left edge is the nearest frontier
    ch[OBSTACLES, 340, 345] = 1  # a mark beside the robot
    req = _request(ch)
    cfg = ViewConfig(goal="blob", centre="action")
    decoder = GoalDecoder(cfg)
    cells = np.argwhere(decoder.decode([0.0, 0.0], req))
    anchor = cells[np.argmin((cells[:, 0] - 340) ** 2 + (cells[:, 1] - 340) ** 2)]
    assert anchor[1] < 320
    view = decoder.view(req)
    assert np.array_equal(view, policy_view(req.map, req.pose, cfg, origin=(anchor[0] - 120, anchor[1] - 120)))
    robot = GoalDecoder(ViewConfig(goal="blob")).view(req)
    assert not np.array_equal(view[:NUM_CHANNELS], robot[:NUM_CHANNELS])
    assert np.array_equal(view[NUM_CHANNELS:], robot[NUM_CHANNELS:])
    mark = np.argwhere(view[OBSTACLES])[0]
    assert tuple(mark) == ((340 - anchor[0] + 120) // 5, (345 - anchor[1] + 120) // 5)
    with pytest.raises(ValueError, match="unknown view centre"):
        ViewConfig(centre="target")


def test_reach_caps_how_far_from_the_window_centre_an_action_goes():
    ch = np.zeros((NUM_CHANNELS, 680, 680), np.uint8)
    req = _request(ch)
    third = GoalDecoder(ViewConfig(goal="point", reach=1 / 3))
    cell = np.argwhere(third.decode([1.0, -1.0], req))[0]
    assert np.abs(cell - (340 - 40, 340 + 40)).max() <= 1  # 2 m from the centre, not 6
    goal = GoalDecoder(ViewConfig(goal="point")).decode([0.9, 0.0], req)  # 5.4 m away: beyond 2 m
    assert np.allclose(third.encode(goal, req), [1.0, 0.0], atol=0.02)  # brought to the edge of the reach (half a cell)
    near = third.decode([0.5, 0.25], req)
    assert np.array_equal(third.decode(third.encode(near, req), req), near)
    for bad in (0, 1.5, -0.2, True):
        with pytest.raises(ValueError, match="reach must be a number in"):
            ViewConfig(reach=bad)

def test_n_step_folding_discounts_by_steps_and_stops_at_a_real_end():
    g = 0.9
    fold = NStep(n=2, gamma=g)
    v = np.zeros((1, 1, 1), np.uint8)
    t = np.zeros(16, np.float32)
    assert fold.push(v, t, [0, 0], 1.0, 25, v, t, False, False) == []
    (_, _, _, ret, disc, _, _, _, _), = fold.push(v, t, [0, 0], 2.0, 50, v + 1, t, False, False)
    assert ret == pytest.approx(1.0 + g * 2.0) and disc == pytest.approx(g ** 3)
    out = fold.push(v, t, [0, 0], 4.0, 25, v + 2, t, True, False)  # terminated: flush, no bootstrap
    assert [o[3] for o in out] == pytest.approx([2.0 + g ** 2 * 4.0, 4.0]) and [o[4] for o in out] == [0.0, 0.0]
    fold = NStep(n=3, gamma=g)
    out = fold.push(v, t, [0, 0], 1.0, 10, v, t, False, True)  # truncated: bootstrap
    assert out[0][4] == pytest.approx(g ** 0.4) and out[0][4] > 0


def _bandit(anchor_weight: float = 0.0) -> tuple[np.ndarray, float, dict, np.ndarray]:
    """(a*, first critic loss, last losses, the actor's mean) of SAC on the bandit -|a - a*|^2."""
    cfg = SACConfig(arch="paper", in_channels=2, view_size=10, hidden_dim=64, batch_size=64, discount=0.0,
                    pad=1, lr=3e-3, actor_update_every=1, anchor_weight=anchor_weight)
    sac = SAC(cfg, seed=0)
    rng = np.random.default_rng(0)
    best = np.array([0.6, -0.4])
    buf = ReplayBuffer((2, 10, 10), capacity=2000)
    for _ in range(2000):
        a = rng.uniform(-1, 1, 2)
        v = np.zeros((2, 10, 10), np.uint8)
        buf.add(v, np.zeros(16), a, -float(np.sum((a - best) ** 2)), 0.0, v, np.zeros(16))
    first = sac.update(buf.sample(64, rng))["critic_loss"]
    for _ in range(400):
        out = sac.update(buf.sample(64, rng))
    return best, first, out, sac.act(np.zeros((1, 2, 10, 10), np.uint8), np.zeros((1, 16)), sample=False)[0]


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


def test_a_shifted_point_stays_on_its_mark_in_the_shifted_view():
    """shift_points moves an action with its view (shift_by): the cell a point marks before the
    shift is the cell it marks after it."""
    from mjmultion.agents.sac import shift_by, shift_points

    view_cfg, rng = ViewConfig(goal="blob", centre="action"), np.random.default_rng(0)
    per = view_cfg.local_size // view_cfg.size

    def point(r, c):  # the action whose point is the centre of view cell (r, c) of the local window
        return np.array([(c * per + per // 2) / (view_cfg.local_size - 1) * 2 - 1,
                         (r * per + per // 2) / (view_cfg.local_size - 1) * 2 - 1], np.float32)

    for _ in range(30):
        r, c = rng.integers(6, 42, 2)
        view = np.zeros((1, 48, 48, 1), np.uint8)
        view[0, r, c, 0] = 1
        off = rng.integers(0, 9, (1, 2))
        rr, cc = np.argwhere(shift_by(view, off, 4)[0, :, :, 0] > 0)[0]
        assert np.allclose(shift_points(point(r, c)[None], off, 4, view_cfg.cell)[0], point(rr, cc), atol=1e-5)


def test_labels_that_move_with_their_views_are_fitted_closer():
    """A label marking a block's place in the view: moved with the shifted view (cell), the fit
    finds the place; left put, as DrQ leaves its actions, it is fitted through the shift's noise.
    In SAC, action_cell moves the batch's actions and labels with the views the same way."""
    from mjmultion.agents.sac import Actor, Convs, imitate, shift_points

    rng = np.random.default_rng(0)
    cell = 0.1  # a view cell in action units, for this 16-cell view

    def data(n):
        r, c = rng.integers(3, 13, (2, n))
        views = np.zeros((n, 16, 16, 1), np.uint8)
        views[np.arange(n), r, c, 0] = 1
        return views, np.stack([(c - 7.5) * cell, (r - 7.5) * cell], 1).astype(np.float32)

    (views, label), (tv, tl) = data(1024), data(256)
    errs = {}
    for name, c in (("moved", cell), ("put", None)):
        cfg = SACConfig(arch="paper", in_channels=1, view_size=16, hidden_dim=64, pad=3)
        torch.manual_seed(0)
        conv, actor = Convs(cfg), Actor(Convs(cfg).out_dim, cfg)
        imitate(conv, actor, views, np.zeros((1024, 16)), label, 25, np.random.default_rng(1), 64, 1e-3, 3, c)
        with torch.no_grad():
            pred = torch.tanh(actor(conv(torch.from_numpy(tv).float().permute(0, 3, 1, 2)), torch.zeros(256, 16))[0])
        errs[name] = float(((pred.numpy() - tl) ** 2).sum(1).mean())
    assert errs["moved"] < 0.7 * errs["put"]
    sac = SAC(SACConfig(arch="paper", in_channels=1, view_size=16, pad=3, action_cell=cell))
    sac.rng = np.random.default_rng(2)
    shifted, action, moved, zero = sac._shifted(views[:8], torch.from_numpy(label[:8]), torch.from_numpy(label[:8]))
    off = np.random.default_rng(2).integers(0, 7, (8, 2))
    assert np.allclose(action.numpy(), shift_points(label[:8], off, 3, cell)) and torch.equal(action, moved)
    assert np.allclose(zero.numpy(), shift_points(np.zeros((8, 2), np.float32), off, 3, cell))
    assert TrainConfig(shift_actions=True).sac().action_cell == ViewConfig().cell > 0
    assert TrainConfig().sac().action_cell == 0.0


def test_sac_learns_a_one_step_bandit():
    """Reward -|a - a*|^2 with discount 0: the critic fits it and the actor's mean moves to a*."""
    best, first, out, mean = _bandit()
    assert out["critic_loss"] < 0.2 * first
    assert np.abs(mean - best).max() < 0.2


def test_the_anchor_weight_pulls_the_actor_toward_the_action_0():
    """The same bandit with the actor regularised toward 0: its mean stops short of a*, on the way there."""
    best, _, out, mean = _bandit(anchor_weight=4.0)
    assert "anchor_pull" in out
    assert np.linalg.norm(mean) < 0.7 * np.linalg.norm(best) and float(mean @ best) > 0
    for bad in (-0.1, float("nan")):
        with pytest.raises(ValueError, match="anchor_weight must be"):
            SACConfig(anchor_weight=bad)


def test_behaviour_cloning_pulls_the_actor_to_the_label_and_trains_the_convs():
    """The bandit with every transition labelled with another action: a strong BC term holds the
    actor's mean near the label, not at a*; and the critic's step moves the convs by BC's gradient."""
    cfg = SACConfig(arch="paper", in_channels=2, view_size=10, hidden_dim=64, batch_size=64, discount=0.0,
                    pad=1, lr=3e-3, actor_update_every=1, bc_weight=4.0)
    sac = SAC(cfg, seed=0)
    rng = np.random.default_rng(0)
    best, label = np.array([0.6, -0.4]), np.array([-0.5, 0.5], np.float32)
    buf = ReplayBuffer((2, 10, 10), capacity=2000, label=True)
    for _ in range(2000):
        a = rng.uniform(-1, 1, 2)
        v = (rng.random((2, 10, 10)) < 0.3).astype(np.uint8)
        buf.add(v, np.zeros(16), a, -float(np.sum((a - best) ** 2)), 0.0, v, np.zeros(16), label=label)
    with pytest.raises(ValueError, match="keeps a label label"):
        buf.add(v, np.zeros(16), a, 0.0, 0.0, v, np.zeros(16))
    batch = buf.sample(64, rng)
    assert batch["label"].shape == (64, 2)
    convs = {}
    for w in (0.0, 4.0):  # one update from the same start: only BC's gradient tells the two apart
        twin = SAC(dataclasses.replace(cfg, bc_weight=w), seed=0)
        twin.rng = np.random.default_rng(1)
        twin.update(dict(batch))
        convs[w] = torch.cat([p.detach().flatten() for p in twin.conv.parameters()])
    assert not torch.allclose(convs[0.0], convs[4.0])
    for _ in range(400):
        out = sac.update(buf.sample(64, rng))
    assert "bc_loss" in out
    mean = sac.act(v[None], np.zeros((1, 16)), sample=False)[0]
    assert np.linalg.norm(mean - label) < 0.5 * np.linalg.norm(mean - best)
    with pytest.raises(ValueError, match="bc_weight must be"):
        SACConfig(bc_weight=-1.0)


def test_behaviour_cloning_on_a_batch_of_labelled_states_of_its_own():
    """Given a bc_batch (a LabelBuffer's), BC pulls the actor to its labels, not to the transitions' own."""
    from mjmultion.agents.sac import LabelBuffer

    cfg = SACConfig(arch="paper", in_channels=2, view_size=10, hidden_dim=64, batch_size=64, discount=0.0,
                    pad=1, lr=3e-3, actor_update_every=1, bc_weight=4.0)
    sac = SAC(cfg, seed=0)
    rng = np.random.default_rng(0)
    best, stored, cloned = np.array([0.6, -0.4]), np.array([0.5, 0.5], np.float32), np.array([-0.5, -0.5], np.float32)
    buf, labels = ReplayBuffer((2, 10, 10), capacity=1000, label=True), LabelBuffer((2, 10, 10), capacity=500)
    for _ in range(1000):
        a = rng.uniform(-1, 1, 2)
        v = (rng.random((2, 10, 10)) < 0.3).astype(np.uint8)
        buf.add(v, np.zeros(16), a, -float(np.sum((a - best) ** 2)), 0.0, v, np.zeros(16), label=stored)
        labels.add(v, np.zeros(16), cloned)
    assert labels.size == labels.capacity == 500 and labels.pos == 0  # the oldest overwritten
    bc = labels.sample(64, rng)
    assert bc["view"].shape == (64, 10, 10, 2) and bc["label"].shape == (64, 2)
    for _ in range(300):
        out = sac.update(buf.sample(64, rng), labels.sample(64, rng))
    assert "bc_loss" in out
    mean = sac.act(v[None], np.zeros((1, 16)), sample=False)[0]
    assert np.linalg.norm(mean - cloned) < 0.5 * min(np.linalg.norm(mean - stored), np.linalg.norm(mean - best))
    with pytest.raises(ValueError, match="holds no labelled state"):
        LabelBuffer((40, 48, 48), budget=100)
    with pytest.raises(ValueError, match="the label buffer is empty"):
        LabelBuffer((2, 10, 10), capacity=4).sample(1, rng)


def test_pretraining_fits_the_actor_to_labels_the_view_shows_and_resets_the_target_convs():
    """SAC.pretrain: behaviour cloning alone moves the actor's mean to a label that depends on the
    view (a block on one side), and leaves the target convs equal to the convs."""
    cfg = SACConfig(arch="paper", in_channels=2, view_size=10, hidden_dim=64, batch_size=32, pad=1)
    sac = SAC(cfg, seed=0)
    rng = np.random.default_rng(0)
    side = rng.integers(0, 2, 256)
    view = (rng.random((256, 10, 10, 2)) < 0.05).astype(np.uint8)
    view[side == 1, 2:8, 1:4, 0] = 1
    label = np.stack([np.where(side == 1, -0.6, 0.6), np.zeros(256)], 1).astype(np.float32)
    loss = sac.pretrain(view, np.zeros((256, 16), np.float32), label, epochs=30)
    assert loss < 0.05
    mean = sac.act(view[:64].transpose(0, 3, 1, 2), np.zeros((64, 16)), sample=False)
    assert np.abs(mean - label[:64]).max() < 0.3
    for p, tp in zip(sac.conv.parameters(), sac.conv_target.parameters()):
        assert torch.equal(p, tp)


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
    buf = ReplayBuffer((4, 8, 8), capacity=10 ** 6, budget=2 * 4 * 8 * 8 * 5 + 5 * (2 * 16 * 4 + 16))
    assert buf.capacity == 5
    for i in range(7):
        v = np.full((4, 8, 8), i % 2, np.uint8)
        buf.add(v, np.zeros(16), [i, 0], float(i), 0.99, v, np.zeros(16))
    assert buf.size == 5 and sorted(buf.reward[:, 0]) == [2, 3, 4, 5, 6]
    batch = buf.sample(3, np.random.default_rng(0))
    assert batch["view"].shape == (3, 8, 8, 4) and batch["reward"].shape == (3, 1)
    with pytest.raises(ValueError, match="holds no transition"):
        ReplayBuffer((4, 8, 8), budget=10)


def test_the_auxiliary_loss_learns_the_truth_and_stays_out_of_the_policy():
    rng = np.random.default_rng(0)
    cfg = SACConfig(view_size=24, hidden_dim=32, batch_size=16, aux_weight=1.0)
    sac = SAC(cfg, seed=0)
    buf = ReplayBuffer((40, 24, 24), truth_shape=cfg.truth_shape)
    for i in range(16):
        v = (rng.random((40, 24, 24)) < 0.1).astype(np.uint8)
        truth = np.zeros(cfg.truth_shape, np.uint8)
        truth[i % 4, 3, 3] = 1  # a label the view does not show: the loss must fit it
        buf.add(v, catalog.multi_hot([i % 4 + 1]), [0, 0], 0.0, 0.99, v, catalog.multi_hot([i % 4 + 1]), truth)
    with pytest.raises(ValueError, match="keeps a truth label"):
        buf.add(v, np.zeros(16), [0, 0], 0.0, 0.99, v, np.zeros(16))
    batch = buf.sample(16, rng)
    assert batch["truth"].shape == (16, *cfg.truth_shape)
    losses = [sac.update(batch)["aux_loss"] for _ in range(60)]
    assert losses[-1] < 0.5 * losses[0]
    assert not any("aux" in k for k in sac.policy_state()["conv"]) and "aux" not in str(sac.policy_state().keys())
    assert "aux_loss" not in SAC(SACConfig(view_size=24, hidden_dim=32), seed=0).update(
        {k: v for k, v in batch.items() if k != "truth"})
    with pytest.raises(ValueError, match="aux_weight must be a number >= 0"):
        SACConfig(aux_weight=-1.0)


def test_policy_files_round_trip_and_bad_files_are_refused(tmp_path):
    sac = SAC(SACConfig(), seed=1)
    path = save_policy(tmp_path / "sam.pt", sac, "sam", ViewConfig())
    policy = load_policy(path, "sam")
    view = np.random.default_rng(0).integers(0, 2, (40, 48, 48)).astype(np.uint8)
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
    path = save_policy(tmp_path / "sam.pt", SAC(SACConfig(), seed=2), "sam", ViewConfig())
    env = mjmultion.load("Alderbrook", k=2, episode=0, max_steps=60)
    result, traj = run_episode(env, make_agent("sam", seed=0, policy=path))
    assert result.timesteps == 60 or result.success
    env2 = mjmultion.load("Alderbrook", k=2, episode=0, max_steps=60)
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


def test_the_decision_bonus_is_paid_once_per_decision_from_real_distances():
    """bonus_per="decision": the same decisions earn the no-bonus reward plus alpha * n / N, with n and N
    counted from ground-truth distances at the decision's start and end."""
    kw = dict(ks=(3,), seed=3, max_steps=120, teacher="frontier")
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


TINY = dict(workers=0, seed_decisions=8, batch_size=8, eval_episodes=1, max_steps=40, checkpoint_minutes=100.0,
            ks=(2,), fresh=0.0, view_size=24, hidden_dim=32)


def test_a_tiny_training_run_checkpoints_logs_and_resumes(tmp_path):
    out = tmp_path / "run"
    cfg = TrainConfig(**TINY)
    counts = train(out, cfg, steps=12, progress=False)
    assert counts["decisions"] == 12 and counts["updates"] > 0
    for name in ("config.json", "checkpoint.pt", "policy.pt", "scalars.csv"):
        assert (out / name).is_file(), name
    assert list(out.glob("events.out.tfevents.*"))
    tags = {row["tag"] for row in csv.DictReader(open(out / "scalars.csv"))}
    assert {"losses/critic_loss", "eval/success", "eval/g_spl", "charts/decisions_per_hour"} <= tags
    assert json.loads((out / "config.json").read_text())["agent"] == "sam"
    load_policy(out / "policy.pt", "sam")
    again = train(out, cfg, steps=16, resume=True, progress=False)
    assert again["decisions"] == 16 and again["updates"] > counts["updates"] and again["starts"] == 2
    with pytest.raises(TrainingError, match="another config.*n_step=1 \\(run: 3\\)"):
        Trainer(out, dataclasses.replace(cfg, n_step=1), resume=True)
    with pytest.raises(TrainingError, match="already holds a run"):
        Trainer(out, cfg)
    with pytest.raises(TrainingError, match="nothing to resume"):
        Trainer(tmp_path / "empty", cfg, resume=True)
    # the curves and the table of runs read what the run logged
    plot = _tool("plot_training")
    assert plot.main([str(out), "--out", str(tmp_path / "c.png"), "--table", str(tmp_path / "t.md")]) == 0
    import cv2

    assert cv2.imread(str(tmp_path / "c.png")).shape[1] > 800
    row = (tmp_path / "t.md").read_text().splitlines()[2]
    assert row.startswith("| run | sam |") and "| 16 |" in row and "view_size=24" in row
    # --x decisions: the same curves against the decisions each point was logged at
    logged = [r for r in csv.DictReader(open(out / "scalars.csv")) if r["tag"] == "losses/critic_loss"]
    assert plot.read_scalars(out, "decisions")["losses/critic_loss"][0] == [float(r["decisions"]) for r in logged]
    assert plot.read_scalars(out)["losses/critic_loss"][0] == [float(r["train_hours"]) for r in logged]
    assert plot.read_scalars(out, "env_steps")["losses/critic_loss"][0] == [float(r["env_steps"]) for r in logged]
    assert plot.main([str(out), "--out", str(tmp_path / "d.png"), "--x", "decisions"]) == 0
    # held-out evaluations follow the training time across resumes: a run whose last evaluation lies
    # more than eval_minutes of training back evaluates at its first decision after a resume
    trainer = Trainer(out, cfg, resume=True)
    assert trainer.count["eval_seconds"] == trainer.count["train_seconds"]  # the last sitting ended with one
    trainer.count["eval_seconds"] -= cfg.eval_minutes * 60 + 1
    trainer.run(steps=18, progress=False)
    evals = [int(r["decisions"]) for r in csv.DictReader(open(out / "scalars.csv")) if r["tag"] == "eval/success"]
    assert evals[-2:] == [17, 18]



def test_a_run_with_the_auxiliary_loss_keeps_its_labels_across_a_resume(tmp_path):
    from mjmultion.agents.training import read_chunk

    out = tmp_path / "aux"
    cfg = TrainConfig(**{**TINY, "aux_weight": 1.0})
    train(out, cfg, steps=12, progress=False)
    chunk = read_chunk(out / "replay" / "online_00000.npz")
    assert chunk["truth"].shape[1:] == (32, TRUTH_SIZE, TRUTH_SIZE) and chunk["truth"].any()
    assert len(chunk["truth"]) == len(chunk["view"])
    tags = {row["tag"] for row in csv.DictReader(open(out / "scalars.csv"))}
    assert "losses/aux_loss" in tags
    again = Trainer(out, cfg, resume=True)
    assert again.online.size == len(chunk["view"]) and np.array_equal(again.online.truth[:again.online.size],
                                                                       chunk["truth"])
    counts = train(out, cfg, steps=14, resume=True, progress=False)
    assert counts["decisions"] == 14
    # a budget of low-level steps: the run stops at the first decision that reaches it
    again = train(out, cfg, env_steps=counts["env_steps"] + 1, resume=True, progress=False)
    assert again["decisions"] == 15 and again["env_steps"] >= counts["env_steps"] + 1


def test_labels_between_decisions_leave_the_episode_as_it_was():
    """The teacher labels every 3rd step on the way to a goal; the run takes the same steps, views and
    rewards as one without labels, and the teacher's choices at the decisions are the same."""
    view = ViewConfig(size=48, goal="blob", centre="action")
    envs = [DecisionEnv("Ashford", ks=(2,), view=view, seed=5, teacher="room_oracle", label_every=m, max_steps=60)
            for m in (0, 3)]
    obs = [e.reset(seed=5)[0] for e in envs]
    assert np.array_equal(obs[0]["map"], obs[1]["map"])
    rng, kept = np.random.default_rng(0), []
    for _ in range(8):
        assert np.array_equal(envs[0].teacher_action(), envs[1].teacher_action())
        a = rng.uniform(-1, 1, 2).astype(np.float32)
        (o0, r0, t0, u0, i0), (o1, r1, t1, u1, i1) = (e.step(a) for e in envs)
        assert np.array_equal(o0["map"], o1["map"]) and r0 == r1 and i0["steps"] == i1["steps"]
        labels = envs[1].take_labels()
        assert len(labels) <= i1["steps"] // 3 and envs[1].take_labels() == [] and envs[0].take_labels() == []
        kept += labels
        if t0 or u0:
            break
    assert kept, "no state between decisions was labelled"
    for v, targets, label in kept:
        assert v.shape == o1["map"].shape and v.dtype == np.uint8 and targets.shape == (16,)
        assert label.shape == (2,) and np.abs(label).max() <= 1
    assert len({label.tobytes() for _, _, label in kept}) > 1
    for bad, teacher in ((-1, "room_oracle"), (3, None)):
        with pytest.raises(ValueError, match="label_every is a number of steps"):
            DecisionEnv("Ashford", ks=(2,), view=view, teacher=teacher, label_every=bad)


def test_behaviour_cloning_labels_every_decision_with_the_teacher_and_keeps_them_across_a_resume(tmp_path):
    from mjmultion.agents.training import read_chunk

    with pytest.raises(ValueError, match="clones the prior's teacher"):
        TrainConfig(**{**TINY, "bc_weight": 0.4}).validate()
    out = tmp_path / "bc"
    cfg = TrainConfig(**{**TINY, "goal": "blob", "centre": "action", "prior": "room_oracle", "prior_decisions": 6,
                         "bc_weight": 0.4, "eval_episodes": 0})
    train(out, cfg, steps=14, progress=False)
    prior, online = (read_chunk(out / "replay" / f"{kind}_00000.npz") for kind in ("prior", "online"))
    assert np.array_equal(prior["label"], prior["action"])  # the prior phase acts as the teacher does
    assert online["label"].shape == (len(online["view"]), 2) and np.abs(online["label"]).max() <= 1
    assert not np.array_equal(online["label"], online["action"])  # the learner's own actions, labelled
    tags = {row["tag"] for row in csv.DictReader(open(out / "scalars.csv"))}
    assert "losses/bc_loss" in tags
    again = Trainer(out, cfg, resume=True)
    assert np.array_equal(again.online.label[:again.online.size], online["label"])
    assert train(out, cfg, steps=16, resume=True, progress=False)["decisions"] == 16


def test_labels_between_decisions_go_to_a_label_buffer_that_survives_a_resume(tmp_path):
    from mjmultion.agents.training import read_chunk, read_label_chunk

    with pytest.raises(ValueError, match="needs behaviour cloning"):
        TrainConfig(**{**TINY, "prior": "room_oracle", "prior_decisions": 6, "label_every": 4}).validate()
    out = tmp_path / "dense"
    cfg = TrainConfig(**{**TINY, "goal": "blob", "centre": "action", "prior": "room_oracle", "prior_decisions": 6,
                         "bc_weight": 0.4, "label_every": 4, "eval_episodes": 0})
    counts = train(out, cfg, steps=14, progress=False)
    labels = read_label_chunk(out / "replay" / "labels_00000.npz")
    online, prior = (read_chunk(out / "replay" / f"{kind}_00000.npz") for kind in ("online", "prior"))
    assert len(labels["view"]) > counts["decisions"]  # each decision's state and those between
    assert labels["view"].shape[1:] == online["view"].shape[1:] and np.abs(labels["label"]).max() <= 1
    assert np.array_equal(labels["view"][0], prior["view"][0]) and np.array_equal(labels["label"][0], prior["label"][0])
    assert "losses/bc_loss" in {row["tag"] for row in csv.DictReader(open(out / "scalars.csv"))}
    again = Trainer(out, cfg, resume=True)
    assert again.labels.size == len(labels["view"])
    assert np.array_equal(again.labels.label[:again.labels.size], labels["label"])
    assert train(out, cfg, steps=16, resume=True, progress=False)["decisions"] == 16


def test_a_run_can_collect_its_prior_phase_without_updates_then_pretrain_on_its_labels(tmp_path):
    base = {**TINY, "goal": "blob", "centre": "action", "prior": "room_oracle", "prior_decisions": 6,
            "bc_weight": 0.4, "label_every": 4, "eval_episodes": 0}
    for bad, match in (({"bc_batch": 0}, "bc_batch"), ({"bc_batch": 4, "label_every": 0}, "bc_batch"),
                       ({"pretrain_epochs": -1}, "pretrain_epochs"),
                       ({"pretrain_epochs": 2, "bc_weight": 0.0, "label_every": 0}, "pretrain_epochs"),
                       ({"prior_utd": -1.0}, "prior_utd"), ({"prior_utd": float("nan")}, "prior_utd")):
        with pytest.raises(ValueError, match=match):
            TrainConfig(**{**base, **bad}).validate()
    with pytest.raises(ValueError, match="prior_utd"):
        TrainConfig(**{**TINY, "prior_utd": 0.0}).validate()
    out = tmp_path / "pre"
    cfg = TrainConfig(**{**base, "prior_utd": 0.0, "pretrain_epochs": 2, "bc_batch": 4})
    counts = train(out, cfg, steps=6, progress=False)  # the prior phase only: no update, no pretraining yet
    assert counts["updates"] == 0 and counts["pretrained"] == 0
    before = Trainer(out, cfg, resume=True)
    labelled = before.labels.size
    counts = train(out, cfg, steps=8, resume=True, progress=False)
    assert counts["pretrained"] == 1 and 0 < counts["updates"] <= 2  # utd 1 after the prior phase
    rows = list(csv.DictReader(open(out / "scalars.csv")))
    pre = [r for r in rows if r["tag"] == "losses/pretrain_loss"]
    assert len(pre) == 1 and int(pre[0]["decisions"]) == 6 and math.isfinite(float(pre[0]["value"]))
    after = Trainer(out, cfg, resume=True)
    assert after.count["pretrained"] == 1 and after.labels.size > labelled
    moved = [not torch.equal(a, b) for a, b in zip(before.sac.actor.parameters(), after.sac.actor.parameters())]
    assert any(moved)
    assert train(out, cfg, steps=9, resume=True, progress=False)["pretrained"] == 1  # once only


def test_reward_scale_scales_the_stored_rewards_and_the_entropy_target_reaches_sac(tmp_path):
    cfg = TrainConfig(**{**TINY, "eval_episodes": 0})
    train(tmp_path / "a", cfg, steps=6, progress=False)  # all 6 in the uniform seed phase: the same actions
    train(tmp_path / "b", dataclasses.replace(cfg, reward_scale=0.5), steps=6, progress=False)
    from mjmultion.agents.training import read_chunk

    a, b = (read_chunk(tmp_path / r / "replay" / "online_00000.npz") for r in "ab")
    assert np.array_equal(a["action"], b["action"]) and np.abs(a["reward"]).max() > 0
    assert np.allclose(b["reward"], 0.5 * a["reward"])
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

    a = save_policy(tmp_path / "a.pt", SAC(SACConfig(), seed=1), "sam", ViewConfig())
    b = save_policy(tmp_path / "b.pt", SAC(SACConfig(), seed=2), "sam", ViewConfig())
    out = tmp_path / "eval"
    kw = dict(ks=[2], split="test", scenes=["Alderbrook"], episodes_per_scene=1, max_steps=30, progress=False)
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
    with pytest.raises(EvaluationError, match="frontier is not a learned agent"):
        evaluate(tmp_path / "eval3", ["frontier"], policies={"frontier": str(a)}, **kw)


def _train_tool(*args):
    import subprocess
    import sys
    from pathlib import Path

    tool = Path(__file__).resolve().parents[1] / "tools" / "train.py"
    return subprocess.run([sys.executable, str(tool), *args], capture_output=True, text=True, timeout=120)


def test_train_tool_explains_itself_and_refuses_bad_input(tmp_path):
    done = _train_tool("--help")
    assert done.returncode == 0 and "--resume" in done.stdout and "sam" in done.stdout
    bad = _train_tool("--agent", "sam", "--steps", "0", "--out", str(tmp_path / "r"))
    assert bad.returncode == 2 and "must be positive" in bad.stderr
    bad = _train_tool("--agent", "sam", "--env-steps", "-5", "--out", str(tmp_path / "r"))
    assert bad.returncode == 2 and "must be positive" in bad.stderr
    bad = _train_tool("--agent", "sam", "--steps", "5", "--out", str(tmp_path / "r"), "--prior", "frontier")
    assert bad.returncode == 2 and "prior_decisions >= 1" in bad.stderr
    bad = _train_tool("--agent", "sam", "--steps", "5", "--out", str(tmp_path / "none"), "--resume")
    assert bad.returncode == 2 and "nothing to resume" in bad.stderr
    bad = _train_tool("--agent", "dqn", "--steps", "5", "--out", str(tmp_path / "r"))
    assert bad.returncode == 2 and "invalid choice: 'dqn'" in bad.stderr
    bad = _train_tool("--agent", "sam", "--steps", "5", "--out", str(tmp_path / "r"), "--reward-scale", "0")
    assert bad.returncode == 2 and "reward_scale must be a positive number" in bad.stderr
    bad = _train_tool("--agent", "sam", "--steps", "5", "--out", str(tmp_path / "r"), "--reach", "2")
    assert bad.returncode == 2 and "reach must be a number in (0, 1]" in bad.stderr


def test_an_interrupt_writes_a_checkpoint_first(tmp_path, monkeypatch):
    cfg = TrainConfig(**{**TINY, "eval_episodes": 0})
    trainer = Trainer(tmp_path / "run", cfg)
    real, calls = trainer.sac.update, []

    def update(batch):
        calls.append(1)
        if len(calls) == 3:
            raise KeyboardInterrupt
        return real(batch)

    monkeypatch.setattr(trainer.sac, "update", update)
    with pytest.raises(KeyboardInterrupt):
        trainer.run(steps=100, progress=False)
    state = torch.load(tmp_path / "run" / "checkpoint.pt", weights_only=False)
    assert state["count"]["updates"] == 2 and state["count"]["decisions"] >= 8
    resumed = Trainer(tmp_path / "run", cfg, resume=True)
    assert resumed.count["decisions"] == state["count"]["decisions"] and resumed.online.size > 0


# the second shipped set's SAM (blob goals), replaced by the point-goal SAM: sam_3h.pt and sam_bc.pt are its recipe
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
        assert policy.view.goal == "point"  # the paper's goal
    # the paper's claim is that the reward makes the difference: same settings, seed and budget.
    # bonus_per is part of SAM's reward (where its n / N is paid); PSM and M-SemExp have no n / N.
    reward_keys = {"agent", "bonus_per"}
    configs = [{k: v for k, v in d["config"].items() if k not in reward_keys} for d in docs.values()]
    assert configs[0] == configs[1] == configs[2]
    # one budget in env steps, the previous SAM's 93,595 (a point goal's decisions differ in length
    # by agent): each run stopped at the first decision that reached it
    budget = json.loads((POLICY_DIR / f"{PREVIOUS_SAM}.json").read_text())["trained"]["env_steps"]
    assert all(budget <= d["trained"]["env_steps"] < budget + 100 for d in docs.values())


def _beside_the_shipped_sam(name: str, reference: str = "sam"):
    """A shipped policy (assets/policies/NAME.pt, of the agent NAME begins with): its .json, the
    reference's (sam.json by default; "previous/..." for a replaced one) and the settings in which its
    config differs from the reference's (settings added since the reference shipped count at their
    defaults), after checking that the file is there, within 20 MB, and loads with
    make_agent(agent, policy=...) at its own count."""
    from mjmultion.agents.learned import POLICY_DIR

    path = POLICY_DIR / f"{name}.pt"
    assert path.is_file() and path.stat().st_size <= 20 * 2 ** 20
    doc, sam = (json.loads((POLICY_DIR / f"{n}.json").read_text()) for n in (name, reference))
    agent = make_agent(name.split("_")[0], seed=0, policy=path)
    assert agent.source.policy.meta["decisions"] == doc["trained"]["decisions"]
    mine, base = ({**TrainConfig().to_dict(), **d["config"]} for d in (doc, sam))
    return doc, sam, {k: (base[k], v) for k, v in mine.items() if base[k] != v}, agent


def test_the_3h_sam_is_the_previous_sams_run_trained_on_to_3_hours():
    """assets/policies/sam_3h.pt: the previous shipped SAM's config and seed, trained on (--resume) to the
    issue's 3 hours of training time; loaded with make_agent("sam", policy=...)."""
    doc, sam, _, _ = _beside_the_shipped_sam("sam_3h", reference=PREVIOUS_SAM)
    assert doc["agent"] == "sam" and doc["config"] == sam["config"]
    assert doc["trained"]["decisions"] > 2 * sam["trained"]["decisions"] and doc["trained"]["train_hours"] < 3.001


def test_the_bc_sam_is_the_previous_sams_recipe_with_the_room_oracles_labels():
    """assets/policies/sam_bc.pt: the previous shipped SAM's config and budget but for the teacher (the
    room oracle) and behaviour cloning of its choices (--bc-weight); loaded with make_agent("sam", policy=...)."""
    doc, sam, changed, _ = _beside_the_shipped_sam("sam_bc", reference=PREVIOUS_SAM)
    assert changed == {"prior": ("oracle", "room_oracle"), "bc_weight": (0.0, 4.0)}
    assert doc["trained"]["decisions"] == sam["trained"]["decisions"]


def test_the_shipped_sam_is_the_previous_sams_recipe_with_the_papers_goal():
    """assets/policies/sam.pt (the twelfth round's sam_point): the previous shipped SAM's config but for
    the paper's point goal, given the previous SAM's env steps as its budget; loaded with its own view."""
    doc, sam, changed, agent = _beside_the_shipped_sam("sam", reference=PREVIOUS_SAM)
    assert changed == {"goal": ("blob", "point")} and doc["run"] == "sam_point"
    assert sam["trained"]["env_steps"] <= doc["trained"]["env_steps"] < sam["trained"]["env_steps"] + 100
    assert agent.source.policy.view.goal == "point"


def test_make_agent_loads_the_shipped_sam_policy_and_acts_with_it():
    from mjmultion.agents.learned import default_policy_path

    env = mjmultion.load("Alderbrook", k=2, episode=1, max_steps=50)
    agent = make_agent("sam", seed=0)
    assert agent.source.policy.path.resolve() == default_policy_path("sam").resolve()
    result, traj = run_episode(env, agent)
    assert len(traj.actions) == result.timesteps <= 50
    assert agent.source.policy.meta["updates"] >= 1000  # a trained actor, not networks as initialised


def _tool(name: str):
    """The module behind tools/NAME.py (mjmultion.commands.*; tools/ablations.py is `mjmultion compare`)."""
    import importlib

    return importlib.import_module(f"mjmultion.commands.{ {'ablations': 'compare'}.get(name, name) }")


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
    """A sam run may ship as sam.pt or beside it (sam_3h.pt), never as another agent's file."""
    (tmp_path / "null").mkdir()  # a sam run's directory: the name is checked before its policy is read
    (tmp_path / "null" / "config.json").write_text(json.dumps({"agent": "sam"}))
    ship = _tool("ship_policy")
    for name in ("psm", "psm_3h", "sam_", "sam_3h.pt", "samx"):
        with pytest.raises(SystemExit):
            ship.main([str(tmp_path / "null"), "--name", name])
        assert "--name must be 'sam' or begin with 'sam_'" in capsys.readouterr().err
