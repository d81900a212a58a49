"""Run one episode of an agent in an environment and score it with the paper's metrics.

The episode runner lies below both `agents` (the decision environment starts its episodes with
`start_episode`, the trainer evaluates with `run_episode`) and `evaluation`: it needs only the task
and the `Agent` protocol, which it names for typing alone."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from mjmultion.task.metrics import EpisodeResult, stuck_steps
from mjmultion.task.multion import MultiONEnvironment
from mjmultion.task.shortest import ordered_path_length

if TYPE_CHECKING:  # the protocol only: the runner stays below agents/
    from mjmultion.agents.base import Agent


@dataclass
class Trajectory:
    """What happened, step by step: poses (ground truth), actions, and when each class was found."""

    poses: list = field(default_factory=list)  # [x, y, yaw] after reset and after every action
    actions: list = field(default_factory=list)
    found: list = field(default_factory=list)  # (step, class, [x, y]) in the order found


def start_episode(env: MultiONEnvironment, agent: Agent):
    """Reset the environment and the agent (the ground truth only to a privileged agent);
    returns (timestep, EpisodeInfo)."""
    ts = env.reset()
    info = env.task.episode_info()
    agent.reset(info, ts, env.task.ground_truth() if agent.privileged else None)
    return ts, info


def ordered_length(env: MultiONEnvironment, order) -> float:
    """Shortest length that reaches the classes in a given order (PSM's optimal path, MultiON's SPL)."""
    geo, ep = env.task.geo, env.task.state.episode
    return ordered_path_length(geo.graph(), geo.cell(ep.start[0], ep.start[1]),
                               {c: geo.class_region(c) for c in order}, order)


def run_episode(env: MultiONEnvironment, agent: Agent,
                on_step: Callable[[object, Agent, Trajectory], None] | None = None) -> tuple[EpisodeResult, Trajectory]:
    """Reset, act until the episode ends, and score it. on_step(timestep, agent, trajectory) is called
    after the reset and after every action (rollouts record frames with it)."""
    ts, info = start_episode(env, agent)
    traj = Trajectory()
    seen: set[str] = set()

    def record(ts):
        pose = env.task.robot.pose()
        traj.poses.append([float(v) for v in pose])
        for c, step in sorted(env.task.state.found_steps.items(), key=lambda kv: kv[1]):
            if c not in seen:
                seen.add(c)
                traj.found.append((int(step), c, [float(pose[0]), float(pose[1])]))
        if on_step is not None:
            on_step(ts, agent, traj)

    record(ts)
    while not ts.last():
        action = agent.act(ts)
        traj.actions.append(int(action))
        ts = env.step(action)
        record(ts)
    agent.finish(ts)
    stats = env.episode_stats()
    d_ordered = ordered_length(env, info.sequence) if info.sequence else None
    result = EpisodeResult.make(agent.name, info.k, info.scene, info.episode_id, info.targets, stats["found_steps"],
                                stats["timesteps"], stats["path_length"], stats["g"], sequence=info.sequence,
                                d_ordered=d_ordered,
                                extra={"collisions": stats["collisions"], "stopped": stats["stopped"],
                                       "g_order": list(env.task.state.episode.g_order),
                                       "stuck_steps": stuck_steps(traj.poses),
                                       **({"escapes": agent.escapes} if hasattr(agent, "escapes") else {})})
    return result, traj


def poses_array(traj: Trajectory) -> np.ndarray:
    return np.asarray(traj.poses, dtype=np.float64).reshape(-1, 3)
