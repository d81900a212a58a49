"""How far the shipped policies' goals lie from where the nearest-frontier explorer would go.

    python tools/policy_actions.py runs/sam [--agents sam,psm,msemexp]

With ``goal="residual"`` the action (0, 0) is the live frontier cell nearest to the robot, the
frontier explorer's choice, and an action a is a point a * local_size * res / 2 metres from it
(then snapped to the frontier). This applies each shipped policy, deterministically, to the views
of the run's replay chunks (``replay/online_*.npz``: states the learner itself met, each with the
targets it had left; for PSM only its current class is set) and prints the distance of its
points from the window's centre, in metres, with the same for the actions stored with those
views (the learner's own, sampled, in training) and with the prior data's (``replay/prior_*``:
the teacher's).

    python tools/policy_actions.py --rewards runs/sam runs/psm runs/msemexp

prints instead, per run, the rewards stored in its replay chunks (n-step sums, online and prior
data) and the last logged critic value, temperature and policy entropy (``scalars.csv``).

    python tools/policy_actions.py --critic runs/sam_blobc [runs/...] [--states 400] [--grid 9]

loads each run's last checkpoint (critic and actor) and, on the last ``--states`` states of its
replay (its own, online), evaluates the critic's min(Q1, Q2) on a grid of actions over the whole
window (``--grid`` points per axis, corners included) and at the actor's mean. It prints, averaged over
the states, Q at the action 0 (the explorer's choice), the grid's best Q minus it and its spread, how often
the best grid action lies on the window's edge, how far (in metres) the best grid action and the actor's
mean lie from the action 0, and the critic's TD error (the root of half the last logged critic loss,
which sums the two heads' squared errors), to set those differences against.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402


def load_chunks(run: Path, kind: str) -> dict:
    """The run's replay chunks of one kind (online, prior), concatenated (`training.read_chunk`)."""
    from mjmultion.agents.training import read_chunk

    chunks = [read_chunk(path) for path in sorted((run / "replay").glob(f"{kind}_*.npz"))]
    if not chunks:
        raise SystemExit(f"policy_actions.py: error: {run / 'replay'} holds no {kind}_*.npz chunk")
    return {name: np.concatenate([c[name] for c in chunks]) for name in ("view", "targets", "action", "reward")}


def describe(name: str, actions: np.ndarray, metres: float) -> str:
    d = np.linalg.norm(actions, axis=1) * metres
    return (f"{name:28s} n={len(d):5d}  distance from the nearest frontier: median {np.median(d):.2f} m, "
            f"mean {d.mean():.2f} m, beyond 1 m {100 * (d > 1).mean():.0f}%, beyond 3 m {100 * (d > 3).mean():.0f}%")


def last_logged(run: Path) -> dict:
    """tag -> (decisions, value) of the last row logged for each tag in the run's scalars.csv."""
    import csv

    last = {}
    with open(run / "scalars.csv") as f:
        for row in csv.DictReader(f):
            last[row["tag"]] = (row["decisions"], float(row["value"]))
    return last


def rewards(run: Path) -> None:
    for kind in ("online", "prior"):
        if any((run / "replay").glob(f"{kind}_*.npz")):
            r = load_chunks(run, kind)["reward"].ravel()
            print(f"{run.name:10s} {kind:6s} rewards n={len(r):5d}  mean {r.mean():.3f}  std {r.std():.3f}  "
                  f"min {r.min():.2f}  max {r.max():.2f}")
    last = last_logged(run)
    print(f"{run.name:10s} last logged: " + ", ".join(f"{tag} {v:.4g} (at {d} decisions)" for tag, (d, v) in
                                                     sorted(last.items()) if tag in ("losses/q", "losses/alpha",
                                                                                    "losses/entropy")))


