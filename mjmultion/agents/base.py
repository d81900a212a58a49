"""The agent interfaces: an `Agent` acts on dm_env timesteps; a `GoalSource` picks long-term goals.

The modular navigator (`agents.modular`) is mapper + goal source + FMM local policy,
the paper's Fig. 2. Its goal source is asked for a long-term goal every 25 steps
(the paper's interval) with the map, the pose and the remaining targets, and is handed
the task reward accumulated since its previous goal, so that a learned source
(SAC, a later stage) can train on exactly what the navigator sees.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import dm_env
import numpy as np

LTG_INTERVAL = 25  # steps between long-term goals (the paper, section III-B)


@dataclass(frozen=True)
class EpisodeInfo:
    """What an agent may know at the start of an episode."""

    scene: str
    k: int
    targets: tuple[str, ...]  # in the episode's order (PSM's sequence)
    max_steps: int
    found_mode: str = "auto"
    sequence: tuple[str, ...] | None = None  # set for pre-sequenced (PSM) episodes
    episode_id: int = 0
    g_order: tuple[str, ...] = ()  # the optimal order of g (privileged: only the oracle reads it)


class Agent(Protocol):
    name: str

    def reset(self, info: EpisodeInfo, timestep: dm_env.TimeStep) -> None: ...

    def act(self, timestep: dm_env.TimeStep) -> int: ...


@dataclass
class GoalRequest:
    """What a goal source sees every LTG_INTERVAL steps."""

    semantic_map: object  # mapping.SemanticMap (full map, grid, local window)
    pose: np.ndarray  # [x, y, yaw]
    remaining: tuple[str, ...]  # target classes not yet found
    found: tuple[str, ...]
    step: int
    reward_since_last: float  # task reward accumulated since the previous request
    done: bool = False  # the episode ended (the last call of an episode, for learners)


class GoalSource(Protocol):
    name: str

    def reset(self, info: EpisodeInfo) -> None: ...

    def choose(self, request: GoalRequest) -> np.ndarray:
        """A bool mask of goal cells on request.semantic_map.grid."""
        ...
