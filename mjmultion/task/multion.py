"""The MultiON task as a dm_control environment (paper, sections III-A, III-C and IV).

`load(scene, k, split, episode, seed, **options)` returns a `dm_env.Environment`
(dm_control's `control.Environment`) in the style of `suite.load`. The scene is
compiled with the robot once; each reset places the robot at an episode's start.
One step is one discrete action (0 stop, 1 move_forward, 2 turn_left,
3 turn_right), executed in physics by `robot.DiffDriveBase` inside `before_step`
(so the environment's own physics sub-steps are 0).

Observations: ``rgb`` (H, W, 3) uint8, ``depth`` (H, W) float32 metres (0 = no
reading), ``labels`` (H, W) uint8 class ids (``semantics="gt"``: the renderer's; ``"predicted"``:
the segmenter's, 0 where its confidence is below its threshold, `mapping.segmenter`), ``pose``
float32 [x, y, yaw] (ground truth or wheel odometry), ``targets`` / ``found`` float32 multi-hot over the 16
classes (targets not yet found / found), ``step`` int32, and ``displacement``
float32 [dx, dy, dyaw]: what the last action achieved in the world frame (SemExp's
collision check uses it).

Found rule ("auto", the paper's): a class is found as soon as the robot stands
within d_s = 1.0 m geodesic of one of its instances, checked at the start and
after every action; stop ends the episode. "stop" (MultiON's): a class counts
only when stop is called within d_s of it, and a stop that finds nothing ends the
episode. With ``reward="psm"`` the episode is pre-sequenced: only the current
class of the sequence (default: the episode's target order) can be found.
A found step is the number of actions taken when the class was found (0 = at the start).

Scenes: a shipped name, the path of an apartment's NAME.xml, or ``procedural:SEED``
(`scene.scene.load_scene`). Shipped scenes use their episode files; the others draw episodes
by the same rules on the fly (`episodes.stream_episodes`: ``episode=i`` is the i-th of the
stream for ``seed``; ``episode=None`` draws a fresh one at every reset from the task's rng).
"""

from __future__ import annotations

import dataclasses
import math
import os
from dataclasses import dataclass, field

import numpy as np
from dm_control import mujoco as dm_mujoco
from dm_control.rl import control
from dm_control.suite import base
from dm_env import specs

from mjmultion import catalog
from mjmultion.actions import NUM_ACTIONS, Action, check_action
from mjmultion.camera import DEFAULT_CAMERA, CameraSpec
from mjmultion.mapping.segmenter import SegmenterError, check_semantics, segmenter_for
from mjmultion.robot.base import CAMERA_NAME, DiffDriveBase
from mjmultion.robot.model import attach_robot
from mjmultion.scene.scene import SPLITS, Scene, load_scene
from mjmultion.sim.render import Renderer
from mjmultion.task import rewards
from mjmultion.task.episodes import (
    MAX_STEPS,
    MAX_STREAM_EPISODES,
    Episode,
    EpisodeError,
    check_starts,
    episodes_path,
    generate_scene_episodes,
    present_goal_classes,
    split_episodes,
    stream_episodes,
)
from mjmultion.task.geodesics import Geodesics, scene_geodesics

REWARDS = ("sam", "msemexp", "psm")
FOUND_MODES = ("auto", "stop")
POSE_SOURCES = ("gt", "odometry")


def check_seed(seed) -> int | None:
    """seed: None or a non-negative integer (a ValueError naming it otherwise)."""
    if seed is None:
        return None
    if isinstance(seed, (bool, np.bool_)) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be None or a non-negative integer, not {seed!r}")
    return int(seed)


def check_sequence(sequence) -> tuple[str, ...]:
    """A PSM sequence of class names (aliases allowed) -> catalogue names; a str is refused, not split."""
    if isinstance(sequence, str) or not isinstance(sequence, (list, tuple)):
        raise ValueError(f"sequence must be a list or tuple of class names, e.g. ('couch', 'bed'), not {sequence!r}")
    return tuple(catalog.class_by_name(c).name for c in sequence)


