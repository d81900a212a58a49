"""The map prior's speed (mjmultion bench): one call on the navigator's map, two torch threads.

``prior_ms``: the median of one `prior.net.Prior` call (pooling the (20, 680, 680) map to the
(10, 170, 170) input, the network, the sigmoid) over real maps of a frontier-explorer episode in a
shipped test apartment (snapshots every 25 steps), with the shipped prior, a given one, or, when
neither exists, an untrained net of the shipped architecture (``prior_file`` says which). The issue's
budget: at most 15 ms (it runs once per decision of 25 steps). ``prior_ms_one_thread``: the same with
one thread, as an evaluation worker runs it; on a loaded two-core machine the two-thread figure
mostly measures the threads waiting for each other.
"""

from __future__ import annotations

import statistics
import tempfile
import time


def bench_prior(quick: bool = False, path=None) -> dict:
    import numpy as np
    import torch

    import mjmultion
    from mjmultion.agents import make_agent
    from mjmultion.benchmarks.mapping import BENCH_SCENE
    from mjmultion.prior.net import SHIPPED_PRIOR, PriorNet, load_prior, save_prior
    from mjmultion.runner import run_episode

    maps = []

    def grab(ts, agent, traj):
        if int(ts.observation["step"]) % 25 == 0:
            maps.append(agent.semantic_map.map.astype(np.uint8))

    env = mjmultion.load(BENCH_SCENE, k=2, split="test", episode=0, max_steps=50 if quick else 200)
    try:
        run_episode(env, make_agent("frontier", 0), on_step=grab)
    finally:
        env.close()
    with tempfile.TemporaryDirectory() as tmp:
        if path is not None:
            which = str(path)
        elif SHIPPED_PRIOR.is_file():
            path, which = SHIPPED_PRIOR, "shipped"
        else:
            path, which = save_prior(f"{tmp}/untrained.pt", PriorNet()), "untrained (none shipped yet)"
        prior = load_prior(path)
        threads = torch.get_num_threads()
        times = {}
        try:
            for n in (2, 1):  # 2: the budget; 1: as evaluation workers run it (load_prior's setting)
                torch.set_num_threads(n)
                for m in maps[:2]:
                    prior(m)
                times[n] = []
                for _ in range(3 if quick else 5):
                    for m in maps:
                        t = time.perf_counter()
                        prior(m)
                        times[n].append(time.perf_counter() - t)
        finally:
            torch.set_num_threads(threads)
    return {"prior_ms": round(1e3 * statistics.median(times[2]), 3), "prior_threads": 2,
            "prior_ms_one_thread": round(1e3 * statistics.median(times[1]), 3), "prior_calls": len(times[2]),
            "prior_file": which}
