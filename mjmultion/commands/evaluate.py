"""Evaluate agents over a split's episodes; write episodes.csv, summary.json, tables.md and report.html.

    mjmultion evaluate --agents random,frontier --k 2,3 --split test --out out/eval
        [--scenes Alderbrook,...] [--episodes-per-scene N] [--workers W] [--seed S]
        [--pair A:B] [--max-steps N] [--size 160x120] [--backend local|ray [--ray-address ADDR]]
        [--agent-class [NAME=]FILE.py:CLASS] [--goal-source [NAME=]FILE.py:CLASS] [--policy NAME=PATH]
        [--semantics gt|predicted [--segmenter PATH]]

An agent of one's own runs beside the built-in ones, on the same episodes, into the same tables
and report: --agent-class examples/my_agent.py:MyAgent (a class implementing
mjmultion.agents.base.Agent, built as MyAgent(rng)) or --goal-source
examples/my_goal_source.py:MyGoalSource (a GoalSource, built as MyGoalSource() and driven by the
modular navigator: the semantic map, that source's long-term goals, the FMM local policy). A class
may also come from an importable module (package.module:CLASS). Its rows are named by the class
(NAME=... names them otherwise); config.json records its file and sha256, and a rerun into the same
OUT with a changed file is refused, so rows of two versions never mix. Worker processes (and Ray
actors: the file must then lie at the same path on every node) import the class from its file.

--scenes takes shipped names of the split, apartments by path (NAME.xml, or a directory: each
NAME.xml with its NAME.json) and procedural:SEED or procedural:FIRST-LAST (inclusive). Scenes
that are not shipped run --episodes-per-scene episodes (default 20) drawn from --seed by the
shipped episodes' rules; config.json records their files' fingerprints.

Each finished episode is appended to OUT/episodes.csv at once; a rerun with the same OUT only
runs the episodes it lacks, and those that recorded an error or whose line is damaged (so an
interrupted evaluation loses nothing): it says how many are new, retried and kept. summary.json
and tables.md cover every episode in OUT. One evaluation at a time per OUT (it is locked); OUT
must be new, empty or an evaluation's directory. --pair A:B also runs B
pre-sequenced by the order A found the classes in (rows named B@A; the paper's Table I).

--semantics predicted: every agent (one's own included) maps the labels of a segmenter learned from
pixels (--segmenter PATH, default the shipped assets/policies/segmenter.pt) instead of the renderer's
ground-truth labels (gt, the default). The segmenter is checked before any episode runs; config.json
records its file and sha256 and every row its semantics, so an output directory holds one semantics:
a rerun into it with the other semantics or another segmenter file is refused (use another --out).
The tables of both, one block under the other: mjmultion report GT_OUT --predicted PREDICTED_OUT.

--backend ray runs the episodes on W Ray actors (pip install .[distributed]): a local Ray instance
of W CPUs, or with --ray-address HOST:PORT the cluster started there by `ray start --head`
(--ray-address auto: the one started on this machine). The rows are the same as with the local
backend; a worker that dies costs its episode a retry, a lost cluster ends the run (rows kept).

report.html (mjmultion/evaluation/report.py) shows the tables, plots and, per agent, its best,
a median and a failed episode, replayed into OUT/gallery/ (mjmultion report OUT --videos
adds their videos).
"""

from __future__ import annotations

import argparse
import signal
import sys
from pathlib import Path


def _list(text: str | None) -> list[str]:
    return [t.strip() for t in (text or "").split(",") if t.strip()]


def _lists(texts: list[str] | None) -> list[str]:
    """A repeatable, comma-separated option's items."""
    return [item for text in texts or [] for item in _list(text)]


