"""Train the segmenter from scratch on rendered frames (`mjmultion segmenter-frames`).

    mjmultion segmenter-frames --out runs/segmenter/frames
    mjmultion segmenter-frames --purpose validation --out runs/segmenter/val
    mjmultion train-segmenter --frames runs/segmenter/frames --validation runs/segmenter/val \\
        --out runs/segmenter/train [--hours 3] [--resume]
    mjmultion ship-segmenter runs/segmenter/train

The defaults are the shipped segmenter's recipe. OUT gets checkpoint.pt (every 10 minutes; a stopped
run goes on with --resume), log.csv and, at the end, segmenter.pt and segmenter.json: the weights of
the best validation mean IoU over the six goal classes and the confidence threshold the mapper uses.
Training frames must come from training homes only (the train split, procedural seeds
100000-999999): a frames directory holding other homes is refused.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    from mjmultion.cli import HelpFormatter
    from mjmultion.mapping.seg_train import SegTrainConfig

    d = SegTrainConfig()
    ap = argparse.ArgumentParser(prog="mjmultion train-segmenter", description=__doc__, formatter_class=HelpFormatter)
    ap.add_argument("--frames", required=True, type=Path, help="training frames (segmenter-frames --purpose train)")
    ap.add_argument("--validation", required=True, type=Path,
                    help="validation frames (segmenter-frames --purpose validation)")
    ap.add_argument("--out", required=True, type=Path, help="the run directory")
    ap.add_argument("--resume", action="store_true", help="go on from the run's checkpoint")
    ap.add_argument("--hours", type=float, default=d.hours, help="training time at most")
    ap.add_argument("--epochs", type=float, default=d.epochs, help="passes over the frames (the schedule's length)")
    ap.add_argument("--batch", type=int, default=d.batch, help="frames per update")
    ap.add_argument("--lr", type=float, default=d.lr, help="AdamW's peak learning rate (cosine decay)")
    ap.add_argument("--widths", default=",".join(map(str, d.widths)), help="channels of the 1/2, 1/4, 1/8 stages")
    ap.add_argument("--validate-every", type=int, default=d.validate_every, help="updates between validations")
    ap.add_argument("--seed", type=int, default=d.seed, help="the frame order, augmentation and initial weights")
    ap.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = ap.parse_args(argv)

    from mjmultion.mapping.seg_train import SegTrainer

    try:
        widths = tuple(int(w) for w in args.widths.split(","))
        config = SegTrainConfig(widths=widths, batch=args.batch, lr=args.lr, epochs=args.epochs, hours=args.hours,
                                validate_every=args.validate_every, seed=args.seed)
        result = SegTrainer(args.out, args.frames, args.validation, config, resume=args.resume).run(
            progress=not args.no_progress)
    except (ValueError, RuntimeError) as err:
        print(f"mjmultion train-segmenter: error: {err}", file=sys.stderr)
        return 2
    print(f"{result['segmenter']}: threshold {result['threshold']}, validation goal-class mean IoU "
          f"{result['val_goal_miou']}, {result['updates']} updates in {result['hours']} h")
    return 0


if __name__ == "__main__":
    sys.exit(main())
