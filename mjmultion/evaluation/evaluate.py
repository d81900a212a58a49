"""Evaluate agents over a split's episodes, resumably, in parallel, deterministically.

`evaluate(out, agents, ks, ...)` runs every (agent, k, scene, episode) that ``out/episodes.csv``
does not hold yet and appends each finished episode at once (flush + fsync), so an interrupted
evaluation loses nothing and a rerun with the same directory only runs what is missing. Then it
writes ``summary.json`` and ``tables.md`` (`mjmultion.evaluation.tables`) from the whole CSV.

- ``config.json`` holds the settings that define the evaluation (format version, split, seed,
  max_steps, frame size, semantics); a directory holding a different evaluation is refused
  (`EvaluationError`); adding agents, k values, scenes or episodes to it is fine.
- A crash inside an episode is recorded in that episode's row (``error``: the exception's one-line
  summary; it scores as a failure) and the evaluation goes on; a rerun runs such episodes again, and
  those of lines of the CSV that cannot be read, and says so ("N new, M retried, K kept").
- One evaluation per directory at a time (`store.ResultStore` locks it); workers end with the
  evaluation that started them, however it ends (SIGKILL included: `worker._watch_parent`).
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
- ``semantics="predicted"``: every episode's environment labels its frames with the segmenter
  file ``segmenter`` (None: the shipped one), so every agent, one's own included, maps predicted
  labels (`mjmultion.load(..., semantics=, segmenter=)`). The file is checked before anything runs;
  config.json records its path and sha256 (a rerun with another file is refused) and every row its
  semantics and that sha256 (in ``extra``).

The evaluation's modules import one way, each only from those before it:
store -> tables, charts, plots -> frames -> plan (agents, scenes, seeds, jobs) -> worker ->
rollout -> report -> outputs -> ray_pool -> evaluate -> merge.
"""

from __future__ import annotations

import dataclasses
import multiprocessing
import os
import sys
import time
from collections.abc import Callable, Mapping, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path

from mjmultion.evaluation.outputs import write_outputs
from mjmultion.evaluation.plan import (
    PAIR_SEP,
    USER_ERRORS,
    Job,
    check_agents,
    check_request,
    check_segmenter,
    class_agents,
    episode_seed,
    pair_name,
    parse_pair,
    plan_jobs,
    policy_records,
    recorded_path,
    scene_records,
)
from mjmultion.evaluation.store import (
    SUMMARY_NAME,
    TABLES_NAME,
    EvaluationError,
    ResultStore,
    Settings,
    pair_sequence,
)
from mjmultion.evaluation.worker import Worker, _init_worker, _run_in_worker
from mjmultion.scene.scene import is_shipped_ref

# what callers import from here (the pieces live in the modules below this one)
__all__ = ["BACKENDS", "USER_ERRORS", "Worker", "episode_seed", "evaluate", "parse_pair", "plan_jobs",
           "policy_records", "recorded_path", "write_outputs"]

BACKENDS = ("local", "ray")  # worker processes of this machine, or Ray actors (mjmultion.evaluation.ray_pool)


# ---- the evaluation ---------------------------------------------------------------------------------
def evaluate(out: Path | str, agents: Sequence[str] = (), ks: Sequence[int] = (2,), split: str = "test",
             scenes: Sequence[str] | None = None, episodes_per_scene: int | None = None, workers: int = 1,
             seed: int = 0, pair: str | Sequence[str] | None = None, max_steps: int | None = None,
             size: tuple[int, int] = (160, 120), agent_factories: Mapping[str, Callable] | None = None,
             progress: bool = True, write_tables: bool = True, policies: Mapping[str, str] | None = None,
             backend: str = "local", ray_address: str | None = None, agent_classes: Sequence[str] = (),
             goal_sources: Sequence[str] = (), gallery: bool = True, semantics: str = "gt",
             segmenter: str | Path | None = None) -> dict:
    """Run what ``out`` lacks, then write summary.json and tables.md; returns the summary.

    gallery: replay the report's gallery episodes (False: report.html without them; `mjmultion report
    OUT` adds them later).

    agent_factories: extra agents by name, ``factory(seed) -> agent`` (tests, extensions); with
    workers > 1 they must be picklable (module-level callables).
    policies: policy files of learned agents by name (default: the shipped ones); config.json
    records each learned agent's file and hash, and a rerun with another file is refused.
    backend: "local" (this machine's processes) or "ray" (``workers`` Ray actors: a local Ray
    instance of that many CPUs, or the cluster at ``ray_address``); the rows do not depend on it.
    agent_classes, goal_sources: classes of one's own, ``[NAME=]path/to/file.py:Class`` (or
    ``package.module:Class``), an `agents.base.Agent` or a `GoalSource` the modular navigator drives,
    run beside ``agents`` under NAME (default: the class's name); config.json records each one's
    file and sha256, and a rerun with a changed file is refused (`plan.class_agents`).
    semantics: "gt" (the renderer's labels) or "predicted" (the labels of the segmenter file
    ``segmenter``, None: the shipped one), for every episode's environment; a directory holds one.
    """
    seg_record, seg_path, seg_sha = check_segmenter(semantics, segmenter, size)
    factories = dict(agent_factories or {})
    user = class_agents(agent_classes, goal_sources, taken=factories)
    factories.update(user)
    pair = parse_pair(pair, factories)
    agents = list(dict.fromkeys([*agents, *user]))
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
    settings = Settings(split=split, seed=int(seed), max_steps=max_steps, width=int(width), height=int(height),
                        semantics=semantics, segmenter_path=seg_path, segmenter_sha=seg_sha)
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
                    policy, backend, ray_address, {name: f.record() for name, f in user.items()}, gallery,
                    seg_record)
    finally:
        store.close()


def _run(store: ResultStore, settings: Settings, factories: Mapping, jobs: list[Job], pairs: list, scenes, split,
         workers: int, progress: bool, write_tables: bool, notes: list[str], policies: Mapping, backend: str,
         ray_address: str | None, classes: Mapping, gallery: bool = True, segmenter: Mapping | None = None) -> dict:
    out = store.out
    records = scene_records(scenes, split)
    store.check_scenes(records)
    store.check_policies(policies)
    store.check_classes(classes)
    store.check_segmenter(segmenter)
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
    store.open(records, policies, classes, segmenter)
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
    return write_outputs(out, store.rows, settings, write_tables, quiet=not progress, gallery=gallery)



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

