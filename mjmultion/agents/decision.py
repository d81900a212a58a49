"""A decision-level Gymnasium environment: one step is one long-term goal.

`DecisionEnv.step(action)` turns the action into a goal (`view.GoalDecoder`) and runs the task,
the mapper, the local policy and the confirm logic of `ModularNavigator` (its `observe` /
`set_goal` / `plan`, the code evaluation runs) until the navigator asks for the next goal or the
episode ends. It returns:

- the policy's next view: ``{"map": uint8 (40, S, S), "targets": float32 (16,)}`` (`view.policy_view`;
  targets = the multi-hot of the classes left, PSM: only the current class);
- the task reward summed, undiscounted, over the low-level steps of the decision (the learner
  discounts a decision of n steps by gamma ** (n / 25), see `agents.sac`); the steps of a confirm
  stretch belong to the decision that led there. With ``bonus_per="decision"`` (SAM only; the
  shipped SAM's recipe) the task pays eq. (5)'s n / N at no step and the decision gains it once instead, over
  the classes remaining at its start (`rewards.decision_bonus`);
- ``terminated`` (all targets found, or a stop) and ``truncated`` (the step limit);
- ``info``: ``steps`` (low-level steps of this decision), and at the episode's end flat numbers
  for logging: ``success``, ``found``, ``k``, ``timesteps``, ``path_length``, ``g``, ``g_spl``.

With a ``teacher`` (a goal source, privileged or not), `teacher_action` gives its choice for the
pending decision as an action (the learner's prior data).

Scenes: each reset draws one from ``scenes`` (names of the split, apartment paths or
``procedural:SEED``) or, with probability ``fresh``, a new procedural apartment
``procedural:<seed>`` from ``fresh_seeds``; k is drawn from ``ks``; the episode is drawn by the
episode rules from the env's generator (never from the shipped episode files, which stay held
out for evaluation). One environment (a compiled scene and a GL context) is kept per (scene, k),
a few at a time. Under ``gymnasium.vector.AsyncVectorEnv`` each process has its own.
"""

from __future__ import annotations

from collections import OrderedDict

import gymnasium
import numpy as np
from gymnasium import spaces

from mjmultion import catalog
from mjmultion.agents.base import GoalRequest, SourceBase
from mjmultion.agents.modular import ModularNavigator
from mjmultion.agents.view import GoalDecoder, ViewConfig
from mjmultion.mapping.segmenter import SegmenterError
from mjmultion.runner import start_episode
from mjmultion.task import rewards
from mjmultion.task.episodes import generate_scene_episodes
from mjmultion.task.multion import REWARDS

TEACHERS = ("frontier", "oracle", "room_oracle")
BONUS_PER = ("step", "decision")  # where eq. (5)'s n / N is paid: each low-level step (the paper's) or each decision
MAX_ENVS = 4  # compiled scenes kept per process


def check_bonus_per(bonus_per: str, reward: str) -> None:
    """Refuse an unknown bonus_per, or one other than "step" for a reward without eq. (5)'s n / N."""
    if bonus_per not in BONUS_PER:
        raise ValueError(f"unknown bonus_per {bonus_per!r}; choose one of {', '.join(BONUS_PER)}")
    if bonus_per != "step" and reward != "sam":
        raise ValueError(f"bonus_per moves eq. (5)'s n / N of SAM's reward; {reward}'s reward has none")


