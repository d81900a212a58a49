"""Can the policy's view predict the teacher's choice? An offline fit of a run's stored labels.

    python tools/label_fit.py --train runs/sam_bc04 --test runs/sam_bc4 [--epochs 20] [--seed 0] [--between]

A run trained with ``--bc-weight`` keeps, beside each view in its replay chunks, the action its
``--prior`` teacher would have taken there (`training.read_chunk`'s ``label``). This fits the
actor's own network (the convs, the head and the MLP of `agents.sac`, its mean through tanh) to
those labels by mean squared error, with DrQ's random shift, on the ``--train`` runs' chunks
(online and prior), and measures it on the ``--test`` runs' online chunks (the states their
learners met). It prints the mean squared error, per decision, of:

- the fit;
- the action 0 (with ``goal="blob"``: the nearest-frontier explorer's choice);
- the mean label of the training data (the best constant).

and the share of the test labels' variance about the best constant that the fit explains. With
the room oracle as the teacher, a fit no better than the constant says that the view does not
show which frontier leads to the rooms that hold the targets, at this amount of data.
The two sets of runs should not share states: runs with the same seed share their prior phase,
which is why only the test runs' online chunks are used. ``--between`` fits the ``--train`` runs'
label chunks instead (a run trained with ``--label-every``: each decision's state and those the
teacher labelled between decisions).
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


def fit(train: dict, test: dict, epochs: int, seed: int, batch: int = 128, lr: float = 1e-3) -> dict:
    import torch

    from mjmultion.agents.sac import Actor, Convs, SACConfig, random_shift, squared_miss, to_input

    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    cfg = SACConfig(in_channels=train["view"].shape[1], view_size=train["view"].shape[2])
    conv = Convs(cfg)
    actor = Actor(conv.out_dim, cfg)
    opt = torch.optim.Adam(list(conv.parameters()) + list(actor.parameters()), lr=lr)
    views = train["view"].transpose(0, 2, 3, 1)  # channels last, as the replay buffer keeps them
    label = torch.from_numpy(train["label"]).float()
    targets = torch.from_numpy(train["targets"]).float()
    n = len(views)
    for _ in range(epochs):
        for idx in np.array_split(rng.permutation(n), max(1, n // batch)):
            mu, _ = actor(conv(to_input(random_shift(views[idx], cfg.pad, rng))), targets[idx])
            loss = squared_miss(mu, label[idx])
            opt.zero_grad()
            loss.backward()
            opt.step()
    with torch.no_grad():
        pred = torch.cat([torch.tanh(actor(conv(to_input(test["view"][i:i + 256].transpose(0, 2, 3, 1))),
                                           torch.from_numpy(test["targets"][i:i + 256]).float())[0])
                          for i in range(0, len(test["view"]), 256)]).numpy()
    y = test["label"]
    const = train["label"].mean(0)
    mse = {"fit": float(((pred - y) ** 2).sum(1).mean()), "zero": float((y ** 2).sum(1).mean()),
           "constant": float(((y - const) ** 2).sum(1).mean())}
    mse["explained"] = 1.0 - mse["fit"] / mse["constant"]
    return mse


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--train", nargs="+", type=Path, required=True, help="runs whose labels are fitted")
    ap.add_argument("--test", nargs="+", type=Path, required=True, help="runs whose online labels measure the fit")
    ap.add_argument("--epochs", type=int, default=20)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--between", action="store_true",
                    help="fit the --train runs' label chunks (--label-every: the states between decisions too)")
    args = ap.parse_args(argv)
    if args.epochs < 1:
        ap.error("--epochs must be >= 1")
    train = load_labelled(args.train, ("labels",) if args.between else ("online", "prior"))
    test = load_labelled(args.test, ("online",))
    out = fit(train, test, args.epochs, args.seed)
    print(f"train {len(train['label'])} labelled {'states' if args.between else 'decisions'}, "
          f"test {len(test['label'])} decisions; "
          f"test labels away from the action 0: {100 * (np.linalg.norm(test['label'], axis=1) > 0.02).mean():.0f}%")
    print(f"mean squared error per decision: fit {out['fit']:.4f}, action 0 {out['zero']:.4f}, "
          f"best constant {out['constant']:.4f}; the fit explains {100 * out['explained']:.1f}% of the variance")
    return 0


if __name__ == "__main__":
    sys.exit(main())
