"""The trainer's environment workers as Ray actors (``mjmultion train --backend ray``).

`RayVectorEnv(env_fns, address=None)` has the interface of the gymnasium vector environment the
trainer uses (``AsyncVectorEnv(env_fns, autoreset_mode=AutoresetMode.SAME_STEP)``): ``reset()``,
``step_async(actions)`` / ``step_wait()``, ``step(actions)``, ``call(name)``, ``close()``, the
batched and single spaces, and the same-step autoreset: an environment whose episode ends is reset
in the same step, its last observation and info in ``infos["final_obs"]`` (an object array of
per-environment observations) and ``infos["final_info"]``. The infos are built by gymnasium's own
`VectorEnv._add_info`, as `SyncVectorEnv` builds them, so the trainer cannot tell the two apart.

Each ``env_fns[i]`` is called in its own actor (one process, one GL context, on whichever node of
the cluster has a free CPU); the learner stays in the calling process. A local Ray instance of
``len(env_fns)`` CPUs is started when no ``address`` is given. An actor that dies, or a lost
cluster, stops the training with a `TrainingError` (its last checkpoint is kept; ``--resume``
continues the run): an episode in the middle of its n-step folding cannot be carried over.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable, Sequence

import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space, concatenate, create_empty_array, iterate

from mjmultion.agents.replay import TrainingError
from mjmultion.distributed import PROBE_S, ClusterLost, connect

RESUME_HINT = "the run's last checkpoint is kept: continue it with --resume"


class EnvActor:
    """One environment in a Ray actor; `step` resets an ended episode at once (the same-step autoreset)."""

    def __init__(self, env_fn: Callable):
        os.environ.setdefault("OMP_NUM_THREADS", "1")
        self.env = env_fn()

    def spaces(self):
        return self.env.observation_space, self.env.action_space

    def reset(self, seed: int | None, options: dict | None):
        return self.env.reset(seed=seed, options=options)

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        final = None
        if terminated or truncated:
            final = (obs, info)
            obs, info = self.env.reset()
        return obs, reward, terminated, truncated, info, final

    def call(self, name: str, args: tuple, kwargs: dict):
        attr = getattr(self.env, name)
        return attr(*args, **kwargs) if callable(attr) else attr

    def close(self) -> None:
        self.env.close()


class RayVectorEnv(VectorEnv):
    def __init__(self, env_fns: Sequence[Callable], address: str | None = None):
        if not env_fns:
            raise TrainingError("RayVectorEnv needs at least one environment function")
        self.num_envs = len(env_fns)
        self.session = connect(address, self.num_envs, TrainingError)
        self.ray = self.session.ray
        self.closed, self.actors = False, []
        if self.session.cpus() < self.num_envs:  # an actor without a CPU would wait, and the learner with it
            cpus = self.session.cpus()
            self.close()
            raise TrainingError(f"{self.session.where} has {cpus} CPUs for {self.num_envs} environment workers "
                                "of one CPU each: add machines to it, or train with fewer --workers (a new run)")
        remote = self.ray.remote(num_cpus=1)(EnvActor)
        self.actors = [remote.remote(fn) for fn in env_fns]
        try:
            self.single_observation_space, self.single_action_space = self._get([self.actors[0].spaces.remote()])[0]
        except BaseException:
            self.close()
            raise
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.metadata = {"autoreset_mode": AutoresetMode.SAME_STEP}
        self.autoreset_mode = AutoresetMode.SAME_STEP
        self._pending = None

    # ---- waiting on the actors ---------------------------------------------------------------
    def _get(self, refs: list) -> list:
        """The results of refs in order; probing the cluster while waiting, errors as TrainingError."""
        ray = self.ray
        last_probe, left = time.monotonic(), list(refs)
        try:
            while left:
                ready, left = ray.wait(left, num_returns=len(left), timeout=PROBE_S)
                if left and time.monotonic() - last_probe > PROBE_S:
                    self.session.check(RESUME_HINT)
                    last_probe = time.monotonic()
            return ray.get(list(refs))
        except ray.exceptions.RayActorError as err:
            self.session.check(RESUME_HINT)
            raise TrainingError(f"a Ray environment worker died ({_first_line(err)}); {RESUME_HINT}") from err
        except ClusterLost as err:
            self.actors = []  # gone with the cluster
            raise TrainingError(str(err)) from err

    # ---- the vector-env interface ------------------------------------------------------------
    def reset(self, *, seed: int | Sequence[int] | None = None, options: dict | None = None):
        if seed is None or isinstance(seed, int):  # as gymnasium's vector envs: seed + i for environment i
            seeds = [None if seed is None else seed + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
        if len(seeds) != self.num_envs:
            raise ValueError(f"reset: {len(seeds)} seeds for {self.num_envs} environments")
        results = self._get([a.reset.remote(s, options) for a, s in zip(self.actors, seeds)])
        infos: dict = {}
        for i, (_, info) in enumerate(results):
            infos = self._add_info(infos, info, i)
        return self._batch([obs for obs, _ in results]), infos

    def step_async(self, actions) -> None:
        if self._pending is not None:
            raise RuntimeError("step_async called twice without step_wait")
        actions = list(iterate(self.action_space, actions))
        self._pending = [a.step.remote(act) for a, act in zip(self.actors, actions)]

    def step_wait(self):
        if self._pending is None:
            raise RuntimeError("step_wait without step_async")
        refs, self._pending = self._pending, None
        results = self._get(refs)
        rewards = np.array([r[1] for r in results], dtype=np.float64)
        terminated = np.array([r[2] for r in results], dtype=np.bool_)
        truncated = np.array([r[3] for r in results], dtype=np.bool_)
        infos: dict = {}
        for i, (_, _, _, _, info, final) in enumerate(results):
            if final is not None:
                infos = self._add_info(infos, {"final_obs": final[0], "final_info": final[1]}, i)
            infos = self._add_info(infos, info, i)
        return self._batch([r[0] for r in results]), rewards, terminated, truncated, infos

    def step(self, actions):
        self.step_async(actions)
        return self.step_wait()

    def call(self, name: str, *args, **kwargs) -> tuple:
        return tuple(self._get([a.call.remote(name, args, kwargs) for a in self.actors]))

    def close(self, **kwargs) -> None:
        if self.closed:
            return
        self.closed = True
        for actor in self.actors:
            self.ray.kill(actor)
        self.actors = []
        self.session.close()

    def _batch(self, observations: list):
        out = create_empty_array(self.single_observation_space, n=self.num_envs, fn=np.zeros)
        return concatenate(self.single_observation_space, observations, out)


def _first_line(err: BaseException) -> str:
    return (str(err).strip().splitlines() or [type(err).__name__])[0]
