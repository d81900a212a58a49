"""Evaluate agents over a split's episodes, resumably, in parallel, deterministically.

`evaluate(out, agents, ks, ...)` runs every (agent, k, scene, episode) that ``out/episodes.csv``
does not hold yet and appends each finished episode at once (flush + fsync), so an interrupted
evaluation loses nothing and a rerun with the same directory only runs what is missing. Then it
writes ``summary.json`` and ``tables.md`` (`mjmultion.evaluation.tables`) from the whole CSV.

- ``config.json`` holds the settings that define the evaluation (format version, split, seed,
  max_steps, frame size); a directory holding a different evaluation is refused
  (`EvaluationError`); adding agents, k values, scenes or episodes to it is fine.
- A crash inside an episode is recorded in that episode's row (``error``: the exception's one-line
  summary; it scores as a failure) and the evaluation goes on; a rerun runs such episodes again, and
  those of lines of the CSV that cannot be read, and says so ("N new, M retried, K kept").
- One evaluation per directory at a time (`store.ResultStore` locks it); workers end with the
  evaluation that started them, however it ends (SIGKILL included: `_watch_parent`).
- ``workers > 1`` runs that many "spawn" worker processes; each builds its own environments (and
  GL contexts) and agents, one environment per (scene, k, agent options), reused across episodes.
  The parent writes the CSV as results arrive. ``backend="ray"``: the workers are Ray actors
  (`ray_pool`), on a local Ray instance or on the cluster at ``ray_address``; the rest is the same.
- Each episode's agent seed is `episode_seed(seed, agent, k, scene, episode)`, so results do not
  depend on the number of workers or the order of work.
- Scenes: shipped names of the split, apartments on disk (a NAME.xml, or a directory: each of its
  NAME.xml with its NAME.json) and ``procedural:SEED`` or ``procedural:FIRST-LAST``
  (`resolve_scenes`). A scene that is not shipped is identified in the rows by its reference (the
  XML's absolute path, or procedural:SEED), runs ``episodes_per_scene`` episodes (default
  `DEFAULT_DRAWN_EPISODES`) drawn from ``seed`` (`episodes.stream_episodes`, the same in every
  worker), and is recorded in config.json with a fingerprint of its files: a rerun resumes it, a
  changed apartment under the same reference is refused.
- ``pair=(A, B)`` (the paper's Table I): B runs pre-sequenced (``reward="psm"``) with the order in
  which A found the classes in the same episode, the classes A did not find appended in the
  episode's target order; its rows are named ``B@A``.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import multiprocessing
import os
import sys
import threading
import time
from collections import OrderedDict
from collections.abc import Callable, Iterable, Mapping, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from pathlib import Path

from mjmultion import catalog
from mjmultion.evaluation.store import (
    SUMMARY_NAME,
    TABLES_NAME,
    EvaluationError,
    ResultStore,
    Settings,
    pair_sequence,
    result_row,
    row_result,
)
from mjmultion.scene.scene import (
    PROCEDURAL_PREFIX,
    SPLITS,
    Scene,
    SceneError,
    apartment_files,
    is_shipped_ref,
    list_scenes,
    load_scene,
    parse_procedural,
    scene_name,
)
from mjmultion.task.episodes import (
    Episode,
    EpisodeError,
    check_starts,
    episodes_path,
    present_goal_classes,
    split_episodes,
    stream_episodes,
)
from mjmultion.task.metrics import EpisodeResult

PAIR_SEP = "@"
MAX_CACHED_ENVS = 6  # per process; each holds a compiled scene and a GL context
DEFAULT_DRAWN_EPISODES = 20  # episodes per scene without episode files, unless episodes_per_scene says


USER_ERRORS = (EvaluationError, SceneError, EpisodeError, catalog.UnknownClassError)
PARENT_POLL_S = 0.5  # how often a worker checks that the evaluation that started it is alive
BACKENDS = ("local", "ray")  # worker processes of this machine, or Ray actors (mjmultion.evaluation.ray_pool)


# ---- settings, seeds, agents ----------------------------------------------------------------------------
def episode_seed(seed: int, agent: str, k: int, scene: str, episode: int) -> int:
    """The agent seed of one episode: a stable hash of (seed, agent, k, scene name, episode).

    scene may be any reference; its name is hashed (an apartment's path: its stem), so a moved
    directory of apartments gives the same seeds.
    """
    key = f"{int(seed)}|{agent}|{int(k)}|{scene_name(scene)}|{int(episode)}".encode()
    return int.from_bytes(hashlib.sha256(key).digest()[:4], "little") & 0x7FFFFFFF


def pair_name(a: str, b: str) -> str:
    return f"{b}{PAIR_SEP}{a}"


def known_agents(factories: Mapping | None = None) -> tuple[str, ...]:
    from mjmultion.agents import AGENTS

    return tuple(AGENTS) + tuple(n for n in (factories or {}) if n not in AGENTS)


def agent_env_options(name: str, factories: Mapping | None = None) -> dict:
    """The environment options an agent needs (`agents.env_options`, or a factory's ``env_options``)."""
    if factories and name in factories:
        return dict(getattr(factories[name], "env_options", {}) or {})
    from mjmultion.agents import env_options

    return dict(env_options(name))


def build_agent(name: str, seed: int, factories: Mapping | None = None):
    """An agent by name: a test/extension factory ``factories[name](seed)`` or `agents.make_agent`."""
    if factories and name in factories:
        return factories[name](seed)
    from mjmultion.agents import make_agent

    return make_agent(name, seed)


class PolicyAgent:
    """A learned agent with a given policy file (picklable, for the workers): ``factory(seed)``."""

    def __init__(self, name: str, path: str):
        from mjmultion.agents import env_options

        self.name, self.path, self.env_options = name, path, env_options(name)

    def __call__(self, seed: int):
        from mjmultion.agents import make_agent

        return make_agent(self.name, seed, policy=self.path)


def policy_records(names: Iterable[str], policies: Mapping | None, factories: dict) -> dict:
    """Check the policy file of each learned agent asked for (``policies[name]``, else the shipped
    one) before any episode runs; returns config.json's records {name: {path, sha256}} and adds a
    `PolicyAgent` factory for each given file."""
    from mjmultion.agents.base import LEARNED_AGENTS
    from mjmultion.agents.learned import PolicyError, default_policy_path, load_policy, policy_sha

    policies = dict(policies or {})
    for name in policies:
        if name not in LEARNED_AGENTS:
            raise EvaluationError(f"--policy {name}=...: {name} is not a learned agent ({', '.join(LEARNED_AGENTS)})")
    records = {}
    for name in dict.fromkeys(names):
        if name not in LEARNED_AGENTS or (name in factories and name not in policies):
            continue
        path = Path(policies[name]) if name in policies else default_policy_path(name)
        try:
            load_policy(path, name)
        except PolicyError as err:
            raise EvaluationError(str(err)) from None
        records[name] = {"path": recorded_path(path), "sha256": policy_sha(path)}
        if name in policies:
            factories[name] = PolicyAgent(name, str(path))
    return records


def check_agents(names: Iterable[str], factories: Mapping | None = None) -> list[str]:
    known = known_agents(factories)
    names = list(names)
    if not names:
        raise EvaluationError("no agents given")
    bad = [n for n in names if n not in known]
    if bad:
        raise EvaluationError(f"unknown agent(s) {', '.join(map(repr, bad))}; agents are {', '.join(known)}")
    return names


def parse_pair(text: str | Sequence | None, factories: Mapping | None = None) -> tuple[str, str] | None:
    """'A:B' -> (A, B): B is run pre-sequenced by the order A found the classes in."""
    if text is None:
        return None
    if isinstance(text, str):
        parts = text.split(":")
        if len(parts) != 2 or not all(p.strip() for p in parts):
            raise EvaluationError(f"invalid pair {text!r}: give it as A:B (e.g. frontier:random), "
                                  "B is run pre-sequenced by the order A found the classes in")
        parts = [p.strip() for p in parts]
    else:
        parts = list(text)
        if len(parts) != 2:
            raise EvaluationError(f"invalid pair {text!r}: need two agent names")
    check_agents(parts, factories)
    return parts[0], parts[1]


def resolve_scenes(split: str, tokens: Sequence[str] | None) -> list[str]:
    """Scene references (`Scene.ref`) for what the user gave, in order, without duplicates.

    A token is a shipped scene of the split, a NAME.xml path, a directory (its apartments),
    ``procedural:SEED`` or ``procedural:FIRST-LAST``; none: every scene of the split.
    """
    if split not in SPLITS:
        raise EvaluationError(f"unknown split {split!r}; splits are {', '.join(SPLITS)}")
    available = list_scenes(split)
    if not tokens:
        return available
    refs: list[str] = []
    for token in tokens:
        token = str(token)
        if token.startswith(PROCEDURAL_PREFIX):
            refs += [f"{PROCEDURAL_PREFIX}{s}" for s in parse_procedural(token, allow_range=True)]
        elif is_shipped_ref(token) and not Path(token).exists():
            if token not in available:
                elsewhere = [s for s in SPLITS if s != split and token in list_scenes(s)]
                hint = (f"it is a {elsewhere[0]} scene: evaluate it with --split {elsewhere[0]}" if elsewhere else
                        f"its scenes are {', '.join(available)} (or give apartments by path or procedural:SEED)")
                raise EvaluationError(f"scene {token} is not in the {split} split; {hint}")
            refs.append(token)
        elif Path(token).is_dir():
            refs += [_path_ref(p, split) for p in apartment_files(token)]
        else:
            refs.append(_path_ref(Path(token), split))
    return list(dict.fromkeys(refs))


def _path_ref(path: Path, split: str) -> str:
    sc = load_scene(path, check=False)
    if sc.shipped and sc.split != split:
        raise EvaluationError(f"{path} is the shipped {sc.split} scene {sc.name}: evaluate it with --split {sc.split}")
    return sc.ref


def check_request(split: str, ks: Iterable[int], scenes: Sequence[str] | None,
                  seed: int = 0) -> tuple[list[int], list[str]]:
    """Validate the split, the k values and the scenes; returns (ks, scene references)."""
    scenes = resolve_scenes(split, scenes)
    ks = list(ks)
    if not ks:
        raise EvaluationError("no k given")
    from mjmultion.task.geodesics import scene_geodesics

    for k in ks:
        if isinstance(k, bool) or not isinstance(k, int) or k < 1:
            raise EvaluationError(f"k must be a positive integer, not {k!r}")
    for s in scenes:
        sc = load_scene(s, split)  # cross-checks the JSON against the XML
        geo = scene_geodesics(sc)
        present = present_goal_classes(geo)
        for k in ks:
            if k > len(present):
                raise EvaluationError(f"k={k} but scene {s} holds only {len(present)} goal classes "
                                      f"({', '.join(present)})")
            if sc.shipped:  # EpisodeError when there are none, or a start is off the navigable floor
                check_starts(split_episodes(split, k, [s]), geo, sc, f"episode file {episodes_path(split, k)}")
            else:
                stream_episodes(sc, geo, k, 1, seed)  # raises EpisodeError when none can be drawn
    return ks, scenes


def scene_records(scenes: Sequence[str], split: str) -> dict:
    """config.json's record of the scenes without episode files: what their rows were run on."""
    out = {}
    for ref in scenes:
        if not is_shipped_ref(ref):
            sc = load_scene(ref, split, check=False)
            out[ref] = {"name": sc.name, "fingerprint": sc.fingerprint(), "episodes": "drawn: stream_episodes"}
    return out


def scene_episodes(scene: Scene, k: int, n: int, split: str, seed: int) -> list[Episode]:
    """The first n k-ON episodes of a scene: its split's file, or its stream for the seed."""
    if scene.shipped:
        return split_episodes(split, k, [scene.name])[:n]
    from mjmultion.task.geodesics import scene_geodesics

    return stream_episodes(scene, scene_geodesics(scene), k, n, seed)


# ---- jobs and the worker side -------------------------------------------------------------------------------
@dataclass(frozen=True)
class Job:
    agent: str  # the row's agent name ('B@A' for paired runs)
    base: str  # the agent built (B for 'B@A')
    k: int
    scene: str
    episode: int  # index among the scene's k-ON episodes of the split
    sequence: tuple[str, ...] | None = None  # pre-sequenced order (paired runs)

    @property
    def key(self) -> tuple:
        return self.agent, self.k, self.scene, self.episode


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
        from mjmultion.evaluation.runner import run_episode

        seed = episode_seed(self.settings.seed, job.agent, job.k, job.scene, job.episode)
        ep = self._episode(job.scene, job.k, job.episode)
        options = agent_env_options(job.base, self.factories)
        if job.sequence is not None:
            options["reward"] = "psm"
        env_key, env = None, None
        try:
            env_key, env = self._env(job.scene, job.k, options)
            env.task.set_episode(ep, job.sequence)
            agent = build_agent(job.base, seed, self.factories)
            result, _ = run_episode(env, agent)
            result.agent = job.agent
        except Exception as err:  # noqa: BLE001 - recorded in the episode's row, the evaluation goes on
            result = self._failure(job, ep, env, one_line(err))
            if env_key is not None:
                self._drop(env_key)  # the next episode gets a fresh environment, as it would elsewhere
        return result_row(result, job.agent, job.episode, seed)

    def failure_row(self, job: Job, error: str) -> dict:
        """The row of an episode that could not run (its worker died): a failure recording the error."""
        seed = episode_seed(self.settings.seed, job.agent, job.k, job.scene, job.episode)
        return result_row(self._failure(job, self._episode(job.scene, job.k, job.episode), None, error), job.agent,
                          job.episode, seed)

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


# ---- the evaluation ---------------------------------------------------------------------------------
def plan_jobs(agents: Sequence[str], ks: Sequence[int], scenes: Sequence[str], split: str,
              episodes_per_scene: int | None, notes: list[str] | None = None) -> list[Job]:
    """Every (agent, k, scene, episode) asked for; a request beyond a scene's episode file is cut to
    the file's episodes and said in ``notes``."""
    jobs = []
    for k in ks:
        for scene in scenes:
            if is_shipped_ref(scene):
                n = len(split_episodes(split, k, [scene]))
                if episodes_per_scene is not None and episodes_per_scene > n and notes is not None:
                    notes.append(f"{scene} has {n} {k}-ON {split} episodes, not {episodes_per_scene}: running {n}")
                n = n if episodes_per_scene is None else min(n, episodes_per_scene)
            else:
                n = DEFAULT_DRAWN_EPISODES if episodes_per_scene is None else episodes_per_scene
            for agent in agents:
                jobs.extend(Job(agent, agent, k, scene, i) for i in range(n))
    return jobs


def evaluate(out: Path | str, agents: Sequence[str] = (), ks: Sequence[int] = (2,), split: str = "test",
             scenes: Sequence[str] | None = None, episodes_per_scene: int | None = None, workers: int = 1,
             seed: int = 0, pair: str | Sequence[str] | None = None, max_steps: int | None = None,
             size: tuple[int, int] = (160, 120), agent_factories: Mapping[str, Callable] | None = None,
             progress: bool = True, write_tables: bool = True, policies: Mapping[str, str] | None = None,
             backend: str = "local", ray_address: str | None = None) -> dict:
    """Run what ``out`` lacks, then write summary.json and tables.md; returns the summary.

    agent_factories: extra agents by name, ``factory(seed) -> agent`` (tests, extensions); with
    workers > 1 they must be picklable (module-level callables).
    policies: policy files of learned agents by name (default: the shipped ones); config.json
    records each learned agent's file and hash, and a rerun with another file is refused.
    backend: "local" (this machine's processes) or "ray" (``workers`` Ray actors: a local Ray
    instance of that many CPUs, or the cluster at ``ray_address``); the rows do not depend on it.
    """
    factories = dict(agent_factories or {})
    pair = parse_pair(pair, factories)
    agents = list(dict.fromkeys(agents))
    if pair and pair[0] not in agents:
        agents.append(pair[0])  # A's runs give B its sequences
    check_agents(agents, factories)
    if any(PAIR_SEP in a for a in agents):
        raise EvaluationError(f"agent names may not contain {PAIR_SEP!r}")
    if episodes_per_scene is not None and (isinstance(episodes_per_scene, bool) or episodes_per_scene < 1):
        raise EvaluationError(f"episodes per scene must be >= 1, not {episodes_per_scene!r}")
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise EvaluationError(f"workers must be a positive integer, not {workers!r}")
    if max_steps is not None and (isinstance(max_steps, bool) or not isinstance(max_steps, int) or max_steps < 1):
        raise EvaluationError(f"max_steps must be a positive integer, not {max_steps!r}")
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise EvaluationError(f"seed must be a non-negative integer, not {seed!r}")
    if backend not in BACKENDS:
        raise EvaluationError(f"unknown backend {backend!r}; backends are {', '.join(BACKENDS)}")
    if ray_address is not None and backend != "ray":
        raise EvaluationError("a Ray address is for the ray backend: add --backend ray (or drop --ray-address)")
    if backend == "ray":
        from mjmultion.distributed import import_ray

        import_ray(EvaluationError)  # before anything is written
    width, height = size
    if width < 1 or height < 1:
        raise EvaluationError(f"frame size must be positive, not {width}x{height}")
    ks, scenes = check_request(split, ks, scenes, int(seed))
    from mjmultion.task.episodes import MAX_STREAM_EPISODES

    if episodes_per_scene is not None and episodes_per_scene > MAX_STREAM_EPISODES and not all(
            is_shipped_ref(s) for s in scenes):
        raise EvaluationError(f"episodes per scene must be <= {MAX_STREAM_EPISODES} for scenes whose episodes are "
                              f"drawn on the fly, not {episodes_per_scene}")
    settings = Settings(split=split, seed=int(seed), max_steps=max_steps, width=int(width), height=int(height))
    notes: list[str] = []
    jobs = plan_jobs(agents, ks, scenes, split, episodes_per_scene, notes)
    pairs = []  # (A's key, B@A's job without its sequence)
    if pair:
        a, b = pair
        pairs = [(j.key, Job(pair_name(a, b), b, j.k, j.scene, j.episode)) for j in jobs if j.agent == a]
    policy = policy_records(agents + ([pair[1]] if pair else []), policies, factories)
    store = ResultStore(Path(out), settings)  # locks the directory until store.close()
    try:
        return _run(store, settings, factories, jobs, pairs, scenes, split, workers, progress, write_tables, notes,
                    policy, backend, ray_address)
    finally:
        store.close()


def _run(store: ResultStore, settings: Settings, factories: Mapping, jobs: list[Job], pairs: list, scenes, split,
         workers: int, progress: bool, write_tables: bool, notes: list[str], policies: Mapping, backend: str,
         ray_address: str | None) -> dict:
    out = store.out
    records = scene_records(scenes, split)
    store.check_scenes(records)
    store.check_policies(policies)
    # Rows that recorded an error are run again, with the paired rows built on them.
    errored = {j.key for j in jobs if (store.get(j.key) or {}).get("error")}
    errored |= {pj.key for ak, pj in pairs if ak in errored and store.get(pj.key) is not None}
    errored |= {pj.key for _, pj in pairs if (store.get(pj.key) or {}).get("error")}
    damaged, damaged_keys = store.damaged, set(store.damaged_keys)
    store.retry(errored)
    done = store.keys()
    todo = [j for j in jobs if j.key not in done]
    pending = [(ak, pj) for ak, pj in pairs if pj.key not in done]
    asked = {j.key for j in jobs} | {pj.key for _, pj in pairs}
    kept = len(asked & done)
    retried = errored | ((damaged_keys & asked) - done)
    new = len(todo) + len(pending) - len(retried)
    message = (f"{out}: {new} new, {len(retried)} retried ({len(errored)} had recorded an error, "
               f"{len(retried) - len(errored)} had a damaged line), {kept} already there kept")
    if damaged:
        message += f"; {damaged} damaged line(s) dropped from {store.csv_path.name}"
    for note in notes:
        print(f"note: {note}", file=sys.stderr)
    print(message, file=sys.stderr)

    session = None
    if backend == "ray" and (todo or pending):
        from mjmultion.distributed import connect

        session = connect(ray_address, workers, EvaluationError)
    store.open(records, policies)
    bar = _progress(len(todo) + len(pending), progress)
    t0 = time.perf_counter()
    ran = 0

    def ready_pairs() -> list[Job]:
        nonlocal pending
        out_jobs, rest = [], []
        for ak, pj in pending:
            a_row = store.get(ak)
            if a_row is None:
                rest.append((ak, pj))
            else:
                out_jobs.append(dataclasses.replace(pj, sequence=pair_sequence(a_row)))
        pending = rest
        return out_jobs

    def record(row: dict) -> None:
        nonlocal ran
        store.append(row)
        ran += 1
        bar.update(1)
        bar.set_postfix_str(f"{row['agent']} k={row['k']} {row['scene']}#{row['episode']} "
                            f"{'ok' if row['success'] == '1' else ('ERR' if row['error'] else 'fail')}")

    try:
        queue = list(todo) + ready_pairs()
        if session is not None:
            from mjmultion.evaluation.ray_pool import run_jobs

            workers = run_jobs(session, queue, ready_pairs, record, settings, factories, workers, store.csv_path)
        elif workers == 1:
            worker = Worker(settings, factories)
            try:
                while queue:
                    record(worker.run(queue.pop(0)))
                    if not queue:
                        queue = ready_pairs()
            finally:
                worker.close()
        else:
            ctx = multiprocessing.get_context("spawn")
            pool = ProcessPoolExecutor(max_workers=workers, mp_context=ctx, initializer=_init_worker,
                                       initargs=(settings, factories, os.getpid()))
            try:
                futures: set = set()
                while queue or futures:
                    while queue and len(futures) < 2 * workers:  # a short queue: Ctrl-C stops soon
                        futures.add(pool.submit(_run_in_worker, queue.pop(0)))
                    finished, futures = wait(futures, return_when=FIRST_COMPLETED)
                    for f in finished:
                        try:
                            row = f.result()
                        except BrokenProcessPool as err:
                            raise RuntimeError(f"a worker process died ({err}); the episodes finished so far "
                                               f"are in {store.csv_path}: rerun the same command to resume") from err
                        record(row)
                    queue += ready_pairs()
            finally:
                pool.shutdown(wait=True, cancel_futures=True)
    finally:
        bar.close()
        if session is not None:
            session.close()
    elapsed = time.perf_counter() - t0
    if ran:
        print(f"ran {ran} episode(s) in {elapsed:.1f} s ({elapsed / ran:.2f} s each, {workers} "
              f"{'Ray worker(s)' if session else 'worker(s)'})", file=sys.stderr)
    others = len(store.keys() - asked)
    if others:
        print(f"note: {SUMMARY_NAME} and {TABLES_NAME} cover all {len(store.rows)} episodes in {out}, "
              f"{others} of them from earlier requests (other agents, k, scenes or episodes)", file=sys.stderr)
    return write_outputs(out, store.rows, settings, write_tables, quiet=not progress)


def recorded_path(path: Path) -> str:
    """A policy file's path as config.json records it: relative to the repository when it lies inside
    it (so that a clone elsewhere names the same file), else as given."""
    from mjmultion.scene.scene import REPO_DIR

    try:
        return str(Path(path).resolve().relative_to(REPO_DIR))
    except ValueError:
        return str(path)


def write_outputs(out: Path, rows: Sequence[Mapping], settings: Settings, write_tables: bool = True,
                  quiet: bool = False, gallery: bool = True) -> dict:
    """summary.json, and with ``write_tables`` tables.md and report.html (with its gallery of replayed
    episodes or not), of an evaluation's rows."""
    from mjmultion.evaluation import tables

    results = [row_result(r) for r in rows]
    summary = tables.summary(results)
    _write_json(Path(out) / SUMMARY_NAME, summary)
    if write_tables:
        run_limits = {k: settings.max_steps or _paper_limit(k) for k in sorted({r.k for r in results})}
        (Path(out) / TABLES_NAME).write_text(tables.tables_markdown(results, run_limits, settings.to_config()))
        from mjmultion.evaluation.report import write_report  # report.html: tables, plots, a gallery of episodes

        write_report(out, gallery=gallery, quiet=quiet)
    return summary


def _paper_limit(k: int) -> int:
    from mjmultion.task.episodes import MAX_STEPS

    return MAX_STEPS.get(k, 1000)


def _write_json(path: Path, doc) -> None:
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(json.dumps(doc, indent=2, allow_nan=False, default=_json_default) + "\n")
    os.replace(tmp, path)


def _json_default(x):
    raise TypeError(f"not JSON serialisable: {x!r}")


class _NoBar:
    def update(self, n=1):
        pass

    def set_postfix_str(self, s):
        pass

    def close(self):
        pass


def _progress(total: int, enabled: bool):
    if not enabled:
        return _NoBar()
    from tqdm import tqdm

    return tqdm(total=total, unit="ep", desc="evaluate", dynamic_ncols=True, file=sys.stderr)

