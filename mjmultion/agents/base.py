"""The agent interfaces: an `Agent` acts on dm_env timesteps; a `GoalSource` picks long-term goals.

The modular navigator (`agents.modular`) is mapper + goal source + FMM local policy,
the paper's Fig. 2. Its goal source is asked for a long-term goal every 25 steps
(the paper's interval) with a `GoalRequest`: a frozen snapshot of what the navigator
knows (copies of the map, never the live one), the targets left, and the task reward and
number of steps since the previous request. A learned source (`agents.sac`) trains on
exactly these requests; `agents.decision.DecisionEnv` hands them to a learner one
decision at a time, through the same navigator code.

Everything an agent or a source may be called with is declared here; nothing is looked
up with getattr. Privileged knowledge (the scene's ground truth, for the oracle) is handed
over explicitly, only to agents that declare ``privileged = True``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import dm_env
import numpy as np

from mjmultion.camera import DEFAULT_CAMERA, CameraSpec
from mjmultion.geometry import GridSpec

LTG_INTERVAL = 25  # steps between long-term goals (the paper, section III-B)
LEARNED_AGENTS = ("sam", "psm", "msemexp", "sam_prior")  # agents.learned: a trained actor each
# the reward each learns with (`task.rewards`); sam_prior is SAM whose view also holds the map prior's potentials
REWARD_OF = {"sam": "sam", "psm": "psm", "msemexp": "msemexp", "sam_prior": "sam"}


@dataclass(frozen=True)
class EpisodeInfo:
    """What an agent may know at the start of an episode (made by `MultiONTask.episode_info`)."""

    scene: str
    k: int
    targets: tuple[str, ...]  # in the episode's order (PSM's sequence)
    max_steps: int
    found_mode: str = "auto"
    sequence: tuple[str, ...] | None = None  # set for pre-sequenced (PSM) episodes
    episode_id: int = 0
    camera: CameraSpec = DEFAULT_CAMERA  # the camera of the frames (the navigator's mapper is built from it)


@dataclass(frozen=True)
class GroundTruth:
    """Privileged knowledge of an episode (`MultiONTask.ground_truth`): only for agents that
    declare ``privileged = True`` (the oracle); a learned policy never sees it."""

    geodesics: object  # task.geodesics.Geodesics of the scene
    g_order: tuple[str, ...]  # the optimal class order of g
    rooms: tuple = ()  # (polygon [(x, y), ...], frozenset of the goal classes it holds) per room


@dataclass(frozen=True)
class MapSnapshot:
    """A copy of the semantic map at a decision: uint8 channels (values 0/1), SemExp's layout
    (`mapping.semantic_map`), and the grid they lie on."""

    channels: np.ndarray  # (NUM_CHANNELS, M, M) uint8
    grid: GridSpec

    def explored(self) -> np.ndarray:
        from mjmultion.mapping.semantic_map import EXPLORED
        return self.channels[EXPLORED] > 0

    def obstacles(self) -> np.ndarray:
        from mjmultion.mapping.semantic_map import OBSTACLES
        return self.channels[OBSTACLES] > 0

    def category(self, class_id: int) -> np.ndarray:
        from mjmultion.mapping.semantic_map import category_channel
        return self.channels[category_channel(class_id)] > 0


@dataclass(frozen=True)
class GoalRequest:
    """What a goal source sees at a decision (every LTG_INTERVAL steps, or when the last goal
    was reached or dropped), and, for the last one of an episode, how it ended.

    ``reward`` and ``steps`` cover the low-level steps since the previous request (the first
    request of an episode: 0 and 0). ``terminated``: the episode ended for real (all targets
    found, or a stop): do not bootstrap. ``truncated``: it hit the step limit (the timestep's
    discount is 1): bootstrap through it.
    """

    map: MapSnapshot
    pose: np.ndarray  # [x, y, yaw], a copy
    remaining: tuple[str, ...]  # classes still to find (PSM: only the current class)
    found: tuple[str, ...]
    targets: np.ndarray  # float32 multi-hot over the 16 classes of `remaining` (the policy's encoding)
    step: int  # low-level steps taken in the episode
    steps: int  # low-level steps since the previous request
    reward: float  # task reward summed (undiscounted) over those steps
    terminated: bool = False
    truncated: bool = False

    @property
    def last(self) -> bool:
        return self.terminated or self.truncated


class GoalSource(Protocol):
    """Picks long-term goals for the modular navigator."""

    name: str
    privileged: bool  # reset() is then handed the episode's GroundTruth

    def reset(self, info: EpisodeInfo, rng: np.random.Generator, truth: GroundTruth | None = None) -> None: ...

    def choose(self, request: GoalRequest) -> np.ndarray:
        """A bool mask of goal cells on request.map.grid."""
        ...

    def finish(self, request: GoalRequest) -> None:
        """The last request of an episode (its reward and how it ended); learners store it."""
        ...

    def planning_obstacles(self) -> np.ndarray | None:
        """Cells the local policy must avoid, on the map grid, instead of the mapped obstacles
        (None: plan on the semantic map, dilated as SemExp does)."""
        ...

    def train(self, mode: bool = True) -> None:
        """Training mode (a learner explores) or evaluation mode (it acts deterministically)."""
        ...


class SourceBase:
    """Defaults for the optional parts of the GoalSource protocol."""

    name = "source"
    privileged = False
    training = False

    def reset(self, info: EpisodeInfo, rng: np.random.Generator, truth: GroundTruth | None = None) -> None:
        self.info, self.rng = info, rng

    def finish(self, request: GoalRequest) -> None:
        pass

    def planning_obstacles(self) -> np.ndarray | None:
        return None

    def train(self, mode: bool = True) -> None:
        self.training = bool(mode)


class Agent(Protocol):
    """Acts on the dm_env timesteps of `mjmultion.load` (`mjmultion.runner.run_episode` drives it)."""

    name: str
    privileged: bool

    def reset(self, info: EpisodeInfo, timestep: dm_env.TimeStep, truth: GroundTruth | None = None) -> None: ...

    def act(self, timestep: dm_env.TimeStep) -> int: ...

    def finish(self, timestep: dm_env.TimeStep) -> None:
        """Called once on the episode's last timestep."""
        ...