@dataclass(frozen=True)
class TaskOptions:
    width: int = 160
    height: int = 120
    pose_source: str = "gt"
    max_steps: int | None = None  # None: the paper's limit for k (600 / 1000 / 800)
    reward: str = "sam"
    process_bonus: float = 1.0  # the weight of eq. (5)'s n / N in SAM's reward (1: the paper's; see rewards)
    found_mode: str = "auto"
    sequence: tuple[str, ...] | None = None  # PSM's order; None: the episode's target order
    semantics: str = "gt"  # the labels observation: "gt" (the renderer's) or "predicted" (the segmenter's)
    segmenter: str | None = None  # the segmenter file for "predicted" (None: the shipped one)

    def validate(self) -> None:
        check_semantics(self.semantics)
        if self.segmenter is not None and not isinstance(self.segmenter, (str, os.PathLike)):
            raise ValueError(f"segmenter must be the path of a segmenter file or None, not {self.segmenter!r}")
        segmenter_for(self.semantics, self.segmenter)  # the file is checked before anything else is built
        for name, value, allowed in (("pose_source", self.pose_source, POSE_SOURCES),
                                     ("reward", self.reward, REWARDS), ("found_mode", self.found_mode, FOUND_MODES)):
            if value not in allowed:
                raise ValueError(f"unknown {name} {value!r}; choose one of {', '.join(allowed)}")
        for name in ("width", "height"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < 1:
                raise ValueError(f"{name} must be a positive integer, not {v!r}")
        if self.max_steps is not None and (isinstance(self.max_steps, bool) or
                                           not isinstance(self.max_steps, (int, np.integer)) or self.max_steps < 1):
            raise ValueError(f"max_steps must be a positive integer, not {self.max_steps!r}")
        if isinstance(self.process_bonus, bool) or not isinstance(self.process_bonus, (int, float, np.floating)) \
                or not (math.isfinite(self.process_bonus) and self.process_bonus >= 0):
            raise ValueError(f"process_bonus must be a number >= 0, not {self.process_bonus!r}")


@dataclass
class EpisodeState:
    episode: Episode
    sequence: tuple[str, ...]
    remaining: list[str]
    found_steps: dict[str, int] = field(default_factory=dict)
    step: int = 0
    path_length: float = 0.0
    collisions: int = 0
    dtg: dict[str, float] = field(default_factory=dict)
    reward: float = 0.0
    reward_terms: dict = field(default_factory=dict)  # the last step's reward in parts (SAM's), else {}
    stopped: bool = False
    displacement: tuple[float, float, float] = (0.0, 0.0, 0.0)


class MultiONTask(base.Task):
    """Find one instance of each of k target classes, in any order."""

    def __init__(self, scene: Scene, geo: Geodesics, k: int, episodes: list[Episode] | None, options: TaskOptions,
                 rng: np.random.Generator, fixed: Episode | None = None):
        """episodes: the list a reset draws from; None: a reset draws a fresh episode from the rules."""
        super().__init__(random=None)
        self.scene, self.geo, self.k, self.options = scene, geo, k, options
        self._episodes, self._fixed, self._rng = episodes, fixed, rng
        self._draws = 0  # episodes drawn on the fly since the last seed (their episode ids)
        self.max_steps = options.max_steps or MAX_STEPS.get(k, 1000)
        self._base: DiffDriveBase | None = None
        self._renderer: Renderer | None = None
        self._closed = False
        self.state: EpisodeState | None = None
        # The camera the observations come from: the mapper is built from it (MapConfig(camera=...)).
        self.camera: CameraSpec = dataclasses.replace(DEFAULT_CAMERA, width=int(options.width),
                                                      height=int(options.height))
        self._segmenter = segmenter_for(options.semantics, options.segmenter)
        if self._segmenter is not None and self._segmenter.frame != (self.camera.height, self.camera.width):
            raise SegmenterError(f"the segmenter {self._segmenter.path} takes {self._segmenter.frame} (height, width) "
                                 f"frames; this camera makes {(self.camera.height, self.camera.width)}")
        self._truth_labels: np.ndarray | None = None

    @property
    def robot(self) -> DiffDriveBase:
        """The robot's base (ground-truth pose, odometry); exists after the first reset."""
        return self._base

    # ---- episode life cycle ------------------------------------------------------------
    def seed(self, seed: int | None) -> None:
        self._rng = np.random.default_rng(check_seed(seed))
        self._draws = 0

    def set_episode(self, episode: Episode | None, sequence=None) -> None:
        """Run this episode (None: draw again) with this PSM sequence from the next reset on.

        Lets one compiled environment serve many episodes of its scene (the evaluation tool does).
        """
        if episode is not None and (episode.scene != self.scene.name or episode.k != self.k):
            raise ValueError(f"episode is a {episode.k}-ON episode of {episode.scene}, "
                             f"not a {self.k}-ON episode of {self.scene.name}")
        seq = check_sequence(sequence) if sequence else None
        self._fixed = episode
        self.options = dataclasses.replace(self.options, sequence=seq)

    def _setup(self, physics) -> None:
        if self._base is None:
            self._base = DiffDriveBase(physics.model.ptr, physics.data.ptr)
            cam = self.camera
            self._renderer = Renderer(physics.model.ptr, cam.width, cam.height, cam.hfov_deg, cam.depth_range)

    def _check_open(self) -> None:
        if self._closed:
            raise RuntimeError("this environment is closed; make a new one (mjmultion.load)")

    def initialize_episode(self, physics) -> None:
        self._check_open()
        self._setup(physics)
        if self._fixed is not None:
            ep = self._fixed
        elif self._episodes is None:
            ep = generate_scene_episodes(self.scene, self.geo, self.k, 1, self._rng, first_id=self._draws)[0]
            self._draws += 1
        else:
            ep = self._episodes[int(self._rng.integers(len(self._episodes)))]
        sequence = tuple(self.options.sequence or ep.targets)
        if sorted(sequence) != sorted(ep.targets):
            raise ValueError(f"sequence {sequence} is not an order of the episode's targets {ep.targets}")
        self.state = EpisodeState(ep, sequence, list(sequence))
        self._base.place(*ep.start)
        self._update_found(stop=False)
        self.state.dtg = self._dtg(self.state.remaining)

    def _dtg(self, classes) -> dict[str, float]:
        x, y, _ = self._base.pose()
        return {c: self.geo.dtg(c, x, y) for c in classes}

    def _candidates(self) -> list[str]:
        s = self.state
        return s.remaining[:1] if self.options.reward == "psm" else list(s.remaining)

    def _update_found(self, stop: bool) -> list[str]:
        """Mark the classes found now (auto mode: any time; stop mode: only on stop)."""
        s = self.state
        if self.options.found_mode == "stop" and not stop:
            return []
        x, y, _ = self._base.pose()
        new = [c for c in self._candidates() if self.geo.within_reach(c, x, y)]
        for c in new:
            s.found_steps[c] = s.step
            s.remaining.remove(c)
        return new

    def before_step(self, action, physics) -> None:
        if isinstance(action, np.ndarray) and action.shape == () and np.issubdtype(action.dtype, np.integer):
            action = action.item()  # dm_env agents often hand over 0-d arrays
        self._check_open()
        a = check_action(action)
        s = self.state
        before = list(s.remaining)
        result = self._base.execute(a)
        s.step += 1
        s.displacement = tuple(float(v) for v in result.displacement)
        s.path_length += float(np.hypot(result.displacement[0], result.displacement[1]))
        s.collisions += result.status == "blocked"
        stop = a == Action.STOP
        new = self._update_found(stop=stop)
        if stop:  # auto mode: stop ends the episode; stop mode: only a stop that finds nothing does
            s.stopped = self.options.found_mode == "auto" or not new
        now = self._dtg(before)
        prev = np.array([s.dtg[c] for c in before])
        cur = np.array([now[c] for c in before])
        s.reward_terms = {}
        if not before:
            s.reward = 0.0
        elif self.options.reward == "sam":
            s.reward_terms = rewards.sam_reward_terms(prev, cur, np.array([c in new for c in before]),
                                                      process_bonus=self.options.process_bonus)
            s.reward = s.reward_terms["total"]
        elif self.options.reward == "msemexp":
            s.reward = rewards.msemexp_reward(prev, cur)
        else:
            s.reward = rewards.psm_reward(prev[0], cur[0], before[0] in new, r_subgoal=rewards.R_SUBGOAL,
                                          alpha=rewards.ALPHA_PROCESS, cnr=rewards.CNR)
        s.dtg = {c: now[c] for c in s.remaining}

    def get_reward(self, physics) -> float:
        return float(self.state.reward)

    def get_termination(self, physics):
        s = self.state
        if not s.remaining or s.stopped:
            return 0.0
        if s.step >= self.max_steps:
            return 1.0  # truncated by the step limit
        return None

    # ---- observations -------------------------------------------------------------------
    def action_spec(self, physics):
        return specs.DiscreteArray(NUM_ACTIONS, dtype=np.int64, name="action")

    def observation_spec(self, physics):
        h, w = self.options.height, self.options.width
        return {
            "rgb": specs.Array((h, w, 3), np.uint8, name="rgb"),
            "depth": specs.Array((h, w), np.float32, name="depth"),
            "labels": specs.Array((h, w), np.uint8, name="labels"),
            "pose": specs.Array((3,), np.float32, name="pose"),
            "targets": specs.Array((catalog.NUM_CLASSES,), np.float32, name="targets"),
            "found": specs.Array((catalog.NUM_CLASSES,), np.float32, name="found"),
            "step": specs.Array((), np.int32, name="step"),
            "displacement": specs.Array((3,), np.float32, name="displacement"),
        }

    def get_observation(self, physics) -> dict:
        s = self.state
        frame = self._renderer.render(physics.data.ptr, CAMERA_NAME, passes=("rgb", "depth", "labels"))
        pose = self._base.odometry() if self.options.pose_source == "odometry" else self._base.pose()
        self._truth_labels = labels = frame.labels
        if self._segmenter is not None:
            ids, conf = self._segmenter(frame.rgb)
            labels = np.where(conf >= self._segmenter.threshold, ids, 0).astype(np.uint8)
        return {
            "rgb": frame.rgb, "depth": frame.depth, "labels": labels,
            "pose": np.asarray(pose, dtype=np.float32),
            "targets": catalog.multi_hot(s.remaining),
            "found": catalog.multi_hot(list(s.found_steps)),
            "step": np.asarray(s.step, dtype=np.int32),
            "displacement": np.asarray(s.displacement, dtype=np.float32),
        }

    # ---- what agents are told -----------------------------------------------------------------
    def episode_info(self):
        """The current episode's `agents.base.EpisodeInfo`: what any agent may know."""
        from mjmultion.agents.base import EpisodeInfo

        s = self.state
        psm = self.options.reward == "psm"
        return EpisodeInfo(scene=self.scene.ref, k=self.k, targets=tuple(s.episode.targets), max_steps=self.max_steps,
                           found_mode=self.options.found_mode, sequence=tuple(s.sequence) if psm else None,
                           episode_id=s.episode.episode_id, camera=self.camera)

    def ground_truth(self):
        """The current episode's privileged `agents.base.GroundTruth` (only for the oracle)."""
        from mjmultion.agents.base import GroundTruth

        return GroundTruth(self.geo, tuple(self.state.episode.g_order), rooms=self.scene.room_classes())

    # ---- bookkeeping for metrics -------------------------------------------------------------
    def episode_stats(self) -> dict:
        s = self.state
        if s is None:
            raise RuntimeError("no episode yet: call reset() first")
        order = sorted(s.found_steps, key=lambda c: (s.found_steps[c], s.sequence.index(c)))
        return {"scene": self.scene.name, "episode_id": s.episode.episode_id, "k": self.k,
                "targets": list(s.episode.targets), "sequence": list(s.sequence),
                "found_steps": dict(s.found_steps), "found_order": order, "success": not s.remaining,
                "timesteps": s.step, "path_length": s.path_length, "g": s.episode.g,
                "collisions": s.collisions, "stopped": s.stopped, "pose": self._base.pose().tolist()}

    def close(self) -> None:
        self._closed = True
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None


class MultiONEnvironment(control.Environment):
    """control.Environment with the task's bookkeeping and a seedable episode draw."""

    def episode_stats(self) -> dict:
        return self.task.episode_stats()

    @property
    def camera(self) -> CameraSpec:
        """The camera of the observations (build the mapper from it: ``MapConfig(camera=env.camera)``)."""
        return self.task.camera

    @property
    def semantics(self) -> str:
        """Where the labels observation comes from: "gt" or "predicted" (`mapping.segmenter`)."""
        return self.task.options.semantics

    @property
    def segmenter_sha(self) -> str | None:
        """The sha256 (16 hex digits) of the segmenter file behind predicted labels; None for "gt"."""
        return None if self.task._segmenter is None else self.task._segmenter.sha

    def truth_labels(self) -> np.ndarray | None:
        """The renderer's labels of the last observation's frame (for pictures beside predicted labels;
        an agent maps the ``labels`` observation)."""
        return self.task._truth_labels

    def close(self) -> None:
        self.task.close()
        super().close()


def load(scene: str, k: int = 2, split: str = "test", episode: int | Episode | None = None,
         seed: int | None = None, **options) -> MultiONEnvironment:
    """A MultiON environment for one scene (suite.load style).

    scene: a shipped scene's name (looked up in `split`), the path of an apartment's NAME.xml
    (NAME.json beside it) or ``procedural:SEED``.
    episode: None draws an episode of the scene at every reset (from `seed`); an int picks
    the scene's i-th k-ON episode (of the split's file for a shipped scene, of the scene's
    stream for `seed` otherwise); an `Episode` runs that episode.
    options: see `TaskOptions` (width, height, pose_source, max_steps, reward, found_mode, sequence,
    semantics, segmenter).
    """
    if split not in SPLITS:
        raise ValueError(f"unknown split {split!r}; splits are {', '.join(SPLITS)}")
    if isinstance(k, bool) or not isinstance(k, (int, np.integer)) or k < 1:
        raise ValueError(f"k must be a positive integer, not {k!r}")
    unknown = sorted(set(options) - set(TaskOptions.__dataclass_fields__))
    if unknown:
        raise TypeError(f"unknown option(s) {', '.join(unknown)}; options are "
                        f"{', '.join(TaskOptions.__dataclass_fields__)}")
    if options.get("sequence") is not None:
        options["sequence"] = check_sequence(options["sequence"])
    seed = check_seed(seed)
    if isinstance(options.get("segmenter"), os.PathLike):
        options["segmenter"] = os.fspath(options["segmenter"])
    opts = TaskOptions(**options)
    opts.validate()
    if episode is not None and not isinstance(episode, Episode) and (
            isinstance(episode, bool) or not isinstance(episode, (int, np.integer))):
        raise ValueError(f"episode must be an index, an Episode or None, not {episode!r}")
    sc = load_scene(scene, split, check=False)
    spec = sc.spec()
    attach_robot(spec)
    model = sc.compile_spec(spec)
    sc.check(model)  # the JSON against the model just compiled: no second compile
    geo = scene_geodesics(sc)
    present = present_goal_classes(geo)
    if k > len(present):
        raise ValueError(f"k={k} but scene {sc.name} holds only {len(present)} goal classes: {', '.join(present)}")
    fixed = episode if isinstance(episode, Episode) else None
    episodes: list[Episode] | None = []
    if fixed is None and sc.shipped:
        episodes = split_episodes(sc.split, k, [sc.name])
        if episode is not None:
            if not 0 <= episode < len(episodes):
                raise EpisodeError(f"scene {sc.name} has {len(episodes)} {k}-ON {sc.split} episodes; "
                                   f"episode {episode} does not exist")
            fixed = episodes[int(episode)]
    elif fixed is None:
        episodes = None  # drawn at every reset
        if episode is not None:
            if not 0 <= episode < MAX_STREAM_EPISODES:
                raise EpisodeError(f"scene {sc.name} draws its episodes on the fly, numbered "
                                   f"0..{MAX_STREAM_EPISODES - 1}; episode {episode} does not exist")
            fixed = stream_episodes(sc, geo, k, int(episode) + 1, seed)[int(episode)]
    elif fixed.k != k or fixed.scene != sc.name:
        raise ValueError(f"episode is a {fixed.k}-ON episode of {fixed.scene}, not a {k}-ON episode of {sc.name}")
    if isinstance(episode, Episode):  # the caller's: class aliases ("sofa") become catalogue names
        fixed = dataclasses.replace(fixed, targets=tuple(catalog.class_by_name(c).name for c in fixed.targets),
                                    g_order=tuple(catalog.class_by_name(c).name for c in fixed.g_order))
    for c in fixed.targets if fixed else ():
        if c not in present:
            raise ValueError(f"target {c!r} has no instance in scene {sc.name}")
    if sc.shipped and episodes:
        check_starts(episodes, geo, sc, f"episode file {episodes_path(sc.split, k)}")
    if isinstance(episode, Episode):
        if len(set(fixed.targets)) != len(fixed.targets):
            raise EpisodeError(f"the given episode's targets {list(fixed.targets)} repeat a class")
        check_starts([fixed], geo, sc, "the given episode")
    physics = dm_mujoco.Physics.from_model(dm_mujoco.wrapper.MjModel(model))
    task = MultiONTask(sc, geo, k, episodes, opts, np.random.default_rng(seed), fixed)
    return MultiONEnvironment(physics, task, n_sub_steps=0, legacy_step=False)
