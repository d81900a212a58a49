"""Speeds of the learner (mjmultion bench): one SAC update, a short training run, one SAM step.

- ``sac_update_ms``: one full update (critic, actor, temperature; the actor and temperature
  update every second step in DrQ, here every step is timed with both) at batch 128 with 2 torch
  threads, the CPU default networks; ``sac_update_ms_paper``: the same with ``arch="paper"``
  (stride 1 everywhere), fewer repeats (not with --quick).
- ``train_decisions_per_hour``, ``train_env_steps_per_s``: a short `training.train` run with the
  default workers and config (frontier prior data first), in a temporary
  directory.
- ``sam_agent_step_ms``: one step of the SAM agent (environment + mapper + policy + planner), the
  mean over the steps of whole episodes, decisions included (the median too); the
  shipped policy if there is one, else an untrained one of the same networks (the key says which).
"""

from __future__ import annotations

import dataclasses
import statistics
import tempfile
import time

import numpy as np
import torch


def _update_ms(cfg, repeats: int, warmup: int = 2) -> float:
    from mjmultion.agents.replay import ReplayBuffer
    from mjmultion.agents.sac import SAC

    sac = SAC(dataclasses.replace(cfg, actor_update_every=1), seed=0)  # the full update at every call
    shape = (cfg.in_channels, cfg.view_size, cfg.view_size)
    buf = ReplayBuffer(shape, capacity=512)
    rng = np.random.default_rng(0)
    for i in range(256):
        v = (rng.random(shape) < 0.1).astype(np.uint8)
        targets = np.eye(16, dtype=np.float32)[i % 6]
        buf.add(v, targets, rng.uniform(-1, 1, 2), rng.normal(), 25, i % 10 == 9, v, targets)
    times = []
    for i in range(repeats + warmup):
        batch = buf.sample(128, rng)
        t = time.perf_counter()
        sac.update(batch)
        if i >= warmup:
            times.append(time.perf_counter() - t)
    return round(1e3 * statistics.median(times), 1)


def bench_sac(quick: bool = False) -> dict:
    from mjmultion.agents.sac import SACConfig

    threads = torch.get_num_threads()
    torch.set_num_threads(2)
    try:
        warmup = 1 if quick else 2
        out = {"sac_update_ms": _update_ms(SACConfig(), 3 if quick else 20, warmup), "sac_update_threads": 2,
               "sac_update_batch": 128}
        if not quick:  # the paper's stride-1 networks: 4x the CPU default's update
            out["sac_update_ms_paper"] = _update_ms(SACConfig(arch="paper"), 3, warmup)
    finally:
        torch.set_num_threads(threads)
    return out


def bench_training(quick: bool = False, env_options: dict | None = None) -> dict:
    from mjmultion.agents.training import TrainConfig, train

    # quick: 8 decisions at batch 8, updates from the 7th on (n-step folding holds 2 back; rough figures)
    cfg = TrainConfig(prior="frontier", prior_decisions=6 if quick else 200, eval_episodes=0,
                      checkpoint_minutes=1e6, **({"batch_size": 8} if quick else {}), **(env_options or {}))
    with tempfile.TemporaryDirectory() as tmp:
        counts = train(f"{tmp}/run", cfg, steps=8 if quick else 480, progress=False)
    s = counts["train_seconds"]
    return {"train_decisions_per_hour": round(counts["decisions"] / s * 3600),
            "train_env_steps_per_s": round(counts["env_steps"] / s, 1), "train_workers": cfg.workers,
            "train_decisions_timed": counts["decisions"], "train_updates_timed": counts["updates"],
            "train_batch": cfg.batch_size}


def bench_sam_agent(scene: str, quick: bool = False, env_options: dict | None = None) -> dict:
    import mjmultion
    from mjmultion.agents import make_agent
    from mjmultion.agents.learned import default_policy_path, save_policy
    from mjmultion.agents.sac import SAC
    from mjmultion.agents.view import ViewConfig
    from mjmultion.runner import start_episode

    shipped = default_policy_path("sam").is_file()
    with tempfile.TemporaryDirectory() as tmp:
        path = default_policy_path("sam") if shipped else save_policy(f"{tmp}/sam.pt", SAC(), "sam", ViewConfig())
        times = []
        for episode in range(1 if quick else 3):
            env = mjmultion.load(scene, k=3, episode=episode, max_steps=50 if quick else 400, **(env_options or {}))
            agent = make_agent("sam", seed=episode, policy=path)
            ts, _ = start_episode(env, agent)
            while not ts.last():
                t = time.perf_counter()
                ts = env.step(agent.act(ts))
                times.append(time.perf_counter() - t)
            env.close()
    # the mean: a step that makes a decision (map copy, view, networks, snapping) costs more than the others
    return {"sam_agent_step_ms": round(1e3 * statistics.fmean(times), 3),
            "sam_agent_step_median_ms": round(1e3 * statistics.median(times), 3),
            "sam_agent_policy": "shipped" if shipped else "untrained (no shipped policy yet)"}
