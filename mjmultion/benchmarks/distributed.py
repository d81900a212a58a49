"""Evaluation throughput on the local and the ray backend (mjmultion bench), two workers each.

The same episodes (`EPISODES`: the frontier agent on Alderbrook, 2-ON) on both backends:

- ``eval_episodes_per_min_local``, ``eval_episodes_per_min_ray``: one `evaluate` call into a new
  directory, timed from the call to its return (workers started, episodes run, rows written;
  tables and report left out), the median over ``repeats`` runs taken in turns (local, ray, local,
  ray, ...) so that whatever else runs on the machine weighs on both alike. Ray is started once
  before the first run, as a cluster would be running already; ``eval_ray_init_s`` is what
  starting a local instance costs (once per tool run without ``--ray-address``);
- ``eval_ray_overhead_pct``: 100 * (1 - ray / local);
- ``eval_ray_actors_episodes_per_min`` against ``eval_ray_tasks_episodes_per_min``: the episodes on
  the ray backend's pool of actors (`ray_pool.run_jobs`: each keeps its environments, GL context and
  geodesics) and as one Ray task each (each builds its environment and agent; nothing is kept),
  timed alike from the first submission to the last row. The ray backend uses the faster, actors.
  Not with ``quick`` (which runs 2 episodes of 40 steps, once per backend).
"""

from __future__ import annotations

import statistics
import tempfile
import time

EPISODES = dict(agents=["frontier"], ks=[2], scenes=["Alderbrook"], episodes_per_scene=8, max_steps=150)
QUICK_EPISODES = {**EPISODES, "episodes_per_scene": 2, "max_steps": 40}  # one episode per worker
WORKERS = 2


def _episode_task(settings, job) -> dict:
    """One episode with nothing kept: a fresh `Worker` (environment, GL context, geodesics, agent)."""
    from mjmultion.evaluation.evaluate import Worker

    worker = Worker(settings)
    try:
        return worker.run(job)
    finally:
        worker.close()


def _per_min(n: int, seconds: float) -> float:
    return round(60.0 * n / seconds, 2)


def bench_eval_backends(quick: bool = False) -> dict:
    from mjmultion.evaluation.evaluate import evaluate, plan_jobs
    from mjmultion.evaluation.store import Settings

    episodes = QUICK_EPISODES if quick else EPISODES
    n = episodes["episodes_per_scene"]
    repeats = 1 if quick else 3

    def run(backend: str) -> float:
        with tempfile.TemporaryDirectory() as tmp:
            t = time.perf_counter()
            evaluate(f"{tmp}/eval", workers=WORKERS, progress=False, write_tables=False, backend=backend, **episodes)
            return time.perf_counter() - t

    try:
        import ray
    except ImportError:
        local = statistics.median(run("local") for _ in range(repeats))
        return {"eval_episodes_per_min_local": _per_min(n, local), "eval_episodes_timed": n,
                "eval_ray": "not installed (pip install .[distributed])"}
    from mjmultion.distributed import RaySession
    from mjmultion.evaluation.ray_pool import run_jobs

    t = time.perf_counter()
    ray.init(address="local", num_cpus=WORKERS, include_dashboard=False, logging_level="WARNING")
    init_s = time.perf_counter() - t
    try:
        times: dict[str, list[float]] = {"local": [], "ray": []}
        for _ in range(repeats):
            for backend in times:
                times[backend].append(run(backend))
        local, remote = statistics.median(times["local"]), statistics.median(times["ray"])

        pools: dict = {}
        if not quick:  # the actors against one task per episode: what chose the actors (module docstring)
            settings = Settings(seed=0, max_steps=episodes["max_steps"])
            jobs = plan_jobs(episodes["agents"], episodes["ks"], episodes["scenes"], "test", n)
            session = RaySession(ray, initialised=False, where="the benchmark's local Ray")
            actors, tasks = [], []
            task = ray.remote(num_cpus=1)(_episode_task)
            for _ in range(repeats):
                rows: list[dict] = []
                t = time.perf_counter()
                run_jobs(session, list(jobs), lambda: [], rows.append, settings, {}, WORKERS, "(not written)")
                actors.append(time.perf_counter() - t)
                t = time.perf_counter()
                ray.get([task.remote(settings, job) for job in jobs])
                tasks.append(time.perf_counter() - t)
            pools = {"eval_ray_actors_episodes_per_min": _per_min(n, statistics.median(actors)),
                     "eval_ray_tasks_episodes_per_min": _per_min(n, statistics.median(tasks))}
    finally:
        ray.shutdown()
    return {"eval_episodes_per_min_local": _per_min(n, local), "eval_episodes_per_min_ray": _per_min(n, remote),
            "eval_ray_overhead_pct": round(100.0 * (1.0 - local / remote), 1), "eval_ray_init_s": round(init_s, 2),
            **pools, "eval_episodes_timed": n, "eval_max_steps": episodes["max_steps"], "eval_workers": WORKERS,
            "eval_runs_each": repeats, "eval_seconds_local": [round(x, 2) for x in times["local"]],
            "eval_seconds_ray": [round(x, 2) for x in times["ray"]]}
