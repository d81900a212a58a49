"""Train the map prior (PONI-style potentials) on pairs of `mjmultion prior-data`: supervised, no RL.

    mjmultion prior-data --out runs/prior/data
    mjmultion prior-data --purpose validation --out runs/prior/val
    mjmultion train-prior --data runs/prior/data --validation runs/prior/val --out runs/prior/train \\
        [--hours 3] [--resume]

The defaults are the shipped prior's recipe. OUT gets checkpoint.pt (every 10 minutes; a stopped run
goes on with --resume), log.csv and, at the end, prior.pt and prior.json: the weights of the best
validation loss, with the data, updates, epochs, hours and each output's held-out loss and mean
absolute error on the validation homes. Training pairs must come from training homes only (the
train split, procedural seeds 100000-999999): a pairs directory holding other homes is refused.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    from mjmultion.cli import HelpFormatter
    from mjmultion.prior.train import PriorTrainConfig

    d = PriorTrainConfig()
    ap = argparse.ArgumentParser(prog="mjmultion train-prior", description=__doc__, formatter_class=HelpFormatter)
    ap.add_argument("--data", required=True, type=Path, help="training pairs (prior-data --purpose train)")
    ap.add_argument("--validation", required=True, type=Path, help="validation pairs (prior-data --purpose validation)")
    ap.add_argument("--out", required=True, type=Path, help="the run directory")
    ap.add_argument("--resume", action="store_true", help="go on from the run's checkpoint")
    ap.add_argument("--hours", type=float, default=d.hours, help="training time at most")
    ap.add_argument("--epochs", type=float, default=d.epochs, help="passes over the pairs (the schedule's length)")
    ap.add_argument("--batch", type=int, default=d.batch, help="pairs per update")
    ap.add_argument("--lr", type=float, default=d.lr, help="Adam's peak learning rate (cosine decay)")
    ap.add_argument("--base", type=int, default=d.base, help="the U-Net's first-stage filters (doubling per level)")
    ap.add_argument("--levels", type=int, default=d.levels, help="the U-Net's down stages")
    ap.add_argument("--validate-every", type=int, default=d.validate_every, help="updates between validations")
    ap.add_argument("--seed", type=int, default=d.seed, help="the pair order, augmentation and initial weights")
    ap.add_argument("--threads", type=int, default=d.threads,
                    help="torch threads (on a machine shared with other jobs two mostly wait for each other)")
    ap.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = ap.parse_args(argv)

    from mjmultion.prior.train import PriorTrainer

    try:
        config = PriorTrainConfig(base=args.base, levels=args.levels, batch=args.batch, lr=args.lr, epochs=args.epochs,
                                  hours=args.hours, validate_every=args.validate_every, seed=args.seed,
                                  threads=args.threads)
        result = PriorTrainer(args.out, args.data, args.validation, config, resume=args.resume).run(
            progress=not args.no_progress)
    except (ValueError, RuntimeError) as err:
        print(f"mjmultion train-prior: error: {err}", file=sys.stderr)
        return 2
    print(f"{result['prior']}: validation loss {result['val_loss']}, object potential mean absolute error "
          f"{result['val_object_mae']}, {result['updates']} updates in {result['hours']} h")
    return 0


if __name__ == "__main__":
    sys.exit(main())
