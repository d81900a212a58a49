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
    out = {k: np.concatenate([c[k] for c in chunks]) for k in ("view", "targets", "label")}
    if all(c.get("candidates") is not None for c in chunks):  # tools/collect_labels.py's chunks
        out["candidates"] = np.concatenate([c["candidates"] for c in chunks])
    out["chunk"] = np.concatenate([np.full(len(c["label"]), i) for i, c in enumerate(chunks)])
    return out


def load_training(runs: list[Path], between: bool) -> dict:
    """The labelled states to fit: each run's label chunks (`--label-every`, each decision's state
    included) where it has them or ``between`` asks for them, else its replay chunks (online and prior)."""
    parts = [load_labelled([run], ("labels",) if between or any((run / "replay").glob("labels_*.npz"))
                           else ("online", "prior")) for run in runs]
    keys = ("view", "targets", "label", "chunk") + (("candidates",) if all("candidates" in p for p in parts) else ())
    return {k: np.concatenate([p[k] for p in parts]) for k in keys}


def train_actor(train: dict, epochs: int, seed: int, batch: int = 128, lr: float = 1e-3,
                cell: float | None = None) -> tuple:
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
    imitate(conv, actor, views, train["targets"], train["label"], epochs, rng, batch, lr, cfg.pad, cell)
    return conv, actor, cfg


def in_batches(fn, data: dict, *keys: str, size: int = 256) -> np.ndarray:
    """``fn(views, *data[keys])`` over slices of ``size`` states (the views channels last, float32),
    concatenated."""
    out = []
    for i in range(0, len(data["view"]), size):
        views = data["view"][i:i + size].transpose(0, 2, 3, 1).astype(np.float32)
        out.append(fn(views, *(data[k][i:i + size] for k in keys)))
    return np.concatenate(out)


def predict(conv, actor, data: dict) -> np.ndarray:
    """The fitted actor's deterministic actions (tanh of the mean) on the states."""
    import torch

    from mjmultion.agents.sac import to_input

    def actions(views, targets):
        return torch.tanh(actor(conv(to_input(views)), torch.from_numpy(targets).float())[0]).numpy()

    with torch.no_grad():
        return in_batches(actions, data, "targets")


def fit(train: dict, test: dict, epochs: int, seed: int, batch: int = 128, lr: float = 1e-3) -> dict:
    """`score` of the network fitted to ``train`` (`train_actor`) on ``test``."""
    conv, actor, _ = train_actor(train, epochs, seed, batch, lr)
    return score(predict(conv, actor, test), test["label"], train["label"].mean(0))


def run_settings(run: Path) -> tuple:
    """(agent, ViewConfig) of a training run or of a collection (tools/collect_labels.py)."""
    import json

    from mjmultion.agents.training import TrainConfig
    from mjmultion.agents.view import ViewConfig

    d = json.loads((run / "config.json").read_text())
    if "view" in d:  # a collection
        return d["agent"], ViewConfig(**d["view"])
    c = TrainConfig.from_dict(d)
    return c.agent, c.view()


def run_view(run: Path):
    return run_settings(run)[1]


def save_fit(path: Path, conv, actor, cfg, runs: list[Path], meta: dict) -> Path:
    """The fitted network as a policy file (`learned.save_policy`) with the view and agent of the
    runs whose labels it fitted, which must agree; the critic in the file's learner is untrained
    and unused (a policy file holds the acting part only)."""
    import json

    from mjmultion.agents.learned import save_policy
    from mjmultion.agents.sac import SAC

    found = [run_settings(run) for run in runs]
    views, agents = {json.dumps(v.to_dict()) for _, v in found}, {a for a, _ in found}
    if len(views) > 1 or len(agents) > 1:
        raise SystemExit(f"label_fit.py: error: --save needs runs of one agent and one view; "
                         f"{', '.join(map(str, runs))} have agents {sorted(agents)} and {len(views)} views")
    view = found[0][1]
    if (view.channels, view.size) != (cfg.in_channels, cfg.view_size):
        raise SystemExit(f"label_fit.py: error: the runs' view ({view.channels} x {view.size}) is not the "
                         f"labelled states' ({cfg.in_channels} x {cfg.view_size})")
    sac = SAC(cfg)
    sac.conv.load_state_dict(conv.state_dict())
    sac.actor.load_state_dict(actor.state_dict())
    return save_policy(path, sac, found[0][0], view, meta={**meta, "fitted_on": [str(r) for r in runs]})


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


