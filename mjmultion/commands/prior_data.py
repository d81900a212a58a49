"""Make pairs (the navigator's map mid-episode, where each goal class lies) to train the map prior.

    mjmultion prior-data --out runs/prior/data                          (training pairs)
    mjmultion prior-data --purpose validation --out runs/prior/val      (the best epoch, held-out errors)

Per home: --episodes frontier-explorer episodes (--agents frontier,sam: the agents in turn) of at most
--max-steps, k every goal class the home holds (an episode ends when all are found; a train
home: 3, its largest episode file); a snapshot of the navigator's map every 25 steps
and --cuts PONI-style partial maps cut from each episode's final map (a geodesic disk of 2-8 m around
a random explored navigable cell). Targets: each goal class's object potential (1 - geodesic
distance / 10 m, clipped) and the area potential of the frontier cells (unexplored navigable area
behind them / 60 m2), with their loss masks (docs/prior.md). Training pairs come only from the 25
train homes and procedural apartments of the training seed range (100000-999999, drawn from --seed);
validation pairs from procedural:7300000-7300019, which nothing trains or tests on. One shard per
home (OUT/<home>.npz) is written when the home is done: a rerun with the same options resumes.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def _make(job):
    index, ref, config, out = job
    from mjmultion.prior import data

    pairs = data.home_pairs(ref, config, data.home_rng(config, index))
    data.write_shard(Path(out), ref, pairs)
    return ref, len(pairs["inputs"])


def main(argv: list[str] | None = None) -> int:
    from mjmultion.cli import HelpFormatter
    from mjmultion.prior.data import AGENT_NAMES, PriorDataConfig

    d = PriorDataConfig()
    ap = argparse.ArgumentParser(prog="mjmultion prior-data", description=__doc__, formatter_class=HelpFormatter)
    ap.add_argument("--out", required=True, type=Path, help="the pairs directory (resumed if it exists)")
    ap.add_argument("--purpose", default="train", choices=("train", "validation"), help="training or validation homes")
    ap.add_argument("--procedural", type=int, default=None,
                    help=f"procedural apartments (default: {d.procedural} for train, 20 for validation)")
    ap.add_argument("--no-shipped", action="store_true", help="leave out the 25 train homes (train)")
    ap.add_argument("--episodes", type=int, default=d.episodes, help="episodes per home")
    ap.add_argument("--max-steps", type=int, default=d.max_steps, help="steps of an episode at most")
    ap.add_argument("--cuts", type=int, default=d.cuts, help="partial maps cut from each episode's final map")
    ap.add_argument("--agents", default=",".join(d.agents),
                    help=f"the episodes' agents in turn, comma-separated ({', '.join(AGENT_NAMES)})")
    ap.add_argument("--seed", type=int, default=d.seed, help="draws the training apartments, episodes and cuts")
    ap.add_argument("--workers", type=int, default=2, help="processes making homes in parallel")
    ap.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = ap.parse_args(argv)

    from tqdm import tqdm

    from mjmultion.prior import data

    try:
        procedural = args.procedural if args.procedural is not None else (d.procedural if args.purpose == "train"
                                                                           else 20)
        config = PriorDataConfig(purpose=args.purpose, procedural=procedural,
                                 shipped=not args.no_shipped and args.purpose == "train", episodes=args.episodes,
                                 max_steps=args.max_steps, cuts=args.cuts,
                                 agents=tuple(a.strip() for a in args.agents.split(",") if a.strip()), seed=args.seed)
        if args.workers < 1:
            raise ValueError(f"--workers must be at least 1, got {args.workers}")
        refs = data.homes(config)
        data.write_config(args.out, config, refs)
    except ValueError as err:
        print(f"mjmultion prior-data: error: {err}", file=sys.stderr)
        return 2
    jobs = [(i, ref, config, str(args.out)) for i, ref in enumerate(refs)
            if not data.shard_path(args.out, ref).is_file()]
    bar = tqdm(total=len(refs), initial=len(refs) - len(jobs), unit="home", disable=args.no_progress,
               dynamic_ncols=True)
    made, pool = 0, None
    if args.workers == 1 or len(jobs) <= 1:
        results = map(_make, jobs)
    else:
        import multiprocessing

        pool = multiprocessing.get_context("spawn").Pool(min(args.workers, len(jobs)))
        results = pool.imap_unordered(_make, jobs)
    try:
        for ref, n in results:
            made += n
            bar.update(1)
            bar.set_postfix_str(f"{ref}: {n} pairs")
    finally:
        if pool is not None:
            pool.terminate()  # every job is done, or one failed: stop the others (their homes rerun on resume)
            pool.join()
    bar.close()
    print(f"{args.out}: {len(refs)} homes, {made} pairs made now ({len(refs) - len(jobs)} homes were already there)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