def critic(run: Path, states: int, grid: int, metres: float) -> None:
    import json

    import torch

    from mjmultion.agents.sac import SAC
    from mjmultion.agents.training import CHECKPOINT, TrainConfig

    if not (run / CHECKPOINT).is_file():
        raise SystemExit(f"policy_actions.py: error: {run / CHECKPOINT} does not exist")
    config = TrainConfig.from_dict(json.loads((run / "config.json").read_text()))  # a field added since: its default
    sac = SAC(config.sac())
    sac.load_training_state(torch.load(run / CHECKPOINT, map_location="cpu", weights_only=False)["sac"])
    online = load_chunks(run, "online")
    views, targets = online["view"][-states:], torch.as_tensor(online["targets"][-states:]).float()
    axis = np.linspace(-1, 1, grid)
    actions = torch.as_tensor(np.stack(np.meshgrid(axis, axis, indexing="ij"), -1).reshape(-1, 2)).float()
    edge = (actions.abs().max(1).values == 1).numpy()
    q, mean = [], []
    with torch.no_grad():
        for i in range(0, len(views), 50):
            x = torch.from_numpy(views[i:i + 50]).float().contiguous(memory_format=torch.channels_last)
            conv, t = sac.conv(x), targets[i:i + 50]
            n = len(t)
            q1, q2 = sac.critic(conv.repeat_interleave(len(actions), 0), t.repeat_interleave(len(actions), 0),
                                actions.repeat(n, 1))
            q.append(torch.min(q1, q2).reshape(n, len(actions)).numpy())
            mean.append(torch.tanh(sac.actor(conv, t)[0]).numpy())
    q, mean = np.concatenate(q), np.concatenate(mean)
    zero = q[:, np.argmin(np.abs(actions.numpy()).sum(1))]
    best = q.argmax(1)
    td = (last_logged(run).get("losses/critic_loss", (None, float("nan")))[1] / 2) ** 0.5
    print(f"{run.name:18s} states {len(q)}, grid {grid}x{grid}, updates {sac.updates}: Q(0) {zero.mean():.2f}, "
          f"best grid Q - Q(0) {(q.max(1) - zero).mean():.2f} (median {np.median(q.max(1) - zero):.2f}), "
          f"Q spread over the grid (max - min) {(q.max(1) - q.min(1)).mean():.2f}, best on the edge "
          f"{100 * edge[best].mean():.0f}% (of the grid: {100 * edge.mean():.0f}%), best's distance "
          f"{np.linalg.norm(actions.numpy()[best], axis=1).mean() * metres:.2f} m, the actor's mean's "
          f"{np.linalg.norm(mean, axis=1).mean() * metres:.2f} m; TD error (last) {td:.2f}")


def main(argv=None) -> int:
    from mjmultion.agents.learned import default_policy_path, load_policy
    from mjmultion.mapping.semantic_map import MapConfig

    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", nargs="+", help="training run directory (its replay chunks give the views)")
    ap.add_argument("--rewards", action="store_true", help="print each run's stored rewards and last Q, "
                    "temperature and entropy instead")
    ap.add_argument("--critic", action="store_true", help="print each run's critic over a grid of actions instead")
    ap.add_argument("--states", type=int, default=400, help="--critic: the last N replay states (default 400)")
    ap.add_argument("--grid", type=int, default=9, help="--critic: actions per axis (default 9)")
    ap.add_argument("--agents", default="sam,psm,msemexp", help="shipped policies to apply (default: all three)")
    args = ap.parse_args(argv)
    if args.rewards:
        for run in args.run:
            rewards(Path(run))
        return 0
    if args.critic:
        if args.states < 1 or args.grid < 2:
            ap.error("--states must be >= 1 and --grid >= 2")
        for run in args.run:
            critic(Path(run), args.states, args.grid, MapConfig().local_size * MapConfig().res / 2)
        return 0
    if len(args.run) != 1:
        ap.error("give one run (or --rewards with several)")
    run = Path(args.run[0])
    online = load_chunks(run, "online")
    views, targets, stored = online["view"], online["targets"], online["action"]
    prior = load_chunks(run, "prior")["action"]
    metres = MapConfig().local_size * MapConfig().res / 2
    print(describe(f"{run.name}: stored (sampled)", stored, metres))
    print(describe(f"{run.name}: prior (teacher)", prior, metres))
    for agent in args.agents.split(","):
        policy = load_policy(default_policy_path(agent), agent)
        if agent == "psm":  # only the current class: keep the first remaining one
            first = np.argmax(targets > 0, axis=1)
            t = np.zeros_like(targets)
            t[np.arange(len(t)), first] = targets.max(axis=1)
        else:
            t = targets
        acts = np.stack([policy.act(v, tt) for v, tt in zip(views, t)])
        print(describe(f"shipped {agent} (deterministic)", acts, metres))
    return 0


if __name__ == "__main__":
    sys.exit(main())
