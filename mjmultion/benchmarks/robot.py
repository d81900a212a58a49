"""Timing of the actions' physics: how many milliseconds one discrete action costs."""

from __future__ import annotations

import time
from pathlib import Path

import mujoco
import numpy as np

from mjmultion.actions import Action
from mjmultion.robot.base import DiffDriveBase
from mjmultion.robot.model import attach_robot, floor_world, load_scene_with_robot


def bench_actions(scene_xml: str | Path | None = None, start=(0.0, 0.0, 0.0), repeats: int = 20) -> dict:
    """Median wall-clock milliseconds (time.perf_counter) of forward and turn actions.

    On free floor by default, or in a scene file from a free `start` pose; the robot
    alternates forward steps with turns so that it stays near `start`.
    """
    if scene_xml is None:
        spec = floor_world()
        attach_robot(spec)
        model = spec.compile()
    else:
        model = load_scene_with_robot(scene_xml)
    data = mujoco.MjData(model)
    robot = DiffDriveBase(model, data)
    robot.place(*start)
    times: dict[int, list[float]] = {Action.MOVE_FORWARD: [], Action.TURN_LEFT: [], Action.TURN_RIGHT: []}
    steps: dict[int, list[int]] = {k: [] for k in times}
    plan = [Action.MOVE_FORWARD, Action.TURN_LEFT] * 6 + [Action.MOVE_FORWARD, Action.TURN_RIGHT] * 6
    for _ in range(max(1, repeats // 12)):
        robot.place(*start)
        for act in plan:
            t = time.perf_counter()
            res = robot.execute(act)
            times[act].append((time.perf_counter() - t) * 1e3)
            steps[act].append(res.physics_steps)
    t = time.perf_counter()
    for _ in range(500):
        mujoco.mj_step(model, data)
    step_us = (time.perf_counter() - t) / 500 * 1e6
    turns = times[Action.TURN_LEFT] + times[Action.TURN_RIGHT]
    return {
        "forward_action_ms": float(np.median(times[Action.MOVE_FORWARD])),
        "turn_action_ms": float(np.median(turns)),
        "forward_steps": float(np.median(steps[Action.MOVE_FORWARD])),
        "turn_steps": float(np.median(steps[Action.TURN_LEFT] + steps[Action.TURN_RIGHT])),
        "physics_step_us": step_us,
        "ngeom": int(model.ngeom),
    }
