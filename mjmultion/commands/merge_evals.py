"""Copy agents' rows from evaluation directories into another; rewrite its summary, tables and report.

    mjmultion merge-evals OUT SRC:AGENT[,AGENT...] [SRC:AGENT[,AGENT...] ...] [--no-gallery]

For instance a shipped set's Tables I-IV from the evaluations its members were judged in, without
running their episodes again:

    mjmultion merge-evals docs/eval docs/eval_sam_point/2on_3on:sam docs/eval_msemexp_point/2on_3on:msemexp

The copy refuses evaluations of other settings, rows of another semantics (ground truth or
predicted, mjmultion evaluate --semantics) or of another segmenter file, a learned agent's rows from another policy file
(sha256) than the output's rows of that name ran, a paired agent (B@A) without A's rows, and an
episode the output already holds with other values; see mjmultion/evaluation/merge.py. Nothing is
written unless all of it passes.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def source(text: str) -> tuple[Path, list[str]]:
    directory, sep, agents = text.rpartition(":")
    names = [a.strip() for a in agents.split(",") if a.strip()]
    if not sep or not directory or not names:
        raise argparse.ArgumentTypeError(f"must be DIR:AGENT[,AGENT...] (an evaluation directory and agents in it), "
                                         f"not {text!r}")
    return Path(directory), names


def main(argv: list[str] | None = None) -> int:
    from mjmultion.cli import HelpFormatter

    ap = argparse.ArgumentParser(prog="mjmultion merge-evals", description=__doc__, formatter_class=HelpFormatter)
    ap.add_argument("out", type=Path, help="the evaluation directory the rows are copied into (made if need be)")
    ap.add_argument("sources", nargs="+", type=source, metavar="SRC:AGENT[,AGENT...]",
                    help="an evaluation directory and the agents whose rows to copy from it")
    ap.add_argument("--no-gallery", action="store_true", help="the report without its replayed episodes")
    args = ap.parse_args(argv)

    from mjmultion.evaluation.merge import merge
    from mjmultion.evaluation.store import EvaluationError

    try:
        counts = merge(args.out, args.sources, gallery=not args.no_gallery, quiet=False)
    except EvaluationError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    kept, errors = counts.pop("kept"), counts.pop("errors")
    added = ", ".join(f"{n} of {agent}" for agent, n in counts.items()) or "none"
    print(f"{args.out}: rows added: {added}; {kept} already there kept; {errors} error row(s) not copied")
    return 0
