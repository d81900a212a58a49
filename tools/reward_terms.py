"""What SAM's reward pays for: its parts (eqs. 1-5) summed over real episodes of an agent.

    python tools/reward_terms.py [--agent frontier] [--split train] [--k 2] [--scenes 4] [--episodes 1]

Runs the agent on the first ``--episodes`` k-ON episodes of each of the split's first ``--scenes``
scenes (the shipped episode files) and prints, per episode and in total, the sums of SAM's reward
parts: the sub-goal reward, alpha_process * n / N (eq. 5's bonus, paid at every step in which the
geodesic distance to at least one remaining class decreased), alpha_process * d_t (eq. 4's progress)
and CNR, with the number of steps, of forward steps and of steps that earned the n / N bonus.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
os.environ.setdefault("MUJOCO_GL", "egl")

PARTS = ("subgoal", "bonus", "progress", "cnr")


def main(argv=None) -> int:
    from mjmultion.actions import Action
    from mjmultion.agents import AGENTS, make_agent
    from mjmultion.evaluation.runner import run_episode
    from mjmultion.scene.scene import list_scenes
    from mjmultion.task import multion, rewards

    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--agent", default="frontier", choices=AGENTS, help="agent to run (default frontier)")
    ap.add_argument("--split", default="train", choices=("train", "test"))
    ap.add_argument("--k", type=int, default=2)
    ap.add_argument("--scenes", type=int, default=4, help="the split's first N scenes (default 4)")
    ap.add_argument("--episodes", type=int, default=1, help="episodes per scene (default 1)")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    if args.scenes < 1 or args.episodes < 1:
        ap.error("--scenes and --episodes must be >= 1")
    scenes = list_scenes(args.split)[:args.scenes]
    if args.agent == "psm":
        ap.error("psm is rewarded by its own sequence; this tool splits SAM's reward for agents that run without one")

    terms: list[dict] = []  # the parts of each step's reward, as the task computed them
    paid: list[float] = []  # the task's own rewards, to check that every step's parts were recorded

    def record(env, ts):
        if ts.first():  # the reset, before any step
            return
        t = env.task.state.reward_terms  # every step has classes left: the episode ends when none are
        bonus = rewards.ALPHA_PROCESS * (t["n"] / t["N"] if t["n"] > 0 else 0.0)
        terms.append({"subgoal": t["subgoal"], "bonus": bonus, "progress": rewards.ALPHA_PROCESS * t["d_t"],
                      "cnr": t["cnr"], "n": t["n"]})
        paid.append(ts.reward or 0.0)

    total = dict.fromkeys(PARTS, 0.0)
    counts = {"steps": 0, "forward": 0, "bonus_steps": 0, "episodes": 0}
    for scene in scenes:
        for i in range(args.episodes):
            env = multion.load(scene, k=args.k, split=args.split, episode=i, reward="sam")
            terms.clear()
            paid.clear()
            result, traj = run_episode(env, make_agent(args.agent, seed=args.seed),
                                       on_step=lambda ts, agent, traj, env=env: record(env, ts))
            env.close()
            sums = {p: sum(t[p] for t in terms) for p in PARTS}
            if abs(sum(paid) - sum(sums.values())) > 1e-6 or len(terms) != len(traj.actions):
                raise SystemExit(f"reward_terms.py: error: the parts ({sum(sums.values()):.6f} over {len(terms)} "
                                 f"steps) do not add up to the task's reward ({sum(paid):.6f} over "
                                 f"{len(traj.actions)} steps) in {scene} episode {i}")
            forward = sum(a == int(Action.MOVE_FORWARD) for a in traj.actions)
            bonus_steps = sum(t["n"] > 0 for t in terms)
            print(f"{scene:12s} {args.k}-ON ep {i}: {len(terms):4d} steps ({forward} forward, {bonus_steps} "
                  f"with the n/N bonus), success {result.success:.0f}: " +
                  ", ".join(f"{p} {sums[p]:+.2f}" for p in PARTS) + f", return {sum(sums.values()):+.2f}")
            for p in PARTS:
                total[p] += sums[p]
            counts["steps"] += len(terms)
            counts["forward"] += forward
            counts["bonus_steps"] += bonus_steps
            counts["episodes"] += 1
    n = counts["episodes"]
    print(f"mean over {n} episodes of {args.agent}: {counts['steps'] / n:.0f} steps, {counts['forward'] / n:.0f} "
          f"forward, {counts['bonus_steps'] / n:.0f} with the n/N bonus; " +
          ", ".join(f"{p} {total[p] / n:+.2f}" for p in PARTS) + f", return {sum(total.values()) / n:+.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
