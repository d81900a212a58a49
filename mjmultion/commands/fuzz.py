"""Look for stuck robots: agents on fresh procedural apartments, every long stuck stretch listed.

    mjmultion fuzz --out out/fuzz [--agents frontier,sam] [--seeds 7000000-7000099] [--k 3]
        [--episodes-per-scene 2] [--workers 2] [--seed 0]

It runs `mjmultion evaluate` on procedural:FIRST-LAST (apartments generated from those seeds: by
default a range that no shipped scene, training run or test uses; shipped homes come from seeds
1000-1099 and 5000-5099, training draws 100000-999999 and the tests 100-109 and 2000-2299), then
lists every episode whose stuck_steps (the longest stretch of actions that kept the robot within
0.5 m of where the stretch began) exceeds 100, with the `mjmultion rollout` command that replays it,
into OUT/stuck.md and on the screen. OUT is an evaluation directory: a rerun resumes it. The exit
status is 0 when no episode was stuck, 1 when some were (or an episode failed with an error).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

FUZZ_SEEDS = "7000000-7000099"
STUCK_NAME = "stuck.md"


def stuck_rows(rows, limit: int) -> list[dict]:
    """The rows whose recorded stuck_steps exceed `limit`, the most stuck first."""
    from mjmultion.evaluation.store import row_result
    from mjmultion.evaluation.tables import stuck_steps_of

    out = []
    for row in rows:
        steps = stuck_steps_of(row_result(row))
        if steps is not None and steps > limit:
            out.append({**row, "stuck_steps": steps})
    return sorted(out, key=lambda r: (-r["stuck_steps"], r["agent"], r["scene"], int(r["episode"])))


def stuck_report(rows, limit: int, config: dict, command: str) -> str:
    """stuck.md: per agent how many episodes were stuck, then each one with the command that replays it
    (config: the evaluation's config.json, whose seed, frame size and step limit the replay takes)."""
    from mjmultion.evaluation.report import rollout_command

    stuck = stuck_rows(rows, limit)
    agents = sorted({r["agent"] for r in rows})
    lines = [f"# Stuck episodes: stretches of more than {limit} steps within 0.5 m", "", f"Made by `{command}`.", ""]
    for agent in agents:
        mine = [r for r in rows if r["agent"] == agent]
        errors = sum(bool(r["error"]) for r in mine)
        n = sum(r["agent"] == agent for r in stuck)
        lines.append(f"- {agent}: {n} of {len(mine)} episodes stuck" + (f", {errors} with an error" if errors else ""))
    lines.append("")
    if not stuck:
        lines.append("No episode was stuck.")
    else:
        lines += ["| Agent | Scene | k | Episode | Stuck steps | Steps | Success | Replay |",
                  "| --- | --- | --- | --- | --- | --- | --- | --- |"]
        for r in stuck:
            lines.append(f"| {r['agent']} | {r['scene']} | {r['k']} | {r['episode']} | {r['stuck_steps']} | "
                         f"{r['timesteps']} | {'yes' if r['success'] == '1' else 'no'} | "
                         f"`{rollout_command(r, config)}` |")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    from mjmultion.cli import HelpFormatter, choices_epilog

    ap = argparse.ArgumentParser(prog="mjmultion fuzz", description=__doc__, formatter_class=HelpFormatter,
                                 epilog=choices_epilog())
    ap.add_argument("--out", type=Path, required=True, help="output (evaluation) directory")
    ap.add_argument("--agents", default="frontier,sam", help="comma-separated agent names (listed below)")
    ap.add_argument("--seeds", default=FUZZ_SEEDS, help="FIRST-LAST (inclusive): the apartments' generator seeds")
    ap.add_argument("--k", type=int, default=3, help="number of target classes")
    ap.add_argument("--episodes-per-scene", type=int, default=2, help="episodes drawn per apartment")
    ap.add_argument("--workers", type=int, default=2, help="worker processes")
    ap.add_argument("--seed", type=int, default=0, help="evaluation seed (agent seeds, drawn episodes)")
    ap.add_argument("--size", default="160x120", help="camera frame size WxH")
    ap.add_argument("--max-steps", type=int, default=None, help="step limit (default: the paper's, per k)")
    ap.add_argument("--stuck-limit", type=int, default=None, help="list stretches longer than this (default: 100)")
    ap.add_argument("--no-progress", action="store_true", help="no progress bar")
    ap.add_argument("--no-gallery", action="store_true",
                    help="report.html without its gallery of replayed episodes (mjmultion report OUT adds it)")
    args = ap.parse_args(argv)

    from mjmultion.commands import evaluate as evaluate_command
    from mjmultion.evaluation.store import CONFIG_NAME, CSV_NAME, read_rows
    from mjmultion.task.metrics import STUCK_LONG

    first, sep, last = args.seeds.partition("-")
    if not (first.isdigit() and (not sep or last.isdigit())):
        print(f"error: --seeds must be FIRST-LAST (non-negative integers), not {args.seeds!r}", file=sys.stderr)
        return 2
    limit = STUCK_LONG if args.stuck_limit is None else args.stuck_limit
    if limit < 0:
        print(f"error: --stuck-limit must be >= 0, not {limit}", file=sys.stderr)
        return 2
    scenes = f"procedural:{first}-{last}" if sep else f"procedural:{first}"
    run = ["--agents", args.agents, "--k", str(args.k), "--scenes", scenes, "--episodes-per-scene",
           str(args.episodes_per_scene), "--workers", str(args.workers), "--seed", str(args.seed), "--size", args.size,
           "--out", str(args.out)] + (["--no-progress"] if args.no_progress else []) \
        + (["--no-gallery"] if args.no_gallery else [])
    if args.max_steps is not None:
        run += ["--max-steps", str(args.max_steps)]
    status = evaluate_command.main(run)
    if status not in (0, 1) or not (args.out / CSV_NAME).is_file():
        return status
    rows = read_rows(args.out)
    command = "mjmultion fuzz " + " ".join(a for a in (argv if argv is not None else sys.argv[1:]))
    config = json.loads((args.out / CONFIG_NAME).read_text())
    text = stuck_report(rows, limit, config, command)
    (args.out / STUCK_NAME).write_text(text)
    print(text, end="")
    print(f"{STUCK_NAME}: {args.out / STUCK_NAME}")
    bad = stuck_rows(rows, limit) or any(r["error"] for r in rows)
    return 1 if bad or status else 0