def main(argv: list[str] | None = None) -> int:
    from mjmultion.cli import HelpFormatter, choices_epilog

    ap = argparse.ArgumentParser(prog="mjmultion evaluate", description=__doc__, formatter_class=HelpFormatter,
                                 epilog=choices_epilog())
    ap.add_argument("--agents", default="", help="comma-separated agent names (listed below)")
    ap.add_argument("--agent-class", action="append", default=None, metavar="[NAME=]FILE.py:CLASS",
                    help="an agent class of one's own (the Agent protocol; or package.module:CLASS), rows named "
                         "NAME (default: the class's name); repeatable or comma-separated")
    ap.add_argument("--goal-source", action="append", default=None, metavar="[NAME=]FILE.py:CLASS",
                    help="a long-term-goal source class of one's own (the GoalSource protocol), driven by the "
                         "modular navigator; as --agent-class")
    ap.add_argument("--k", default="2", help="comma-separated k values (those with episodes are listed below)")
    ap.add_argument("--split", default="test", help="train or test")
    ap.add_argument("--scenes", default=None,
                    help="comma-separated: shipped names, NAME.xml paths, directories, procedural:SEED, "
                         "procedural:FIRST-LAST (default: all of the split)")
    ap.add_argument("--episodes-per-scene", type=int, default=None,
                    help="first N episodes of each scene (default: all of a shipped scene's, 20 of others)")
    ap.add_argument("--workers", type=int, default=1, help="worker processes (--backend ray: Ray actors)")
    ap.add_argument("--backend", default="local", choices=("local", "ray"),
                    help="where the workers run: processes of this machine, or Ray actors")
    ap.add_argument("--ray-address", default=None, metavar="ADDR",
                    help="with --backend ray: join the Ray cluster at ADDR (HOST:PORT, ray://HOST:PORT, auto) "
                         "instead of starting a local Ray")
    ap.add_argument("--seed", type=int, default=0, help="evaluation seed (agent seeds, drawn episodes)")
    ap.add_argument("--pair", default=None, help="A:B: also run B pre-sequenced by A's found order")
    ap.add_argument("--max-steps", type=int, default=None, help="step limit (default: the paper's, per k)")
    ap.add_argument("--size", default="160x120", help="camera frame size WxH")
    ap.add_argument("--out", type=Path, required=True, help="output directory")
    ap.add_argument("--policy", action="append", default=None, metavar="NAME=PATH",
                    help="policy file of a learned agent (sam, psm, msemexp; default: assets/policies/NAME.pt); "
                         "repeatable")
    ap.add_argument("--semantics", default="gt", choices=("gt", "predicted"),
                    help="the labels every agent maps: gt (the renderer's) or predicted (a segmenter's)")
    ap.add_argument("--segmenter", default=None, metavar="PATH",
                    help="with --semantics predicted: the segmenter file (default: assets/policies/segmenter.pt)")
    ap.add_argument("--no-progress", action="store_true", help="no progress bar or report messages")
    ap.add_argument("--no-gallery", action="store_true",
                    help="report.html without its gallery of replayed episodes (mjmultion report OUT adds it)")
    args = ap.parse_args(argv)

    from mjmultion.evaluation.evaluate import USER_ERRORS, evaluate
    from mjmultion.evaluation.rollout import parse_size
    from mjmultion.evaluation.store import EvaluationError

    def _terminate(signum, frame):  # a kill ends the workers too, as Ctrl-C does
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, _terminate)
    try:
        agents, classes, sources = _list(args.agents), _lists(args.agent_class), _lists(args.goal_source)
        if not agents and not classes and not sources and not args.pair:
            raise EvaluationError("give --agents (comma-separated names), --agent-class FILE.py:CLASS, "
                                  "--goal-source FILE.py:CLASS or --pair A:B")
        try:
            ks = [int(v) for v in _list(args.k)]
        except ValueError as err:
            raise EvaluationError(f"--k must be comma-separated integers, not {args.k!r}") from err
        policies = {}
        for item in args.policy or []:
            name, sep, path = item.partition("=")
            if not sep or not name or not path:
                raise EvaluationError(f"--policy takes NAME=PATH (e.g. sam=runs/sam/policy.pt), not {item!r}")
            policies[name.strip()] = path.strip()
        summary = evaluate(args.out, agents, ks, split=args.split, scenes=_list(args.scenes) or None,
                           episodes_per_scene=args.episodes_per_scene, workers=args.workers, seed=args.seed,
                           pair=args.pair, max_steps=args.max_steps, size=parse_size(args.size),
                           progress=not args.no_progress, policies=policies, backend=args.backend,
                           ray_address=args.ray_address, agent_classes=classes, goal_sources=sources,
                           gallery=not args.no_gallery, semantics=args.semantics, segmenter=args.segmenter)
    except USER_ERRORS as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    except RuntimeError as err:  # a worker process died or the Ray cluster was lost: what finished is kept
        print(f"error: {err}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"\ninterrupted: the finished episodes are in {args.out / 'episodes.csv'}; rerun to resume",
              file=sys.stderr)
        return 130
    print(f"summary of every episode in {args.out}:")
    for agent, by_k in summary.items():
        for k, s in by_k.items():
            ts = "-" if s["timesteps"] is None else f"{s['timesteps']:.1f}"
            print(f"{agent:>20} {k}-ON: success {s['success']:.1f}%  sub-success {s['sub_success']:.1f}%  "
                  f"G-SPL {s['g_spl']:.1f}%  timesteps {ts}  ({s['episodes']} episodes)")
    for name in ("episodes.csv", "summary.json", "tables.md", "report.html"):
        print(f"{name}: {args.out / name}")
    return 0
