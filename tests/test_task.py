"""The MultiON environment: dm_env and Gymnasium conformance, determinism, found rule, bad input."""

from __future__ import annotations

import gzip
import unittest

import gymnasium
import numpy as np
import pytest
from dm_env import test_utils
from gymnasium.utils.env_checker import check_env

import mjmultion
from mjmultion import catalog
from mjmultion.robot.base import check_action
from mjmultion.scene import navgrid
from mjmultion.scene.scene import SceneError, list_scenes, load_scene
from mjmultion.task import rewards
from mjmultion.task.episodes import (
    MIN_START_DTG,
    Episode,
    EpisodeError,
    episodes_path,
    generate_scene_episodes,
    load_episodes,
    present_goal_classes,
    split_episodes,
)
from mjmultion.task.geodesics import scene_geodesics

SCENE = "Alderbrook"


def _env(**kw):
    kw.setdefault("seed", 0)
    return mjmultion.load(SCENE, **kw)


class DmEnvConformance(test_utils.EnvironmentTestMixin, unittest.TestCase):
    def make_object_under_test(self):
        return _env(k=2, max_steps=15)


def test_gymnasium_checker_passes():
    env = gymnasium.make("MjMultiON-v0", scene=SCENE, k=2, max_steps=15)
    check_env(env.unwrapped, skip_render_check=True)
    obs, info = env.reset(seed=3)
    assert set(obs) == {"rgb", "depth", "labels", "pose", "targets", "found", "step", "displacement"}
    assert obs["targets"].sum() == 2 and info["k"] == 2
    env.close()


def _run(env, actions):
    out = [env.reset()]
    out += [env.step(a) for a in actions]
    return out


def test_same_seed_same_actions_same_observations():
    actions = [1, 1, 2, 1, 3, 1, 1, 2, 2, 1]
    a, b = _run(_env(k=2, seed=11), actions), _run(_env(k=2, seed=11), actions)
    for ta, tb in zip(a, b):
        assert ta.reward == tb.reward
        for key in ta.observation:
            np.testing.assert_array_equal(ta.observation[key], tb.observation[key], err_msg=key)
    c = _run(_env(k=2, seed=12), actions)
    assert not all(np.array_equal(x.observation["pose"], y.observation["pose"]) for x, y in zip(a, c))


def test_observations_do_not_share_memory_between_steps():
    env = _env(k=2)
    first = env.reset().observation
    second = env.step(1).observation
    for key in first:
        assert not np.shares_memory(first[key], second[key]), key


def _steps_with_distances(env, actions):
    """Each action's timestep with the ground-truth distances to the classes remaining before it, before and
    after it, and which of them it found: what SAM's reward is computed from."""
    env.reset()
    geo, task = env.task.geo, env.task
    for action in actions:
        remaining = list(task.state.remaining)
        x, y, _ = task._base.pose()
        before = np.array([geo.dtg(c, x, y) for c in remaining])
        ts = env.step(action)
        x, y, _ = task._base.pose()
        after = np.array([geo.dtg(c, x, y) for c in remaining])
        yield ts, before, after, np.array([c not in task.state.remaining for c in remaining])


def test_reward_matches_the_paper_from_ground_truth_distances():
    env = _env(k=3, episode=0)
    for ts, before, after, found in _steps_with_distances(env, (1, 1, 2, 1, 1, 3, 1)):
        assert ts.reward == pytest.approx(rewards.sam_reward(before, after, found))
        assert env.task.state.reward_terms == pytest.approx(rewards.sam_reward_terms(before, after, found))


def test_the_process_bonus_option_weighs_eq5s_n_over_N():
    """process_bonus=0 (the ablation): the same steps pay SAM's reward without n / N, from real distances."""
    paid = 0
    for ts, before, after, found in _steps_with_distances(_env(k=3, episode=0, process_bonus=0.0), (1, 1, 2, 1, 1)):
        terms = rewards.sam_reward_terms(before, after, found)
        assert ts.reward == pytest.approx(terms["total"] - rewards.ALPHA_PROCESS * terms["n"] / terms["N"])
        paid += terms["n"] > 0
    assert paid > 0  # some step brought a class nearer, so the two rewards differed
    for bad in (-1.0, float("nan"), True):
        with pytest.raises(ValueError, match="process_bonus must be"):
            _env(process_bonus=bad)


