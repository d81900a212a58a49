"""The worker side of an evaluation: a `Worker` runs jobs, one environment per (scene, k, agent
options) reused across episodes; the local process pool's initialiser and task (`_init_worker`,
`_run_in_worker`), and the watch that ends a worker when the evaluation that started it is gone.

Every environment is built with the evaluation's semantics (`Settings.env_kwargs`: with "predicted",
the segmenter file), and every row's ``extra`` records them (`Settings.row_tags`)."""

from __future__ import annotations

import os
import threading
import time
from collections import OrderedDict
from collections.abc import Mapping

from mjmultion.evaluation.plan import Job, agent_env_options, build_agent, episode_seed, scene_episodes
from mjmultion.evaluation.store import Settings, result_row
from mjmultion.scene.scene import Scene, is_shipped_ref, load_scene
from mjmultion.task.episodes import Episode, split_episodes
from mjmultion.task.metrics import EpisodeResult

MAX_CACHED_ENVS = 6  # per process; each holds a compiled scene and a GL context
PARENT_POLL_S = 0.5  # how often a worker checks that the evaluation that started it is alive


def one_line(err: BaseException) -> str:
    lines = str(err).strip().splitlines()
    return f"{type(err).__name__}: {lines[0] if lines else ''}".rstrip(": ")


class Worker:
    """Runs jobs: one environment per (scene, k, agent options), reused across episodes."""

    def __init__(self, settings: Settings, factories: Mapping | None = None):
        self.settings, self.factories = settings, dict(factories or {})
        self.envs: OrderedDict = OrderedDict()
        self.episodes: dict = {}
        self.scenes: dict[str, Scene] = {}

    def _episode(self, scene: str, k: int, index: int) -> Episode:
        if is_shipped_ref(scene):
            key = (scene, k)
            if key not in self.episodes:
                self.episodes[key] = split_episodes(self.settings.split, k, [scene])
            return self.episodes[key][index]
        if scene not in self.scenes:
            self.scenes[scene] = load_scene(scene, self.settings.split, check=False)  # the parent checked it
        return scene_episodes(self.scenes[scene], k, index + 1, self.settings.split, self.settings.seed)[index]

    def _env(self, scene: str, k: int, options: dict):
        import mjmultion

        options = {key: v for key, v in options.items() if key != "sequence"}
        key = (scene, k, tuple(sorted(options.items())))
        if key in self.envs:
            self.envs.move_to_end(key)
            return key, self.envs[key]
        env = mjmultion.load(scene, k=k, split=self.settings.split, episode=None, seed=self.settings.seed,
                             **self.settings.env_kwargs(), **options)
        self.envs[key] = env
        while len(self.envs) > MAX_CACHED_ENVS:
            _, old = self.envs.popitem(last=False)
            old.close()
        return key, env

    def _drop(self, key) -> None:
        env = self.envs.pop(key, None)
        if env is not None:
            try:
                env.close()
            except Exception:  # noqa: BLE001 - a broken environment is discarded either way
                pass

    def run(self, job: Job) -> dict:
        from mjmultion.runner import run_episode

        seed = episode_seed(self.settings.seed, job.agent, job.k, job.scene, job.episode)
        ep = self._episode(job.scene, job.k, job.episode)
        options = agent_env_options(job.base, self.factories)
        if job.sequence is not None:
            options["reward"] = "psm"
        env_key, env = None, None
        try:
            env_key, env = self._env(job.scene, job.k, options)
            if env.segmenter_sha != self.settings.segmenter_sha:  # the file changed since the evaluation began
                raise RuntimeError(f"the segmenter {self.settings.segmenter_path} changed since the evaluation "
                                   f"began (sha256 {self.settings.segmenter_sha}, now {env.segmenter_sha})")
            env.task.set_episode(ep, job.sequence)
            agent = build_agent(job.base, seed, self.factories)
            result, _ = run_episode(env, agent)
            result.agent = job.agent
        except Exception as err:  # noqa: BLE001 - recorded in the episode's row, the evaluation goes on
            result = self._failure(job, ep, env, one_line(err))
            if env_key is not None:
                self._drop(env_key)  # the next episode gets a fresh environment, as it would elsewhere
        result.extra = {**result.extra, **self.settings.row_tags()}
        return result_row(result, job.agent, job.episode, seed)

    def failure_row(self, job: Job, error: str) -> dict:
        """The row of an episode that could not run (its worker died): a failure recording the error."""
        seed = episode_seed(self.settings.seed, job.agent, job.k, job.scene, job.episode)
        result = self._failure(job, self._episode(job.scene, job.k, job.episode), None, error)
        result.extra = {**result.extra, **self.settings.row_tags()}
        return result_row(result, job.agent, job.episode, seed)

    @staticmethod
    def _failure(job: Job, ep: Episode, env, error: str) -> EpisodeResult:
        state = getattr(getattr(env, "task", None), "state", None)
        found, steps, length = {}, 0, 0.0
        if state is not None and state.episode == ep:
            found, steps, length = dict(state.found_steps), state.step, state.path_length
        return EpisodeResult.make(job.agent, job.k, job.scene, ep.episode_id, ep.targets, found, steps, length,
                                  ep.g, sequence=job.sequence, error=error or "error")

    def close(self) -> None:
        for key in list(self.envs):
            self._drop(key)


_WORKER: Worker | None = None


def _watch_parent(parent: int) -> None:
    """End this process as soon as its parent (the evaluation) is gone, whatever killed it.

    A pool worker otherwise waits on its task pipe forever when the parent is SIGKILLed (it holds
    both ends of that pipe, so it never reads end-of-file), with its GL context and scene in memory.
    """

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(PARENT_POLL_S)
        os._exit(1)

    threading.Thread(target=watch, name="watch-parent", daemon=True).start()


def _init_worker(settings: Settings, factories: Mapping | None, parent: int) -> None:
    global _WORKER
    _watch_parent(parent)
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    _WORKER = Worker(settings, factories)


def _run_in_worker(job: Job) -> dict:
    return _WORKER.run(job)

