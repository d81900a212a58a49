"""Can the policy's view predict the teacher's choice? An offline fit of a run's stored labels.

    python tools/label_fit.py --train runs/sam_bc04 --test runs/sam_bc4 [--epochs 20] [--seed 0] [--between]
        [--save FILE]
    python tools/label_fit.py --policy runs/sam_bc4/policy.pt --test runs/sam_bc16_fresh1

A run trained with ``--bc-weight`` keeps, beside each view in its replay chunks, the action its
``--prior`` teacher would have taken there (`training.read_chunk`'s ``label``). This fits the
actor's own network (the convs, the head and the MLP of `agents.sac`, its mean through tanh) to
those labels by mean squared error, with DrQ's random shift, on the ``--train`` runs' chunks
(online and prior), and measures it on the ``--test`` runs' online chunks (the states their
learners met). It prints the mean squared error, per decision, of:

- the fit;
- the action 0 (with ``goal="blob"``: the nearest-frontier explorer's choice);
- the mean label of the training data (the best constant).

and the share of the test labels' variance about the best constant that the fit explains, then how
often it departs from the action 0 where the teacher does and where it does not (`score`). With
the room oracle as the teacher, a fit no better than the constant says that the view does not
show which frontier leads to the rooms that hold the targets, at this amount of data.
The two sets of runs should not share states: runs with the same seed share their prior phase,
which is why only the test runs' online chunks are used. A ``--train`` run trained with
``--label-every`` is fitted on its label chunks instead (each decision's state and those the teacher
labelled between decisions); ``--between`` requires them of every run. ``--save FILE`` writes the
fitted network as a policy file for ``tools/evaluate.py --policy sam=FILE``: imitation of the
teacher alone, with no reinforcement learning, a diagnostic and not a trained SAM. ``--policy``
scores a trained policy file (its deterministic action, as evaluation takes it) on the ``--test``
states in place of a fit; its "best constant" is then the test labels' own mean, which flatters
the constant.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402


def load_labelled(runs: list[Path], kinds: tuple[str, ...]) -> dict:
    """view (N, C, S, S), targets and label of the runs' replay chunks of those kinds ("labels": the
    label chunks of a run trained with --label-every)."""
    from mjmultion.agents.training import read_chunk, read_label_chunk

    chunks = [(read_label_chunk if kind == "labels" else read_chunk)(p) for run in runs for kind in kinds
              for p in sorted((run / "replay").glob(f"{kind}_*.npz"))]
    if not chunks:
        raise SystemExit(f"label_fit.py: error: no {' or '.join(kinds)} replay chunk in {', '.join(map(str, runs))}")
    if any(c["label"] is None for c in chunks):
        raise SystemExit("label_fit.py: error: a run kept no teacher labels (it was not trained with --bc-weight)")
    return {k: np.concatenate([c[k] for c in chunks]) for k in ("view", "targets", "label")}


def load_training(runs: list[Path], between: bool) -> dict:
    """The labelled states to fit: each run's label chunks (`--label-every`, each decision's state
    included) where it has them or ``between`` asks for them, else its replay chunks (online and prior)."""
    parts = [load_labelled([run], ("labels",) if between or any((run / "replay").glob("labels_*.npz"))
                           else ("online", "prior")) for run in runs]
    return {k: np.concatenate([p[k] for p in parts]) for k in ("view", "targets", "label")}


def train_actor(train: dict, epochs: int, seed: int, batch: int = 128, lr: float = 1e-3) -> tuple:
    """(convs, actor, SACConfig): the actor's network fitted to the labels (`sac.imitate`: mean
    squared error of its mean through tanh, with DrQ's random shift)."""
    import torch

    from mjmultion.agents.sac import Actor, Convs, SACConfig, imitate

    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    cfg = SACConfig(in_channels=train["view"].shape[1], view_size=train["view"].shape[2])
    conv = Convs(cfg)
    actor = Actor(conv.out_dim, cfg)
    views = train["view"].transpose(0, 2, 3, 1)  # channels last, as the replay buffer keeps them
    imitate(conv, actor, views, train["targets"], train["label"], epochs, rng, batch, lr, cfg.pad)
    return conv, actor, cfg


def predict(conv, actor, data: dict) -> np.ndarray:
    import torch

    from mjmultion.agents.sac import to_input

    with torch.no_grad():
        return torch.cat([torch.tanh(actor(conv(to_input(data["view"][i:i + 256].transpose(0, 2, 3, 1))),
                                           torch.from_numpy(data["targets"][i:i + 256]).float())[0])
                          for i in range(0, len(data["view"]), 256)]).numpy()


def fit(train: dict, test: dict, epochs: int, seed: int, batch: int = 128, lr: float = 1e-3) -> dict:
    """`score` of the network fitted to ``train`` (`train_actor`) on ``test``."""
    conv, actor, _ = train_actor(train, epochs, seed, batch, lr)
    return score(predict(conv, actor, test), test["label"], train["label"].mean(0))


