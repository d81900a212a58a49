"""Property-based: random valid action sequences on the smallest home keep the task's invariants.

Hypothesis draws an episode of Alderbrook's 2-ON file and a short sequence of actions (stop
included); after the reset and after every action the test checks: the base is inside the
apartment, out of the furniture and upright on the floor; the pose observation is the base's
pose and moved by the reported displacement; the step counter counts the actions; found and
targets split the episode's targets, found classes were within d_s when found and none left is
(the "auto" rule); the episode ends exactly on stop, on the last find (discount 0) or at the
step limit (discount 1); and no observation or reward is NaN.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import mjmultion
from mjmultion import catalog
from mjmultion.actions import Action
from mjmultion.geometry import wrap_angle
from mjmultion.scene import navgrid
from mjmultion.task.episodes import split_episodes

MAX_STEPS = 15
EPISODES = split_episodes("test", 2, ["Alderbrook"])


@pytest.fixture(scope="module")
def env():
    env = mjmultion.load("Alderbrook", k=2, episode=0, max_steps=MAX_STEPS)
    yield env
    env.close()


def _check(env, ts, steps: int, previous_pose) -> None:
    task, obs = env.task, ts.observation
    geo, robot = task.geo, task.robot
    for name, value in obs.items():
        assert np.isfinite(np.asarray(value, dtype=np.float64)).all(), name
    x, y, yaw = robot.pose()
    assert np.allclose(obs["pose"], [x, y, yaw], atol=1e-5) and -math.pi < yaw <= math.pi
    row, col = geo.grid.to_cell(x, y)
    assert geo.grid.contains(row, col) and not geo.obstacles[row, col]
    rooms = navgrid.rooms_mask(geo.grid, task.scene.meta["rooms"])
    reach = 5  # cells (0.25 m): a doorway lies between two rooms' polygons
    assert rooms[max(row - reach, 0):row + reach + 1, max(col - reach, 0):col + reach + 1].any()
    base = env.physics.named.data.xpos["robot/base"]
    assert abs(base[2]) < 0.02 and env.physics.named.data.xmat["robot/base"][8] > 0.99  # on the floor, upright
    if previous_pose is not None:
        dx, dy, dyaw = obs["displacement"]
        assert np.allclose([x - previous_pose[0], y - previous_pose[1]], [dx, dy], atol=1e-4)
        assert abs(wrap_angle(yaw - previous_pose[2] - dyaw)) < 1e-4
    stats = env.episode_stats()
    assert int(obs["step"]) == steps == stats["timesteps"]
    targets = catalog.multi_hot(list(stats["targets"]))
    assert np.array_equal(obs["targets"] + obs["found"], targets) and not (obs["targets"] * obs["found"]).any()
    found = {catalog.class_name(i + 1) for i in np.flatnonzero(obs["found"])}
    assert found == set(stats["found_steps"]) and all(0 <= s <= steps for s in stats["found_steps"].values())
    for c in stats["targets"]:  # auto rule: found as soon as within d_s
        if stats["found_steps"].get(c) == steps:
            assert geo.within_reach(c, x, y)
        elif c not in found:
            assert not geo.within_reach(c, x, y)


MOVES = [Action.MOVE_FORWARD, Action.TURN_LEFT, Action.TURN_RIGHT]


@settings(max_examples=10, deadline=None, derandomize=True)
@given(episode=st.integers(0, len(EPISODES) - 1), start=st.floats(0.0, 1.0, exclude_max=True),
       yaw=st.floats(-math.pi, math.pi), moves=st.lists(st.sampled_from(MOVES), min_size=MAX_STEPS, max_size=MAX_STEPS),
       stop_at=st.one_of(st.none(), st.integers(0, MAX_STEPS - 1)))
def test_random_action_sequences_keep_the_invariants(env, episode, start, yaw, moves, stop_at):
    """From any navigable cell (near a target too: found at the reset), moves then stop, or moves to the limit."""
    cells = np.argwhere(env.task.geo.navigable)
    x, y = (float(v) for v in env.task.geo.grid.to_world(*cells[int(start * len(cells))]))
    env.task.set_episode(dataclasses.replace(EPISODES[episode], start=(x, y, yaw)))
    actions = moves if stop_at is None else moves[:stop_at] + [Action.STOP]
    ts = env.reset()
    _check(env, ts, 0, None)
    steps = 0
    for a in actions:
        if ts.last():
            break
        pose = env.task.robot.pose()
        ts = env.step(int(a))
        steps += 1
        assert math.isfinite(ts.reward)
        _check(env, ts, steps, pose)
        stats = env.episode_stats()
        all_found = stats["success"]
        ends = a == Action.STOP or all_found or steps >= MAX_STEPS
        assert ts.last() == ends
        if ts.last():
            assert ts.discount == (0.0 if a == Action.STOP or all_found else 1.0)
