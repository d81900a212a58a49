"""Writes tests/data/policy_actions.npz: what each shipped policy did on fixed views, for
tests/test_policy_actions.py (the refactored learner must act exactly as the code that shipped them).

Made once, at commit e056a1d (before sac.py, learned.py and view.py were trimmed):
    MUJOCO_GL=egl .venv/bin/python tests/data/make_policy_actions.py
Each policy acts on the views of a short real rollout of itself (Bramley, k = 3, the train split's
episode 0, its first decisions) and on seeded random 0/1 views; the file keeps the views, the
targets, the deterministic actions, the sampled actions (the policy's generator seeded 0 before
each), and for the rollout's decisions the decoded goal cell, the pose and the snapshot's map
(bit-packed) so that the view and the decoding are checked too.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

POLICIES = ("sam", "psm", "msemexp")
SCENE, K, EPISODE, STEPS = "Bramley", 3, 0, 100
RANDOM = 6  # seeded random views per policy


def main() -> None:
    import torch

    import mjmultion
    from mjmultion.agents.learned import LearnedSource, default_policy_path, load_policy
    from mjmultion.agents.modular import ModularNavigator
    from mjmultion.runner import run_episode

    out = {}
    for name in POLICIES:
        policy = load_policy(default_policy_path(name), agent=name)
        records = []

        class Recording(LearnedSource):
            def choose(self, request, records=records):
                goal = super().choose(request)
                records.append((request, goal))
                return goal

        env = mjmultion.load(SCENE, k=K, split="train", episode=EPISODE, max_steps=STEPS,
                             **({"reward": "psm"} if name == "psm" else {}))
        run_episode(env, ModularNavigator(Recording(policy), rng=np.random.default_rng(0)))
        env.close()
        decoder = LearnedSource(policy).decoder
        views, targets, cells, poses = [], [], [], []
        for request, goal in records:
            views.append(decoder.view(request))
            targets.append(request.targets)
            cells.append(np.argwhere(goal)[0])
            poses.append(request.pose)
        rng = np.random.default_rng([7, POLICIES.index(name)])
        s, c = policy.view.size, policy.view.channels
        for i in range(RANDOM):
            views.append((rng.random((c, s, s)) < (0.02 + 0.1 * i)).astype(np.uint8))
            targets.append((rng.random(16) < 0.2).astype(np.float32))
        det = np.stack([policy.act(v, t) for v, t in zip(views, targets)])
        sampled = []
        for v, t in zip(views, targets):
            policy.generator.manual_seed(0)
            sampled.append(policy.act(v, t, sample=True))
        last = records[-1][0]
        out.update({f"{name}/views": np.packbits(np.stack(views)),
                    f"{name}/views_shape": np.array(np.stack(views).shape),
                    f"{name}/targets": np.stack(targets).astype(np.float32), f"{name}/actions": det,
                    f"{name}/sampled": np.stack(sampled), f"{name}/cells": np.stack(cells),
                    f"{name}/poses": np.stack(poses), f"{name}/decisions": np.array(len(records)),
                    f"{name}/map": np.packbits(last.map.channels),
                    f"{name}/map_shape": np.array(last.map.channels.shape),
                    f"{name}/grid": np.array([last.map.grid.x0, last.map.grid.y0, last.map.grid.rows,
                                              last.map.grid.cols, last.map.grid.res])})
        print(name, len(records), "decisions", det[:2], torch.__version__)
    path = Path(__file__).with_name("policy_actions.npz")
    np.savez_compressed(path, **out)
    print(path, path.stat().st_size, "bytes")


if __name__ == "__main__":
    main()
