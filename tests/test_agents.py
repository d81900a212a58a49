"""The modular navigator and the non-learned agents, on real episodes of a test apartment."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import mjmultion
from mjmultion import catalog
from mjmultion.agents import AGENTS, make_agent
from mjmultion.agents.base import LTG_INTERVAL
from mjmultion.agents.baselines import FrontierSource
from mjmultion.agents.modular import ModularNavigator
from mjmultion.runner import run_episode, start_episode

SCENE = "Birchwood"


class RecordingSource(FrontierSource):
    """A frontier source that records every request, as a learner would see them."""

    name = "recording"

    def __init__(self):
        super().__init__()
        self.requests, self.finished = [], []

    def reset(self, info, rng, truth=None):
        super().reset(info, rng, truth)
        self.requests.clear()

    def choose(self, request):
        self.requests.append(request)
        return super().choose(request)

    def finish(self, request):
        self.finished.append(request)


def test_unknown_agent_is_refused():
    with pytest.raises(ValueError, match="unknown agent 'sam2'.*random"):
        make_agent("sam2")
    assert {"random", "frontier", "oracle"} <= set(AGENTS)


def test_random_agent_is_seeded_and_never_stops():
    a, b = make_agent("random", seed=5), make_agent("random", seed=5)
    seq_a = [a.act(None) for _ in range(200)]
    assert seq_a == [b.act(None) for _ in range(200)]
    assert set(seq_a) == {1, 2, 3}


@pytest.mark.slow  # whole oracle episodes (10-30 s beside other work); CI runs -m slow
def test_oracle_succeeds_with_a_high_g_spl():
    results = []
    for episode in range(3):  # small frames: the oracle plans on the ground truth (the same steps at 160x120)
        env = mjmultion.load(SCENE, k=2, episode=episode, width=80, height=60)
        result, traj = run_episode(env, make_agent("oracle"))
        results.append(result)
        assert [c for _, c, _ in traj.found] == list(result.found_order)
    assert all(r.success for r in results)
    assert np.mean([r.g_spl for r in results]) > 0.75


@pytest.fixture(scope="module")
def frontier_episode():
    """One whole episode of the frontier agent (make_agent("frontier", seed=1), its source recording
    its requests): (result, source, agent), shared by the tests that read it."""
    source = RecordingSource()
    agent = ModularNavigator(source, rng=np.random.default_rng(1))
    result, _ = run_episode(mjmultion.load(SCENE, k=2, episode=2), agent)
    return result, source, agent


def test_frontier_agent_explores_and_finds(frontier_episode):
    result, _, _ = frontier_episode
    assert result.success and result.timesteps < 300 and result.path_length < 3 * result.g


def test_goal_source_is_asked_every_25_steps_with_the_reward_since_its_last_goal():
    env = mjmultion.load(SCENE, k=3, episode=3, max_steps=120)
    source = RecordingSource()
    agent = ModularNavigator(source, confirm=False)
    rewards = []
    ts, _ = start_episode(env, agent)
    while not ts.last():
        ts = env.step(agent.act(ts))
        rewards.append(ts.reward)
    agent.finish(ts)
    requests = source.requests + source.finished
    steps = [r.step for r in requests]
    assert steps[0] == 0 and requests[0].steps == 0 and requests[0].reward == 0.0
    assert all(0 < b - a <= LTG_INTERVAL for a, b in zip(steps, steps[1:]))
    assert any(b - a == LTG_INTERVAL for a, b in zip(steps, steps[1:]))
    assert [r.steps for r in requests[1:]] == [b - a for a, b in zip(steps, steps[1:])]
    # the rewards handed over add up to the environment's rewards, none lost, none twice
    assert sum(r.reward for r in requests) == pytest.approx(sum(rewards))
    # the step limit ended it: a truncation (bootstrap), not a termination
    last = source.finished[0]
    assert last.truncated and not last.terminated and last.last and last.step == 120
    assert not any(r.last for r in source.requests)


def test_a_goal_request_is_a_frozen_snapshot(frontier_episode):
    _, source, agent = frontier_episode
    first = source.requests[0]
    with pytest.raises(dataclasses.FrozenInstanceError):
        first.reward = 1.0
    # the map moved on while the snapshot did not
    assert first.map.explored().sum() < agent.semantic_map.explored().sum()
    assert not np.shares_memory(first.map.channels, agent.semantic_map.map)
    assert first.map.channels.dtype == np.uint8
    assert np.array_equal(first.targets, catalog.multi_hot(first.remaining))


def test_an_episode_that_finds_everything_ends_terminated(frontier_episode):
    result, source, _ = frontier_episode
    assert result.success
    last = source.finished[0]
    assert last.terminated and not last.truncated and last.remaining == ()
    assert not last.targets.any()


def test_the_oracle_is_handed_its_ground_truth_and_refuses_to_run_without_it():
    env = mjmultion.load(SCENE, k=2, episode=0)
    agent = make_agent("oracle")
    assert agent.privileged and not make_agent("frontier").privileged
    ts = env.reset()
    with pytest.raises(ValueError, match="ground truth"):
        agent.reset(env.task.episode_info(), ts)


def test_confirm_heads_for_a_mapped_target_instance():
    env = mjmultion.load(SCENE, k=2, episode=1)
    agent = make_agent("frontier")
    ts, _ = start_episode(env, agent)
    for _ in range(80):
        if ts.last():
            break
        ts = env.step(agent.act(ts))
        if agent.goal_kind == "confirm":
            cls = agent._confirm_class
            mapped = agent.semantic_map.category(catalog.class_id(cls))
            assert agent.goal_mask.any() and (agent.goal_mask <= mapped).all()
            return
    pytest.fail("no target instance was ever mapped and confirmed")


def test_the_navigator_maps_with_the_camera_of_the_task():
    env = mjmultion.load(SCENE, k=2, episode=0, width=80, height=60, max_steps=5)
    agent = make_agent("frontier")
    ts, info = start_episode(env, agent)
    assert info.camera == env.camera and info.camera.width == 80
    assert agent.semantic_map.config.camera == env.camera
    while not ts.last():
        ts = env.step(agent.act(ts))


def _corridor_request(remaining):
    """A synthetic 6 x 4 m map: the robot explored a corridor (y < 2 m); an open room west (x < 3 m)
    and a farther one east lie beyond it, each behind its own frontier blob along y = 2 m."""
    from mjmultion.agents.base import GoalRequest, MapSnapshot
    from mjmultion.geometry import GridSpec
    from mjmultion.mapping.semantic_map import EXPLORED, NUM_CHANNELS, OBSTACLES

    grid = GridSpec(0.0, 0.0, 80, 120)
    channels = np.zeros((NUM_CHANNELS, 80, 120), dtype=np.uint8)
    channels[EXPLORED, :40] = 1
    channels[OBSTACLES, 30:40, 59:61] = 1  # the wall between the rooms splits the frontier in two
    return GoalRequest(map=MapSnapshot(channels, grid), pose=np.array([2.0, 0.5, 0.0]), remaining=remaining,
                       found=(), targets=catalog.multi_hot(remaining), step=0, steps=0, reward=0.0)


def test_room_oracle_goes_to_the_frontier_of_a_room_that_holds_a_target():
    from mjmultion.agents.base import GroundTruth
    from mjmultion.agents.baselines import RoomOracleSource

    rooms = (((0, 0), (6, 0), (6, 2), (0, 2)), frozenset()),  # the corridor
    rooms += (((0, 2), (3, 2), (3, 4), (0, 4)), frozenset({"chair"})),  # west: nearer the robot
    rooms += (((3, 2), (6, 2), (6, 4), (3, 4)), frozenset({"bed"})),  # east
    env = mjmultion.load(SCENE, k=2, episode=0)
    env.reset()
    info = env.task.episode_info()
    explorer = FrontierSource()
    explorer.reset(info, np.random.default_rng(0))
    nearest = np.flatnonzero(explorer.choose(_corridor_request(("bed",))).any(axis=0))
    assert nearest.max() < 60  # the explorer takes the west blob, the nearer one
    # the room oracle heads east for the bed, west for the chair, and, for a class in no room, to
    # the nearest blob, as the explorer
    for remaining, east in ((("bed",), True), (("chair",), False), (("tv",), False)):
        source = RoomOracleSource()
        source.reset(info, np.random.default_rng(0), GroundTruth(None, (), rooms=rooms))
        cols = np.flatnonzero(source.choose(_corridor_request(remaining)).any(axis=0))
        assert len(cols) > 10 and (cols.min() > 60 if east else cols.max() < 60), remaining
    source = RoomOracleSource()
    with pytest.raises(ValueError, match="rooms"):
        source.reset(info, np.random.default_rng(0), GroundTruth(None, ()))


def test_a_scenes_rooms_hold_its_goal_objects():
    env = mjmultion.load(SCENE, k=2, episode=0)
    env.reset()
    rooms = env.task.ground_truth().rooms
    scene = env.task.scene
    assert len(rooms) == len(scene.meta["rooms"])
    assert set().union(*(held for _, held in rooms)) == set(scene.classes())
    for o in scene.objects:  # each object stands inside the polygon of the room it is listed in
        (x0, y0), (x1, y1) = np.min(rooms[o["room"]][0], axis=0), np.max(rooms[o["room"]][0], axis=0)
        assert x0 <= o["position"][0] <= x1 and y0 <= o["position"][1] <= y1
        assert o["class"] in rooms[o["room"]][1]
