"""Run one episode offscreen: video (RGB | depth | labels | map), trajectory figure and metrics.

    python tools/rollout.py --agent random --scene Alderbrook --k 2 [--split test] [--episode 0]
        [--seed 0] [--out DIR] [--size 160x120] [--no-video] [--max-steps N]

--scene: a shipped scene's name, an apartment's NAME.xml (NAME.json beside it, as
tools/generate_scenes.py --out DIR writes them) or procedural:SEED (generated on first use,
kept under .cache/procedural/). Apartments that are not shipped have no episode files: their
episodes are drawn from --seed by the shipped episodes' rules (the same on every machine).

Writes DIR/rollout.mp4 (H.264: RGB | depth | labels | map, with titles, legends, the step and the
targets found and left), DIR/trajectory.png and DIR/metrics.json (default DIR:
out/rollout/AGENT_SCENE_kK_epI), replacing a previous rollout's files there (with --no-video the
old video is removed, not left beside the new metrics). The agent is seeded as tools/evaluate.py
seeds it, so a rollout replays the same episode of an evaluation with the same --seed.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def main(argv=None) -> int:
    from mjmultion.cli import HelpFormatter, choices_epilog

    ap = argparse.ArgumentParser(description=__doc__, formatter_class=HelpFormatter, epilog=choices_epilog())
    ap.add_argument("--agent", required=True, help="agent name (listed below)")
    ap.add_argument("--scene", required=True, help="shipped name (listed below), path/to/NAME.xml or procedural:SEED")
    ap.add_argument("--k", type=int, required=True, help="number of target classes (k-ON)")
    ap.add_argument("--split", default="test", help="split of a shipped scene")
    ap.add_argument("--episode", type=int, default=0,
                    help="index among the scene's k-ON episodes (drawn from --seed for scenes not shipped)")
    ap.add_argument("--seed", type=int, default=0, help="evaluation seed (agent seed, drawn episodes)")
    ap.add_argument("--out", type=Path, default=None, help="output directory (default: out/rollout/AGENT_SCENE_kK_epI)")
    ap.add_argument("--size", default="160x120", help="camera frame size WxH")
    ap.add_argument("--no-video", action="store_true", help="skip the video (faster)")
    ap.add_argument("--max-steps", type=int, default=None, help="step limit (default: the paper's)")
    ap.add_argument("--fps", type=float, default=8.0, help="video frames per second")
    ap.add_argument("--policy", type=Path, default=None,
                    help="policy file of a learned agent (default: assets/policies/AGENT.pt)")
    args = ap.parse_args(argv)

    from mjmultion.evaluation.evaluate import USER_ERRORS
    from mjmultion.evaluation.rollout import parse_size, rollout

    try:
        size = parse_size(args.size)
        if args.max_steps is not None and args.max_steps < 1:
            raise ValueError(f"--max-steps must be >= 1, not {args.max_steps}")
        factories = None
        if args.policy is not None:
            from mjmultion.evaluation.evaluate import policy_records

            factories = {}
            policy_records([args.agent], {args.agent: str(args.policy)}, factories)  # checks the file
        report = rollout(args.agent, args.scene, args.k, split=args.split, episode=args.episode, seed=args.seed,
                         out=args.out, size=size, video=not args.no_video, max_steps=args.max_steps, fps=args.fps,
                         agent_factories=factories,
                         args={k: (str(v) if isinstance(v, Path) else v) for k, v in vars(args).items()})
    except USER_ERRORS as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    except (ValueError, RuntimeError) as err:  # bad option values (--fps), a video that cannot be written
        print(f"error: {err}", file=sys.stderr)
        return 2
    r = report["result"]
    print(f"{r.agent} on {r.scene} {r.k}-ON episode {args.episode}: success {r.success}, found "
          f"{', '.join(r.found_order) or 'nothing'}, {r.timesteps} steps, {r.path_length:.2f} m, "
          f"{report['wall_s']:.1f} s")
    for path in report["removed"]:
        print(f"removed the previous rollout's {path}")
    for name, path in report["files"].items():
        print(f"{name}: {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