def _free_geodesic_from(nav, obj, objects):
    """Geodesic distance (m) from an object's footprint through free space, as the found rule uses."""
    foot = navgrid.footprint_mask(nav.grid, obj)
    return navgrid.geodesic(foot, ~nav.obstacles & nav.inside, nav.grid.res)


def test_found_fires_at_one_metre_and_not_at_one_point_two():
    scene = load_scene(SCENE, "test")
    geo = scene_geodesics(scene)
    nav = navgrid.NavGrid(geo.grid, geo.obstacles, navgrid.rooms_mask(geo.grid, scene.meta["rooms"]), geo.navigable)
    cls = next(c for c in ("bed", "couch", "toilet", "tv") if c in geo.classes())
    objs = [o for o in scene.objects if o["class"] == cls]
    others = [c for c in present_goal_classes(geo) if c != cls]
    for obj in objs:
        dist = _free_geodesic_from(nav, obj, scene.objects)
        near = np.argwhere(geo.navigable & (dist > 0.9) & (dist < 0.99))
        far = np.argwhere(geo.navigable & (dist > 1.15) & (dist < 1.25))
        far = [c for c in far if all(not geo.regions[i][tuple(c)] for i in geo.instances_of(cls))]
        if len(near) and len(far):
            break
    else:
        pytest.skip("no cells at the wanted distances")
    for cell, expect in ((near[0], True), (far[0], False)):
        x, y = (float(v) for v in geo.grid.to_world(*cell))
        ep = Episode(SCENE, 0, 2, (x, y, 0.0), (cls, others[0]), 0, 1.0, (cls, others[0]))
        env = mjmultion.load(SCENE, k=2, episode=ep)
        ts = env.reset()
        assert (ts.observation["found"][catalog.class_id(cls) - 1] == 1.0) == expect
        ts = env.step(2)  # a turn on the spot changes nothing
        assert (cls in env.episode_stats()["found_steps"]) == expect


def test_stop_mode_counts_only_on_stop_and_a_wrong_stop_ends_the_episode():
    env = _env(k=2, episode=0, found_mode="stop")
    env.reset()
    ts = env.step(0)  # the start is >= 1.5 m from every target: this stop finds nothing
    assert ts.last() and ts.discount == 0.0
    assert env.episode_stats()["success"] is False and env.episode_stats()["found_steps"] == {}


def test_step_limit_truncates_and_auto_stop_terminates():
    env = _env(k=2, max_steps=4)
    env.reset()
    steps = [env.step(2) for _ in range(4)]
    assert [s.last() for s in steps] == [False, False, False, True]
    assert steps[-1].discount == 1.0
    env.reset()
    ts = env.step(0)
    assert ts.last() and ts.discount == 0.0


def test_odometry_pose_follows_the_base():
    env = _env(k=2, episode=4, pose_source="odometry")
    env.reset()
    for a in (2, 1, 1, 3, 1):
        ts = env.step(a)
    assert env.episode_stats()["collisions"] == 0  # on free floor: bumps make the wheels slip
    odo, gt = ts.observation["pose"], np.asarray(env.task._base.pose(), dtype=np.float32)
    assert np.hypot(*(odo[:2] - gt[:2])) < 0.05 and abs(odo[2] - gt[2]) < np.radians(3)


def test_psm_finds_only_the_current_class_of_the_sequence():
    env = _env(k=2, episode=2, reward="psm")
    ts = env.reset()
    first = env.task.state.sequence[0]
    assert ts.observation["targets"].sum() == 2
    assert env.task._candidates() == [first]


