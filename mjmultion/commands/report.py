"""Write (or rewrite) an evaluation directory's report.html: tables, plots and a gallery of episodes.

    mjmultion report DIR [--videos] [--no-gallery] [--predicted PRED_DIR]

mjmultion evaluate writes the report at the end of every run; this remakes it without running
anything, e.g. with videos of the gallery's episodes (--videos: each is replayed once more with
its video, under DIR/gallery/). See mjmultion/evaluation/report.py for what the page shows.

--predicted PRED_DIR: DIR's tables.md is rewritten, and the page made, with a "Predicted semantics"
block under Tables II, III and IV (and the paired tables): the same tables of PRED_DIR's rows, an
evaluation of the same episodes with predicted semantics (mjmultion evaluate --semantics predicted
with the same --split, --seed, --max-steps and --size; anything else is refused). The page then also
shows the segmenter's IoU table and confusion matrix where the segmenter's .json records them.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    from mjmultion.cli import HelpFormatter

    ap = argparse.ArgumentParser(prog="mjmultion report", description=__doc__, formatter_class=HelpFormatter)
    ap.add_argument("dir", type=Path, help="an evaluation's output directory (mjmultion evaluate --out)")
    ap.add_argument("--videos", action="store_true", help="also make a video of each gallery episode")
    ap.add_argument("--no-gallery", action="store_true", help="tables and plots only (replays nothing)")
    ap.add_argument("--predicted", type=Path, default=None, metavar="PRED_DIR",
                    help="an evaluation of the same episodes with predicted semantics: its tables go under DIR's")
    args = ap.parse_args(argv)

    from mjmultion.evaluation.report import write_report
    from mjmultion.evaluation.store import CONFIG_NAME, EvaluationError

    if not (args.dir / CONFIG_NAME).is_file():
        print(f"error: {args.dir} is not an evaluation's directory (no {CONFIG_NAME}); give mjmultion evaluate's --out",
              file=sys.stderr)
        return 2
    try:
        page = write_report(args.dir, gallery=not args.no_gallery, videos=args.videos, predicted=args.predicted)
    except EvaluationError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    if args.predicted is not None:
        print(f"tables: {args.dir / 'tables.md'} (with the predicted semantics of {args.predicted})")
    print(f"report: {page}")
    return 0
