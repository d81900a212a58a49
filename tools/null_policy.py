"""A policy file whose actor always answers the action (0, 0): what a goal parameterisation does alone.

    python tools/null_policy.py --out runs/null_residual [--goal residual] [--reach 1.0] [--agent sam]

With ``goal="residual"`` the action (0, 0) is the live frontier cell nearest to the robot, so this
policy is the parameterisation's own nearest-frontier explorer: the floor a learned residual starts
from, to compare with `FrontierSource` (which also drops frontier blobs under half a metre). It
writes OUT/policy.pt (the SAC networks as initialised, seed 0, with the actor's last layer zeroed:
its mean is 0 for every input) and OUT/config.json (the training config it stands for, so that
`tools/ablations.py` names and describes it); evaluate it with
``tools/evaluate.py --agents sam --policy sam=OUT/policy.pt ...``.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def main(argv=None) -> int:
    from mjmultion.agents.base import LEARNED_AGENTS
    from mjmultion.agents.view import GOAL_MODES

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("--out", required=True, type=Path, help="directory to write policy.pt and config.json into")
    ap.add_argument("--goal", default="residual", choices=GOAL_MODES)
    ap.add_argument("--reach", type=float, default=1.0)
    ap.add_argument("--agent", default="sam", choices=LEARNED_AGENTS)
    args = ap.parse_args(argv)

    import torch

    from mjmultion.agents.learned import save_policy
    from mjmultion.agents.sac import SAC
    from mjmultion.agents.training import TrainConfig

    try:
        config = TrainConfig(agent=args.agent, goal=args.goal, reach=args.reach)
        config.validate()
    except ValueError as err:
        ap.error(str(err))
    if (args.out / "config.json").exists():
        ap.error(f"{args.out} already holds a run or a policy (config.json)")
    sac = SAC(config.sac(), seed=config.seed)
    last = sac.actor.mlp[-1]
    with torch.no_grad():
        last.weight.zero_()
        last.bias.zero_()
    args.out.mkdir(parents=True, exist_ok=True)
    save_policy(args.out / "policy.pt", sac, args.agent, config.view(), meta={"null": True, "config": config.to_dict()})
    (args.out / "config.json").write_text(json.dumps(config.to_dict(), indent=1) + "\n")
    print(f"wrote {args.out / 'policy.pt'}: the action (0, 0) always ({args.goal} goals, reach {args.reach})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