# ---- the scorer: which blob, as a choice among the candidates ----------------------------------
def teacher_choice(label: np.ndarray, candidates: np.ndarray) -> np.ndarray:
    """int (N,): the index of the candidate the teacher chose (its label, within AGREE), -1 where
    its goal was no candidate (no blob left: the teacher's fallback)."""
    d = np.linalg.norm(candidates - label[:, None], axis=2)
    d[np.isnan(d)] = np.inf
    best = d.argmin(1)
    return np.where(d[np.arange(len(d)), best] <= AGREE, best, -1)


MAX_RANK = 32  # training.MAX_CANDIDATES


class Scorer:
    """The critic's shape as a classifier: the convs, a head to 50 features, and an MLP of the
    features, the targets and one candidate's action to that candidate's logit, plus a learned bias
    per rank (the candidates come nearest first: rank 0 is the explorer's blob)."""

    def __init__(self, in_channels: int, view_size: int, seed: int, cell: float):
        import torch

        from mjmultion.agents.sac import Convs, Head, SACConfig, _mlp

        torch.manual_seed(seed)
        self.cfg, self.cell = SACConfig(in_channels=in_channels, view_size=view_size), cell
        self.conv = Convs(self.cfg)
        self.head = Head(self.conv.out_dim, self.cfg)
        self.mlp = _mlp(self.cfg.feature_dim + self.cfg.num_targets + self.cfg.action_dim, self.cfg.hidden_dim, 1)
        self.rank_bias = torch.nn.Parameter(torch.zeros(MAX_RANK))

    def parameters(self):
        return [*self.conv.parameters(), *self.head.parameters(), *self.mlp.parameters(), self.rank_bias]

    def logits(self, views: np.ndarray, targets, candidates):
        """(B, K) logits for float32 (B, S, S, C) views; NaN candidates get -inf."""
        import torch

        from mjmultion.agents.sac import to_input

        h = self.head(self.conv(to_input(views)))
        cands = torch.as_tensor(candidates).float()
        valid = ~torch.isnan(cands[..., 0])
        k = cands.shape[1]
        x = torch.cat([h[:, None].expand(-1, k, -1), torch.as_tensor(targets).float()[:, None].expand(-1, k, -1),
                       torch.nan_to_num(cands)], 2)
        return (self.mlp(x).squeeze(2) + self.rank_bias[:k]).masked_fill(~valid, float("-inf"))

    def fit(self, data: dict, epochs: int, rng: np.random.Generator, batch: int = 128, lr: float = 1e-3) -> None:
        """Softmax cross-entropy of the teacher's choice among the candidates, with random shifts."""
        import torch
        import torch.nn.functional as F

        from mjmultion.agents.sac import random_shift_moving

        choice = teacher_choice(data["label"], data["candidates"])
        keep = np.flatnonzero(choice >= 0)
        views = data["view"].transpose(0, 2, 3, 1)
        opt = torch.optim.Adam(self.parameters(), lr=lr)
        for _ in range(epochs):
            for idx in np.array_split(rng.permutation(keep), max(1, len(keep) // batch)):
                shifted, cands = random_shift_moving(views[idx], self.cfg.pad, rng, self.cell,  # the candidates
                                                     data["candidates"][idx])  # move with the view
                logits = self.logits(shifted, data["targets"][idx], cands)
                loss = F.cross_entropy(logits, torch.from_numpy(choice[idx]))
                opt.zero_grad()
                loss.backward()
                opt.step()

    def choose(self, data: dict) -> np.ndarray:
        """int (N,): the candidate of the highest logit (-1 with none)."""
        import torch

        def best(views, targets, candidates):
            logits = self.logits(views, targets, candidates)
            return np.where(torch.isinf(logits).all(1).numpy(), -1, logits.argmax(1).numpy())

        with torch.no_grad():
            return in_batches(best, data, "targets", "candidates")


class SpatialScorer(Scorer):
    """A score map over the view's local window, read at each candidate's cell: stride-1 convs with
    dilations 1, 2, 4, 8 (31 cells, about 8 m, seen by each score) over the view's 40 channels and
    the targets as 16 constant channels, then a 1 x 1 conv to one score per cell. Equivariant to
    where a blob lies in the window, as the MLP over pooled features is not."""

    def __init__(self, in_channels: int, view_size: int, seed: int, cell: float):
        import torch
        from torch import nn

        from mjmultion.agents.sac import SACConfig

        torch.manual_seed(seed)
        self.cfg, self.cell, self.size = SACConfig(in_channels=in_channels, view_size=view_size), cell, view_size
        layers, c = [], in_channels + self.cfg.num_targets
        for d in (1, 2, 4, 8):
            layers += [nn.Conv2d(c, 32, 3, padding=d, dilation=d), nn.ReLU(inplace=True)]
            c = 32
        self.net = nn.Sequential(*layers, nn.Conv2d(32, 1, 1))
        self.rank_bias = torch.nn.Parameter(torch.zeros(MAX_RANK))

    def parameters(self):
        return [*self.net.parameters(), self.rank_bias]

    def logits(self, views: np.ndarray, targets, candidates):
        import torch

        from mjmultion.agents.sac import to_input

        x = to_input(views)
        t = torch.as_tensor(targets).float()[:, :, None, None].expand(-1, -1, x.shape[2], x.shape[3])
        score = self.net(torch.cat([x, t], 1)).flatten(1)  # (B, S * S)
        cands = torch.as_tensor(candidates).float()
        valid = ~torch.isnan(cands[..., 0])
        # an action's view cell: its point (a + 1) / 2 of the window, in cells of 1 / cell action units
        rc = torch.clamp(((torch.nan_to_num(cands) + 1) / self.cell).floor().long(), 0, self.size - 1)
        idx = rc[..., 1] * self.size + rc[..., 0]
        return (score.gather(1, idx) + self.rank_bias[:idx.shape[1]]).masked_fill(~valid, float("-inf"))


SCORERS = {"mlp": Scorer, "spatial": SpatialScorer}


def choice_report(choice: np.ndarray, teacher: np.ndarray) -> dict:
    """How a choice among the candidates (0: the explorer's) meets the teacher's, on the states
    where the teacher chose a candidate: agreement, and of the choice's departures from the
    explorer those that are the teacher's (right) and those where the teacher kept to it (wrong)."""
    ok = teacher >= 0
    choice, teacher = choice[ok], teacher[ok]
    departs = choice > 0
    return {"states": int(ok.sum()), "agree": float((choice == teacher).mean()),
            "explorer_agrees": float((teacher == 0).mean()), "departs": float(departs.mean()),
            "right": float((departs & (choice == teacher)).mean()),
            "wrong_stay": float((departs & (teacher == 0)).mean()),
            "wrong_other": float((departs & (teacher > 0) & (choice != teacher)).mean()),
            "caught": float(((choice == teacher) & (teacher > 0)).sum() / max(1, (teacher > 0).sum()))}


def cross_fitted_choices(train: dict, epochs: int, seed: int, cell: float, kind: str = "mlp") -> np.ndarray:
    """The scorer's choice on every training state from a scorer that never saw that state's chunk
    (two folds, even and odd chunks), so that the choice is what the view predicts, not a memory."""
    choice = np.full(len(train["label"]), -1)
    fold = train["chunk"] % 2
    for f in (0, 1):
        part = {k: v[fold != f] for k, v in train.items()}
        other = {k: v[fold == f] for k, v in train.items()}
        scorer = SCORERS[kind](train["view"].shape[1], train["view"].shape[2], seed + f, cell)
        scorer.fit(part, epochs, np.random.default_rng([seed, f]))
        choice[fold == f] = scorer.choose(other)
    return choice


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
    ap.add_argument("--scorer", choices=("mlp", "spatial"),
                    help="fit a choice among the candidate blobs (runs of tools/collect_labels.py) instead of a "
                         "point: mlp, the critic's shape, or spatial, a score map over the window; with --save, the "
                         "actor is fitted to the choices of scorers that never saw the state")
    ap.add_argument("--shift-labels", action="store_true",
                    help="move each label with its randomly shifted view (its point is in the view's window); "
                         "by default labels stay put, as DrQ's actions do")
    ap.add_argument("--between", action="store_true",
                    help="fit the --train runs' label chunks (--label-every: the states between decisions too)")
    args = ap.parse_args(argv)
    if args.epochs < 1:
        ap.error("--epochs must be >= 1")
    if args.policy is not None and (args.between or args.save or args.scorer):
        ap.error("--between, --save and --scorer are for a fit of --train runs; a --policy is not fitted")
    if args.scorer:
        return main_scorer(args)
    test = load_labelled(args.test, ("online",))
    if args.policy is not None:
        out = score(policy_predictions(args.policy, test), test["label"], test["label"].mean(0))
        print(f"policy {args.policy}, test {len(test['label'])} decisions")
    else:
        train = load_training(args.train, args.between)
        cell = run_view(args.train[0]).cell if args.shift_labels else None
        conv, actor, cfg = train_actor(train, args.epochs, args.seed, cell=cell)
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


def _print_choices(what: str, r: dict) -> None:
    print(f"{what}: agrees with the teacher on {100 * r['agree']:.1f}% of {r['states']} states (the explorer's blob: "
          f"{100 * r['explorer_agrees']:.1f}%); departs from the explorer's blob on {100 * r['departs']:.1f}%: "
          f"to the teacher's {100 * r['right']:.1f}%, where the teacher kept to it {100 * r['wrong_stay']:.1f}%, "
          f"elsewhere {100 * r['wrong_other']:.1f}%; catches {100 * r['caught']:.1f}% of the teacher's departures")


def main_scorer(args) -> int:
    """--scorer: the choice among the candidates, fitted and measured; with --save, an actor fitted to
    cross-fitted choices, as a policy file."""
    train = load_training(args.train, between=True)
    test = load_labelled(args.test, ("labels",))
    if "candidates" not in train or "candidates" not in test:
        raise SystemExit("label_fit.py: error: --scorer needs runs of tools/collect_labels.py (label chunks with "
                         "the candidates' actions)")
    teacher = teacher_choice(test["label"], test["candidates"])
    cell = run_view(args.train[0]).cell
    scorer = SCORERS[args.scorer](train["view"].shape[1], train["view"].shape[2], args.seed, cell)
    scorer.fit(train, args.epochs, np.random.default_rng(args.seed))
    print(f"train {len(train['label'])} labelled states, test {len(test['label'])}")
    _print_choices(f"the {args.scorer} scorer", choice_report(scorer.choose(test), teacher))
    if args.save is not None:
        choice = cross_fitted_choices(train, args.epochs, args.seed, cell, args.scorer)
        rows = np.arange(len(choice))
        label = np.where((choice >= 0)[:, None], np.nan_to_num(train["candidates"][rows, np.maximum(choice, 0)]),
                         train["label"]).astype(np.float32)
        conv, actor, cfg = train_actor({**train, "label": label}, args.epochs, args.seed, cell=cell)
        pred = predict(conv, actor, test)
        d = np.linalg.norm(test["candidates"] - pred[:, None], axis=2)
        d[np.isnan(d)] = np.inf
        nearest = np.where(np.isinf(d).all(1), -1, d.argmin(1))  # the candidate its point lies nearest
        report = choice_report(nearest, teacher)
        _print_choices("the actor fitted to the cross-fitted choices (its point's nearest candidate)", report)
        save_fit(args.save, conv, actor, cfg, args.train,
                 {"labelled_states": len(train["label"]), "epochs": args.epochs, "seed": args.seed,
                  "test": [str(r) for r in args.test], "scorer": True, "agree": report["agree"]})
        print(f"wrote {args.save}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
