"""Training curves from run directories (their scalars.csv), as PNG.

    mjmultion plot-training runs/sam [runs/psm runs/msemexp] --out docs/training/curves.png
        [--frontier] [--table docs/training/runs.md] [--x decisions|env_steps]

One column per measure: held-out success and G-SPL (eval/) and training-episode success (charts/)
against training hours (--x decisions: against the decisions trained on, the budget's unit, for
runs whose hours are not comparable; --x env_steps: against the low-level steps, the unit of an
--env-steps budget, for goal parameterisations whose decisions differ in length), one line per
run (named by its agent), critic loss below. --frontier
draws the frontier explorer on the same held-out episodes as a horizontal line (run once, kept
in OUT's folder as frontier_heldout.json with the episodes it ran); --untrained the first run's
networks as initialised (its seed and config, no update), where learning starts from
(untrained_heldout.json). --table writes a markdown
table of the runs (their settings that differ from the defaults, counts and last held-out
evaluation): the ablation table.
"""

from __future__ import annotations

import argparse
import csv
import json
from collections import defaultdict
from pathlib import Path

from mjmultion.cli import HelpFormatter

X_COLUMNS = {"hours": ("train_hours", "training hours"), "decisions": ("decisions", "decisions trained on"),
             "env_steps": ("env_steps", "environment steps trained on")}


def read_scalars(run: Path, x: str = "hours") -> dict:
    """tag -> (x, value) lists, x the run's training hours, its decisions or its env steps (`X_COLUMNS`)."""
    path = run / "scalars.csv"
    if not path.is_file():
        raise SystemExit(f"mjmultion plot-training: error: {run} has no scalars.csv (not a training run directory)")
    out = defaultdict(lambda: ([], []))
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            h, v = out[row["tag"]]
            h.append(float(row[X_COLUMNS[x][0]]))
            v.append(float(row["value"]))
    return out


def frontier_heldout(n: int, cache: Path) -> dict:
    """The frontier agent on the trainer's held-out episodes (`training.eval_episodes`)."""
    if cache.is_file():
        saved = json.loads(cache.read_text())
        if saved["episodes"] == n:
            return saved
    from mjmultion.agents import make_agent
    from mjmultion.agents.training import heldout_eval

    result = heldout_eval(lambda i: make_agent("frontier", seed=i), n)
    saved = {"episodes": n, "success": result["success"], "g_spl": result["g_spl"]}
    cache.write_text(json.dumps(saved, indent=1) + "\n")
    return saved


def runs_table(runs: list[Path], data: dict) -> str:
    """Markdown: one row per run with its non-default settings, its counts and its last evaluation."""
    from mjmultion.agents.training import TrainConfig

    default = TrainConfig().to_dict()
    lines = ["| run | agent | settings (non-default) | decisions | env steps | hours | held-out episodes "
             "| success | G-SPL |", "|---|---|---|---|---|---|---|---|---|"]
    for r in runs:
        cfg = json.loads((r / "config.json").read_text())
        changed = ", ".join(f"{k}={v}" for k, v in cfg.items() if k != "agent" and default.get(k) != v) or "-"
        last = {tag: data[r][tag][1][-1] for tag in ("eval/success", "eval/g_spl", "eval/episodes") if tag in data[r]}
        rows = list(csv.DictReader(open(r / "scalars.csv", newline="")))
        end = rows[-1] if rows else {"decisions": "-", "env_steps": "-", "train_hours": "0"}
        ev = (f"{int(last['eval/episodes'])} | {100 * last['eval/success']:.0f}% | {100 * last['eval/g_spl']:.1f}%"
              if last else "- | - | -")
        lines.append(f"| {r.name} | {cfg['agent']} | {changed} | {end['decisions']} | {end['env_steps']} | "
                     f"{float(end['train_hours']):.2f} | {ev} |")
    return "\n".join(lines) + "\n"


def untrained_heldout(run: Path, cache: Path) -> dict:
    """The run's networks as initialised (its seed and config, no update) on the same held-out episodes:
    where learning starts from."""
    cfg = json.loads((run / "config.json").read_text())
    key = {k: cfg.get(k) for k in ("agent", "seed", "view_size", "arch", "hidden_dim", "eval_episodes")}
    if cache.is_file() and json.loads(cache.read_text()).get("key") == key:
        return json.loads(cache.read_text())
    from mjmultion.agents.learned import Policy
    from mjmultion.agents.sac import SAC
    from mjmultion.agents.training import TrainConfig, policy_heldout

    config = TrainConfig.from_dict(cfg)
    policy = Policy.from_sac(SAC(config.sac(), seed=config.seed), config.agent, config.view())
    saved = {"key": key, **policy_heldout(policy, config.eval_episodes, config.seed, config.max_steps)}
    cache.write_text(json.dumps(saved, indent=1) + "\n")
    return saved


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="mjmultion plot-training", description=__doc__, formatter_class=HelpFormatter)
    ap.add_argument("runs", nargs="+", help="training run directories")
    ap.add_argument("--out", required=True, help="PNG file")
    ap.add_argument("--frontier", action="store_true", help="draw the frontier explorer on the held-out episodes")
    ap.add_argument("--untrained", action="store_true",
                    help="draw the first run's networks as initialised (no update) on the same episodes")
    ap.add_argument("--table", default=None, help="also write a markdown table of the runs here")
    ap.add_argument("--x", choices=sorted(X_COLUMNS), default="hours",
                    help="the curves' x axis: training hours (default), decisions or env steps trained on")
    args = ap.parse_args(argv)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    runs = [Path(r) for r in args.runs]
    data = {r: read_scalars(r, args.x) for r in runs}
    names = {r: json.loads((r / "config.json").read_text())["agent"] for r in runs}
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    panels = [("eval/success", "held-out success"), ("eval/g_spl", "held-out G-SPL"),
              ("charts/episode_success", "training-episode success"), ("losses/critic_loss", "critic loss")]
    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 3.4))
    base = None
    if args.frontier:
        cfgs = [json.loads((r / "config.json").read_text()) for r in runs]
        base = frontier_heldout(max(c["eval_episodes"] for c in cfgs), out.parent / "frontier_heldout.json")
    start = untrained_heldout(runs[0], out.parent / "untrained_heldout.json") if args.untrained else None
    for ax, (tag, title) in zip(axes, panels):
        for r in runs:
            h, v = data[r].get(tag, ([], []))
            ax.plot(h, v, marker="o" if tag.startswith("eval/") else None, ms=3, label=f"{names[r]} ({r.name})")
        if base is not None and tag in ("eval/success", "eval/g_spl"):
            ax.axhline(base[tag.split("/")[1]], color="k", ls="--", lw=1,
                       label=f"frontier ({base['episodes']} episodes)")
        if start is not None and tag in ("eval/success", "eval/g_spl"):
            ax.axhline(start[tag.split("/")[1]], color="grey", ls=":", lw=1, label="untrained (same episodes)")
        ax.set_title(title)
        ax.set_xlabel(X_COLUMNS[args.x][1])
        ax.grid(alpha=0.3)
        if tag.startswith("eval/") or tag.startswith("charts/"):
            ax.set_ylim(-0.02, 1.02)
        if tag.startswith("losses/"):
            ax.set_yscale("log")
    axes[0].legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")
    if args.table:
        Path(args.table).write_text(runs_table(runs, data))
        print(f"wrote {args.table}")
    return 0
