"""Run one episode offscreen: video (RGB | depth | labels | map), trajectory figure and metrics.

    mjmultion rollout --agent random --scene Alderbrook --k 2 [--split test] [--episode 0]
        [--seed 0] [--out DIR] [--size 160x120] [--no-video] [--max-steps N]
        [--semantics gt|predicted [--segmenter PATH]]
    mjmultion rollout --agent-class examples/my_agent.py:MyAgent --scene Alderbrook --k 2
    mjmultion rollout --goal-source examples/my_goal_source.py:MyGoalSource --scene Alderbrook --k 2

The agent is a built-in one (--agent), an agent class of one's own (--agent-class, the Agent
protocol) or a long-term-goal source class driven by the modular navigator (--goal-source), as
mjmultion evaluate takes them; metrics.json records the class's file and sha256.

--scene: a shipped scene's name, an apartment's NAME.xml (NAME.json beside it, as
mjmultion generate-scenes --out DIR writes them) or procedural:SEED (generated on first use,
kept under .cache/procedural/). Apartments that are not shipped have no episode files: their
episodes are drawn from --seed by the shipped episodes' rules (the same on every machine).

Writes DIR/rollout.mp4 (H.264: RGB | depth | labels | map, with titles, legends, the step and the
targets found and left), DIR/trajectory.png and DIR/metrics.json (default DIR:
out/rollout/AGENT_SCENE_kK_epI), replacing a previous rollout's files there (with --no-video the
old video is removed, not left beside the new metrics). The agent is seeded as mjmultion evaluate
seeds it, so a rollout replays the same episode of an evaluation with the same --seed.

--semantics predicted: the agent maps the labels of a segmenter learned from pixels (--segmenter PATH,
default the shipped assets/policies/segmenter.pt) instead of the renderer's; the video then shows
the predicted labels, the ground truth beside them and where the two differ, and metrics.json
records the semantics and the segmenter's file and sha256.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    from mjmultion.cli import HelpFormatter, choices_epilog

    ap = argparse.ArgumentParser(prog="mjmultion rollout", description=__doc__, formatter_class=HelpFormatter,
                                 epilog=choices_epilog())
    who = ap.add_mutually_exclusive_group(required=True)
    who.add_argument("--agent", help="agent name (listed below)")
    who.add_argument("--agent-class", metavar="[NAME=]FILE.py:CLASS",
                     help="an agent class of one's own (the Agent protocol; or package.module:CLASS)")
    who.add_argument("--goal-source", metavar="[NAME=]FILE.py:CLASS",
                     help="a long-term-goal source class of one's own (the GoalSource protocol), driven by the "
                          "modular navigator")
    ap.add_argument("--scene", required=True, help="shipped name (listed below), path/to/NAME.xml or procedural:SEED")
    ap.add_argument("--k", type=int, required=True, help="number of target classes (k-ON)")
    ap.add_argument("--split", default="test", help="split of a shipped scene")
    ap.add_argument("--episode", type=int, default=0,
                    help="index among the scene's k-ON episodes (drawn from --seed for scenes not shipped)")
    ap.add_argument("--seed", type=int, default=0, help="evaluation seed (agent seed, drawn episodes)")
    ap.add_argument("--out", type=Path, default=None,
                    help="output directory (default: out/rollout/AGENT_SCENE_kK_epI)")
    ap.add_argument("--size", default="160x120", help="camera frame size WxH")
    ap.add_argument("--no-video", action="store_true", help="skip the video (faster)")
    ap.add_argument("--max-steps", type=int, default=None, help="step limit (default: the paper's)")
    ap.add_argument("--fps", type=float, default=8.0, help="video frames per second")
    ap.add_argument("--semantics", default="gt", choices=("gt", "predicted"),
                    help="the labels the agent maps: gt (the renderer's) or predicted (a segmenter's)")
    ap.add_argument("--segmenter", default=None, metavar="PATH",
                    help="with --semantics predicted: the segmenter file (default: assets/policies/segmenter.pt)")
    ap.add_argument("--policy", type=Path, default=None,
                    help="policy file of a learned agent (default: assets/policies/AGENT.pt)")
    args = ap.parse_args(argv)

    from mjmultion.evaluation.plan import USER_ERRORS
    from mjmultion.evaluation.rollout import parse_size, rollout
    from mjmultion.evaluation.store import EvaluationError

    try:
        size = parse_size(args.size)
        if args.max_steps is not None and args.max_steps < 1:
            raise ValueError(f"--max-steps must be >= 1, not {args.max_steps}")
        factories, agent = None, args.agent
        if args.agent_class or args.goal_source:
            from mjmultion.evaluation.plan import class_agents

            if args.policy is not None:
                raise EvaluationError("--policy is for a learned agent (--agent sam, psm or msemexp), not a class")
            factories = class_agents([args.agent_class] if args.agent_class else [],
                                     [args.goal_source] if args.goal_source else [])
            (agent,) = factories
        elif args.policy is not None:
            from mjmultion.evaluation.plan import policy_records

            factories = {}
            policy_records([args.agent], {args.agent: str(args.policy)}, factories)  # checks the file
        report = rollout(agent, args.scene, args.k, split=args.split, episode=args.episode, seed=args.seed,
                         out=args.out, size=size, video=not args.no_video, max_steps=args.max_steps, fps=args.fps,
                         agent_factories=factories, semantics=args.semantics, segmenter=args.segmenter,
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
