"""Gymnasium wrapper: ``gymnasium.make("MjMultiON-v0", scene=..., k=..., ...)`` after ``import mjmultion``.

The observation space is a Dict with the dm_control environment's observations
(same names, shapes and dtypes); actions are Discrete(4). ``info`` carries the
episode's bookkeeping (`MultiONTask.episode_stats`). ``reset(seed=...)`` reseeds the
episode draw, so the same seed gives the same episode and the same observations.
Stepping after ``terminated`` or ``truncated`` (or before the first reset) raises
``gymnasium.error.ResetNeeded``: call ``reset()`` first (no auto-reset). ``env.unwrapped.camera``
is the camera of the observations (`mjmultion.camera.CameraSpec`).
``scene`` is anything `mjmultion.load` takes: a shipped name, an apartment's NAME.xml path or
``procedural:SEED`` (a fresh apartment; its episodes are drawn at every reset from the seed).
"""

from __future__ import annotations

import gymnasium
import numpy as np
from gymnasium import spaces

from mjmultion.actions import NUM_ACTIONS
from mjmultion.task.multion import load

_HIGH = {"rgb": 255, "labels": 16, "targets": 1.0, "found": 1.0}


def _space(spec, depth_max: float, max_steps: int) -> spaces.Space:
    name = spec.name
    if name in _HIGH:
        return spaces.Box(0, _HIGH[name], spec.shape, spec.dtype)
    if name == "depth":
        return spaces.Box(0.0, depth_max, spec.shape, spec.dtype)
    if name == "step":
        return spaces.Box(0, max_steps, spec.shape, spec.dtype)
    return spaces.Box(-np.inf, np.inf, spec.shape, spec.dtype)


class MultiONGymEnv(gymnasium.Env):
    metadata = {"render_modes": ["rgb_array"]}

    def __init__(self, scene: str = "Alderbrook", k: int = 2, split: str = "test", episode=None,
                 render_mode: str | None = None, **options):
        self._env = load(scene, k=k, split=split, episode=episode, **options)
        task = self._env.task
        specs = task.observation_spec(self._env.physics)
        self.observation_space = spaces.Dict(
            {n: _space(s, task.camera.depth_range[1], task.max_steps) for n, s in specs.items()})
        self.action_space = spaces.Discrete(NUM_ACTIONS)
        self.render_mode = render_mode
        self._last = None
        self._over = True  # no episode until reset()

    @property
    def dm_env(self):
        return self._env

    @property
    def camera(self):
        return self._env.camera

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        if seed is not None:
            self._env.task.seed(seed)
        ts = self._env.reset()
        self._last, self._over = ts.observation, False
        return ts.observation, self._env.episode_stats()

    def step(self, action):
        if self._over:  # the dm_env below would silently start a new episode
            raise gymnasium.error.ResetNeeded("the episode is over (or was never started): call reset() before step()")
        if isinstance(action, np.ndarray) and action.shape == ():
            action = action.item() if np.issubdtype(action.dtype, np.integer) else action
        ts = self._env.step(action)
        self._last = ts.observation
        terminated = ts.last() and ts.discount == 0.0
        truncated = ts.last() and not terminated
        self._over = ts.last()
        return ts.observation, float(ts.reward), bool(terminated), bool(truncated), self._env.episode_stats()

    def render(self):
        return None if self._last is None else self._last["rgb"]

    def close(self):
        self._env.close()