class DecisionEnv(gymnasium.Env):
    metadata = {"render_modes": []}

    def __init__(self, scenes, ks=(2, 3), split: str = "train", reward: str = "sam",
                 view: ViewConfig | dict | None = None, seed: int = 0, fresh: float = 0.0,
                 fresh_seeds: tuple[int, int] = (100_000, 1_000_000), max_steps: int | None = None,
                 width: int = 160, height: int = 120, teacher: str | None = None, process_bonus: float = 1.0,
                 bonus_per: str = "step", env_options: dict | None = None, map_prior=None):
        import mjmultion  # noqa: F401 - registers the scenes' loader

        if isinstance(scenes, str):
            scenes = [scenes]
        if not scenes and fresh < 1.0:
            raise ValueError("DecisionEnv needs scenes, or fresh=1.0 (only new procedural apartments)")
        if not 0.0 <= fresh <= 1.0:
            raise ValueError(f"fresh is a probability in [0, 1], got {fresh!r}")
        if reward not in REWARDS:
            raise ValueError(f"unknown reward {reward!r}; choose one of {', '.join(REWARDS)}")
        check_bonus_per(bonus_per, reward)
        self.scenes, self.ks, self.split, self.reward = list(scenes), tuple(ks), split, reward
        self.fresh, self.fresh_seeds, self.max_steps = float(fresh), fresh_seeds, max_steps
        self.size, self.process_bonus, self.bonus_per = (width, height), process_bonus, bonus_per
        self.env_options = dict(env_options or {})  # more options of mjmultion.load (the semantics)
        if self.env_options:
            from mjmultion.task.multion import TaskOptions

            TaskOptions(**self.env_options).validate()  # a bad option or segmenter file: said now, not per episode
        self.view = view if isinstance(view, ViewConfig) else ViewConfig(**(view or {}))
        s = self.view.size
        self.observation_space = spaces.Dict({"map": spaces.Box(0, 1, (self.view.channels, s, s), np.uint8),
                                              "targets": spaces.Box(0.0, 1.0, (catalog.NUM_CLASSES,), np.float32)})
        self.action_space = spaces.Box(-1.0, 1.0, (2,), np.float32)
        self._rng = np.random.default_rng(seed)
        self._envs: OrderedDict = OrderedDict()
        self.nav = ModularNavigator(SourceBase(), name=reward, rng=self._rng)
        prior = None
        if self.view.prior:  # sam_prior: the map prior's potentials in the view
            from mjmultion.prior.net import load_prior

            prior = load_prior(map_prior)
        self.decoder = GoalDecoder(self.view, prior)
        self.teacher = _teacher(teacher)
        self.env, self.timestep, self.request = None, None, None
        self._dtg_start: dict = {}  # the remaining classes' distances when the pending decision was asked for

    # ---- environments ------------------------------------------------------------------------
    def _scene(self) -> str:
        if self.fresh > 0 and (not self.scenes or self._rng.random() < self.fresh):
            return f"procedural:{int(self._rng.integers(*self.fresh_seeds))}"
        return self.scenes[int(self._rng.integers(len(self.scenes)))]

    def _load(self, scene: str, k: int):
        import mjmultion

        key = (scene, k)
        if key in self._envs:
            self._envs.move_to_end(key)
            return self._envs[key]
        options = {"reward": self.reward, "width": self.size[0], "height": self.size[1],
                   "process_bonus": self.process_bonus if self.bonus_per == "step" else 0.0}
        if self.max_steps is not None:
            options["max_steps"] = self.max_steps
        env = mjmultion.load(scene, k=k, split=self.split, **options, **self.env_options)
        self._envs[key] = env
        while len(self._envs) > MAX_ENVS:
            self._envs.popitem(last=False)[1].close()
        return env

    # ---- Gymnasium ---------------------------------------------------------------------------
    def observation(self, request: GoalRequest) -> dict:
        return {"map": self.decoder.view(request), "targets": request.targets.copy()}

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        if seed is not None:
            self._rng = np.random.default_rng(seed)
            self.nav.rng = self._rng
        while True:
            scene = self._scene()
            k = self.ks[int(self._rng.integers(len(self.ks)))]
            try:
                env = self._load(scene, k)
            except SegmenterError:
                raise
            except ValueError:  # a fresh apartment without k goal classes: draw again
                if scene.startswith("procedural:"):
                    continue
                raise
            break
        task = env.task
        episode = generate_scene_episodes(task.scene, task.geo, k, 1, self._rng)[0]
        task.set_episode(episode)  # PSM: the episode's target order is the sequence
        self.env = env
        self.timestep, info = start_episode(env, self.nav)
        if self.teacher is not None:
            self.teacher.reset(info, self._rng, task.ground_truth() if self.teacher.privileged else None)
        self.request = self.nav.observe(self.timestep)
        while self.request is None:  # a target in view at the start: confirm it first
            self._low_level_step()
            if self.timestep.last():  # found everything while confirming: start another episode
                return self.reset(options=options)
            self.request = self.nav.observe(self.timestep)
        self._dtg_start = dict(task.state.dtg)
        return self.observation(self.request), {"scene": task.scene.ref, "k": k}

    def _decision_bonus(self) -> float:
        """With bonus_per="decision": eq. (5)'s n / N over the decision that just ended (and restart
        its count); 0 with "step", where the task paid it step by step."""
        if self.bonus_per == "step":
            return 0.0
        start, now = self._dtg_start, self.env.task.state.dtg  # the remaining classes' distances
        self._dtg_start = dict(now)
        classes = list(start)  # never empty: a decision is only asked for while classes remain
        return rewards.decision_bonus([start[c] for c in classes], [now.get(c, start[c]) for c in classes],
                                      [c not in now for c in classes], process_bonus=self.process_bonus)

    def _low_level_step(self) -> None:
        self.timestep = self.env.step(self.nav.plan(self.timestep))

    def teacher_action(self) -> np.ndarray:
        """The teacher's decision for the pending request, as an action (prior data for the learner)."""
        if self.teacher is None:
            raise RuntimeError("this DecisionEnv has no teacher (DecisionEnv(..., teacher='frontier'))")
        if self.request is None:
            raise RuntimeError("the episode is over (or never started): call reset()")
        return self.decoder.encode(self.teacher.choose(self.request), self.request)

    def step(self, action):
        if self.request is None:
            raise RuntimeError("the episode is over (or never started): call reset()")
        self.nav.set_goal(self.decoder.decode(action, self.request))
        while True:
            self._low_level_step()
            if self.timestep.last():
                self.request = None
                last = self.nav.finish(self.timestep)
                stats = self.env.episode_stats()
                g, p = float(stats["g"]), float(stats["path_length"])
                info = {"steps": last.steps, "success": bool(stats["success"]), "found": len(stats["found_steps"]),
                        "k": int(stats["k"]), "timesteps": int(stats["timesteps"]), "path_length": p, "g": g,
                        "g_spl": float(stats["success"]) * g / max(g, p, 1e-9)}
                reward = last.reward + self._decision_bonus()
                return self.observation(last), reward, last.terminated, last.truncated, info
            request = self.nav.observe(self.timestep)
            if request is not None:
                self.request = request
                reward = request.reward + self._decision_bonus()
                return self.observation(request), reward, False, False, {"steps": request.steps}

    def close(self):
        for env in self._envs.values():
            env.close()
        self._envs.clear()


def _teacher(name: str | None):
    from mjmultion.agents.baselines import FrontierSource, OracleSource, RoomOracleSource

    if name is None:
        return None
    if name not in TEACHERS:
        raise ValueError(f"unknown teacher {name!r}; teachers are {', '.join(TEACHERS)}")
    return {"frontier": FrontierSource, "oracle": OracleSource, "room_oracle": RoomOracleSource}[name]()
