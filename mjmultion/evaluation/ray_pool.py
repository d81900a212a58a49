"""Evaluation episodes on a pool of Ray actors (``evaluate(..., backend="ray")``).

Each actor is one worker process holding a `worker.Worker`, so it keeps what the local workers
keep between episodes: its environments (compiled scene, GL context, geodesics) per (scene, k,
options) and the episode files. The driver gives each actor one episode at a time and hands every
row to the same ``record`` as the local backends (episodes.csv as they finish, then the summary).

Faults:

- an actor whose process dies mid-episode costs that episode a retry on another actor (a new one
  takes the dead one's place); only a returned row is recorded, so no episode counts twice. An
  episode whose actor died `MAX_ATTEMPTS` times is recorded as an error (a rerun retries it), and
  actors that keep dying without finishing anything (say, mjmultion missing on the nodes) end the run;
- a lost cluster ends the run with `distributed.ClusterLost` (the rows so far are kept).

Measured against one Ray task per episode (no state kept between episodes): actors were faster
(`mjmultion.benchmarks.distributed`, README "Speed").
"""

from __future__ import annotations

import os
import sys
import time
from collections import Counter
from collections.abc import Callable, Mapping

import ray
from ray.exceptions import RayActorError, RayTaskError

from mjmultion.distributed import PROBE_S, ClusterLost, RaySession
from mjmultion.evaluation.plan import Job
from mjmultion.evaluation.store import EvaluationError, Settings
from mjmultion.evaluation.worker import Worker, one_line

MAX_ATTEMPTS = 3  # an episode whose actor died this many times is recorded as an error


@ray.remote(num_cpus=1)
class EpisodeActor:
    """One evaluation worker process on the cluster: a `Worker`, alive for the whole evaluation."""

    def __init__(self, settings: Settings, factories: Mapping | None):
        os.environ.setdefault("OMP_NUM_THREADS", "1")
        self.worker = Worker(settings, factories)

    def run(self, job: Job) -> dict:
        return self.worker.run(job)


def run_jobs(session: RaySession, queue: list[Job], more: Callable[[], list[Job]], record: Callable[[dict], None],
             settings: Settings, factories: Mapping, workers: int, csv_path) -> int:
    """Run ``queue`` (and the jobs ``more()`` releases as rows arrive) on ``workers`` actors (fewer if the
    cluster has fewer CPUs); returns how many ran them."""
    finished = f"the episodes finished so far are in {csv_path}: rerun the same command to resume"
    cpus = session.cpus()
    if cpus < 1:
        raise EvaluationError(f"{session.where} has no CPUs for Ray workers (one CPU each)")
    if cpus < workers:  # an actor beyond the CPUs would wait, with its episode, until the end
        print(f"note: {session.where} has {cpus} CPUs: running {cpus} Ray workers, not {workers}", file=sys.stderr)
        workers = cpus

    def new_actor():
        return EpisodeActor.remote(settings, factories)

    idle = [new_actor() for _ in range(workers)]
    busy: dict = {}  # object ref -> (actor, job)
    attempts: Counter = Counter()
    deaths_in_a_row = 0
    last_probe = time.monotonic()
    try:
        while queue or busy:
            while queue and idle:
                actor, job = idle.pop(), queue.pop(0)
                busy[actor.run.remote(job)] = (actor, job)
            ready, _ = ray.wait(list(busy), num_returns=1, timeout=PROBE_S)
            if not ready or time.monotonic() - last_probe > PROBE_S:
                session.check(finished)
                last_probe = time.monotonic()
            for ref in ready:
                actor, job = busy.pop(ref)
                try:
                    row = ray.get(ref)
                except RayActorError as err:  # its process died (or its node, or the whole cluster)
                    session.check(finished)
                    ray.kill(actor)
                    idle.append(new_actor())
                    attempts[job.key] += 1
                    deaths_in_a_row += 1
                    if deaths_in_a_row >= MAX_ATTEMPTS * workers:
                        raise RuntimeError(f"Ray workers keep dying without finishing an episode (last: "
                                           f"{one_line(err)}); is mjmultion installed on every node? "
                                           f"{finished}") from err
                    if attempts[job.key] < MAX_ATTEMPTS:
                        print(f"note: the Ray worker running {_name(job)} died ({_first_line(err)}): "
                              "running it again on another worker", file=sys.stderr)
                        queue.insert(0, job)
                    else:
                        record(Worker(settings, factories).failure_row(
                            job, f"its Ray worker died {MAX_ATTEMPTS} times: {one_line(err)}"))
                    continue
                except RayTaskError as err:  # not an episode's exception (Worker.run records those)
                    row = Worker(settings, factories).failure_row(job, one_line(err))
                deaths_in_a_row = 0
                idle.append(actor)
                record(row)
            queue += more()
        return workers
    except ClusterLost:
        idle, busy = [], {}  # nothing to kill: they went with the cluster, or end with this driver
        raise
    finally:
        for actor in idle + [a for a, _ in busy.values()]:
            ray.kill(actor)


def _name(job: Job) -> str:
    return f"{job.agent} k={job.k} {job.scene}#{job.episode}"


def _first_line(err: BaseException) -> str:
    return (str(err).strip().splitlines() or [type(err).__name__])[0]