@pytest.mark.parametrize("action", [4, -1, 1.5, float("nan"), True, "1", None, np.float32(1.0)])
def test_bad_actions_raise(action):
    env = _env(k=2)
    env.reset()
    with pytest.raises(ValueError, match="action"):
        env.step(action)


def test_good_actions_of_integer_types_are_accepted():
    env = _env(k=2)
    env.reset()
    for a in (1, np.int64(2), np.int32(3), np.array(1)):
        assert env.step(a).observation["step"] >= 1
    assert int(check_action(np.int64(2))) == 2


def test_bad_load_arguments_raise_clear_errors(tmp_path):
    with pytest.raises(SceneError, match="unknown scene"):
        mjmultion.load("Atlantis")
    with pytest.raises(SceneError, match="unknown scene"):
        mjmultion.load(SCENE, split="train")  # a test scene is not in the train split
    with pytest.raises(ValueError, match="goal classes"):
        mjmultion.load(SCENE, k=7)
    with pytest.raises(ValueError, match="unknown reward"):
        _env(reward="dense")
    with pytest.raises(TypeError, match="unknown option"):
        _env(colour=True)
    with pytest.raises(catalog.UnknownClassError, match="unicorn"):
        _env(sequence=("unicorn", "chair"))
    with pytest.raises(EpisodeError, match="does not exist"):
        _env(episode=100000)
    bad = tmp_path / "test_2on.json.gz"
    bad.write_bytes(b"not a gzip file")
    with pytest.raises(EpisodeError, match="corrupt"):
        load_episodes(bad)
    with gzip.open(bad, "wt") as f:
        f.write('{"version": 1, "episodes": [{"scene": "x"}]}')
    with pytest.raises(EpisodeError, match="episode 0 .*lacks episode_id, k, start"):
        load_episodes(bad)
    with pytest.raises(EpisodeError, match="does not exist"):
        split_episodes("test", 7)


# ---- the shipped episode datasets ---------------------------------------------------------
def test_test_split_follows_the_protocol():
    for k in (2, 3):
        eps = split_episodes("test", k)
        assert {s: sum(e.scene == s for e in eps) for s in list_scenes("test")} == dict.fromkeys(
            list_scenes("test"), 200)
    four = split_episodes("test", 4)
    assert four and all(len(present_goal_classes(scene_geodesics(load_scene(s, "test")))) >= 4
                        for s in {e.scene for e in four})
    train = split_episodes("train", 2) + split_episodes("train", 3)
    assert len(train) == 1000 and {e.scene for e in train} == set(list_scenes("train"))


@pytest.mark.parametrize("k", [2, 3, 4])
def test_episodes_are_valid(k):
    eps = [e for e in split_episodes("test", k) if e.scene == SCENE][:40]
    geo = scene_geodesics(load_scene(SCENE, "test"))
    for e in eps:
        x, y, yaw = e.start
        row, col = geo.grid.to_cell(x, y)
        assert geo.navigable[row, col] and -np.pi <= yaw <= np.pi
        assert len(set(e.targets)) == k and set(e.targets) <= set(catalog.GOAL_CLASSES)
        dtg = [geo.dtg(c, x, y) for c in e.targets]
        assert min(dtg) >= MIN_START_DTG and np.isfinite(dtg).all()
        # g reaches every class: at least the farthest single one, at most going to each from the start and back
        assert max(dtg) * 0.97 <= e.g <= 2 * sum(dtg) + 1e-6
        assert sorted(e.g_order) == sorted(e.targets)


def test_episodes_regenerate_identically():
    name = list_scenes("test")[0]
    scene = load_scene(name, "test")
    rng = np.random.default_rng([0, 2, 0])  # tools/generate_episodes.py: (seed, k, scene index)
    ours = generate_scene_episodes(scene, scene_geodesics(scene), 2, 5, rng)
    shipped = [e for e in load_episodes(episodes_path("test", 2)) if e.scene == name][:5]
    assert ours == shipped