def save_fit(path: Path, conv, actor, cfg, runs: list[Path], meta: dict) -> Path:
    """The fitted network as a policy file (`learned.save_policy`) with the view and agent of the
    runs whose labels it fitted, which must agree; the critic in the file's learner is untrained
    and unused (a policy file holds the acting part only)."""
    import json

    from mjmultion.agents.learned import save_policy
    from mjmultion.agents.sac import SAC
    from mjmultion.agents.training import TrainConfig

    configs = [TrainConfig.from_dict(json.loads((run / "config.json").read_text())) for run in runs]
    views, agents = {json.dumps(c.view().to_dict()) for c in configs}, {c.agent for c in configs}
    if len(views) > 1 or len(agents) > 1:
        raise SystemExit(f"label_fit.py: error: --save needs runs of one agent and one view; "
                         f"{', '.join(map(str, runs))} have agents {sorted(agents)} and {len(views)} views")
    view = configs[0].view()
    if (view.channels, view.size) != (cfg.in_channels, cfg.view_size):
        raise SystemExit(f"label_fit.py: error: the runs' view ({view.channels} x {view.size}) is not the "
                         f"labelled states' ({cfg.in_channels} x {cfg.view_size})")
    sac = SAC(cfg)
    sac.conv.load_state_dict(conv.state_dict())
    sac.actor.load_state_dict(actor.state_dict())
    return save_policy(path, sac, configs[0].agent, view, meta={**meta, "fitted_on": [str(r) for r in runs]})


AGREE, DEPART = 0.02, 0.1  # |action| at most AGREE: the explorer's blob; above DEPART (0.6 m): away from it


def score(pred: np.ndarray, y: np.ndarray, const: np.ndarray) -> dict:
    """Mean squared errors per decision of the predictions, of the action 0 and of a constant, the
    share of the variance explained, and the agreement: where the teacher departs from the action 0
    (|label| > AGREE), how often the prediction departs too (|pred| > DEPART) and how often it lies
    nearer the label than the action 0 does; where the teacher does not, how often it departs."""
    mse = {"fit": float(((pred - y) ** 2).sum(1).mean()), "zero": float((y ** 2).sum(1).mean()),
           "constant": float(((y - const) ** 2).sum(1).mean())}
    mse["explained"] = 1.0 - mse["fit"] / mse["constant"]
    away, moves = np.linalg.norm(y, axis=1) > AGREE, np.linalg.norm(pred, axis=1) > DEPART
    nearer = np.linalg.norm(pred - y, axis=1) < np.linalg.norm(y, axis=1)
    mse["teacher_departs"] = float(away.mean())
    mse["departs_with"] = float(moves[away].mean()) if away.any() else float("nan")
    mse["nearer_with"] = float(nearer[away].mean()) if away.any() else float("nan")
    mse["departs_alone"] = float(moves[~away].mean()) if (~away).any() else float("nan")
    return mse


def policy_predictions(path: Path, test: dict) -> np.ndarray:
    """A trained policy's deterministic actions on the test states."""
    from mjmultion.agents.learned import load_policy

    policy = load_policy(path)
    return np.stack([policy.act(v, t) for v, t in zip(test["view"], test["targets"])])


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    source = ap.add_mutually_exclusive_group(required=True)
    source.add_argument("--train", nargs="+", type=Path, help="runs whose labels are fitted")
    source.add_argument("--policy", type=Path, help="a trained policy file to score instead of a fit")
    ap.add_argument("--test", nargs="+", type=Path, required=True, help="runs whose online labels measure the fit")
    ap.add_argument("--epochs", type=int, default=20)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--save", type=Path, help="write the fitted network as a policy file (tools/evaluate.py "
                    "--policy sam=FILE): imitation alone, a diagnostic, not a trained SAM")
    ap.add_argument("--between", action="store_true",
                    help="fit the --train runs' label chunks (--label-every: the states between decisions too)")
    args = ap.parse_args(argv)
    if args.epochs < 1:
        ap.error("--epochs must be >= 1")
    if args.policy is not None and (args.between or args.save):
        ap.error("--between and --save are for a fit of --train runs; a --policy is not fitted")
    test = load_labelled(args.test, ("online",))
    if args.policy is not None:
        out = score(policy_predictions(args.policy, test), test["label"], test["label"].mean(0))
        print(f"policy {args.policy}, test {len(test['label'])} decisions")
    else:
        train = load_training(args.train, args.between)
        conv, actor, cfg = train_actor(train, args.epochs, args.seed)
        out = score(predict(conv, actor, test), test["label"], train["label"].mean(0))
        if args.save is not None:
            save_fit(args.save, conv, actor, cfg, args.train,
                     {"labelled_states": len(train["label"]), "epochs": args.epochs, "seed": args.seed,
                      "test": [str(r) for r in args.test], "explained": out["explained"]})
            print(f"wrote {args.save}")
        print(f"train {len(train['label'])} labelled states, "
              f"test {len(test['label'])} decisions")
    print(f"mean squared error per decision: fit {out['fit']:.4f}, action 0 {out['zero']:.4f}, "
          f"best constant {out['constant']:.4f}; the fit explains {100 * out['explained']:.1f}% of the variance")
    print(f"the teacher departs from the action 0 (|label| > {AGREE}) on {100 * out['teacher_departs']:.0f}% of the "
          f"decisions; there the fit departs (|action| > {DEPART}) on {100 * out['departs_with']:.0f}% and lies "
          f"nearer the label than the action 0 on {100 * out['nearer_with']:.0f}%; elsewhere it departs on "
          f"{100 * out['departs_alone']:.0f}%")
    return 0


if __name__ == "__main__":
    sys.exit(main())
