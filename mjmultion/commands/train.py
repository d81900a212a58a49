"""Train a learned long-term-goal policy (SAM, PSM or M-SemExp) with SAC (mjmultion/agents/training.py).

    mjmultion train --agent sam --out runs/sam          # the shipped SAM's recipe, its budget
    mjmultion train --recipe assets/recipes/psm.json --out runs/psm --hours 1 [--device cuda]
    mjmultion train --out runs/sam --resume              # continue a run with its own config

With no other flag a run is the shipped policy's recipe (assets/recipes/<agent>.json: point goals,
the oracle's prior data for the first 1000 decisions, SAM's bonus paid once per decision, one
worker, ...) and its budget (93,595 environment steps, about 1.4 hours on 2 CPU cores). --recipe
FILE starts from another recipe (a JSON object of training options, and optionally a "budget" of
hours, steps or env_steps); any flag given overrides it. --resume starts from the run's own
config.json instead.

It trains on the train split's 25 apartments and on fresh procedural ones (k drawn from {2, 3}
per episode), never on the test split. The run directory holds config.json, checkpoint.pt
(replaced atomically every few minutes) and checkpoint.prev.pt (the one before it), policy.pt
(what `make_agent(name, policy=...)` and `mjmultion evaluate --policy` load), replay/ (the
transitions), scalars.csv and TensorBoard event files (tensorboard --logdir runs). A killed run
continues with --resume (same config, same counts) from the newest checkpoint that loads: where
checkpoint.pt is damaged (cut short) it says so and resumes from checkpoint.prev.pt; where neither
loads it stops with one line naming both. --hours / --steps / --env-steps are the total budget of
the run, counted in training time (evaluation excluded).
One training per run directory: a run holds a lock on DIR/.lock (released however it ends, kill -9
included); a second train into the directory, with or without --resume, is refused naming the
holder (pid, host, start time, command).
--device: the learner on a GPU (cuda; auto: where torch sees one); the environments and the
held-out evaluation stay on CPU workers. A policy trained on a GPU loads anywhere.
--backend ray runs the --workers environments as Ray actors (pip install .[distributed]) on a local
Ray instance or, with --ray-address HOST:PORT, on the cluster started there by `ray start --head`;
the learner stays here. Neither the backend nor the device is part of the run's config: a run
resumes with either.
Long runs belong in the background:  nohup mjmultion train ... --resume > runs/sam.log &
"""

from __future__ import annotations

import argparse
import json
import signal
import sys
from pathlib import Path

from mjmultion.agents.training import BUDGETS
from mjmultion.cli import HelpFormatter

# flag -> TrainConfig field, for the options a flag overrides (argparse's dest is the flag's name)
FIELDS = {"seed": "seed", "workers": "workers", "fresh": "fresh", "reward_scale": "reward_scale",
          "process_bonus": "process_bonus", "bonus_per": "bonus_per", "target_entropy": "target_entropy",
          "log_std_max": "log_std_max", "arch": "arch", "view_size": "view_size", "hidden": "hidden_dim",
          "batch_size": "batch_size", "utd": "utd", "n_step": "n_step", "discount": "discount",
          "seed_decisions": "seed_decisions", "prior": "prior", "prior_decisions": "prior_decisions",
          "buffer_gb": "buffer_gb", "max_steps": "max_steps", "eval_minutes": "eval_minutes",
          "eval_episodes": "eval_episodes", "checkpoint_minutes": "checkpoint_minutes", "threads": "threads",
          "semantics": "semantics", "segmenter": "segmenter", "map_prior": "map_prior"}


def parser() -> argparse.ArgumentParser:
    from mjmultion.agents.base import LEARNED_AGENTS
    from mjmultion.agents.decision import BONUS_PER
    from mjmultion.agents.sac import ARCH_STRIDES
    from mjmultion.agents.training import BACKENDS, DEVICES, PRIORS, RECIPES_DIR, TrainConfig, read_recipe

    d, (_, budget) = TrainConfig(), read_recipe(RECIPES_DIR / "sam.json")
    shown = ", ".join(f"{k.replace('_', ' ')} {v}" for k, v in budget.items())

    def rec(name: str) -> str:  # the help's default: the shipped SAM recipe's value
        return f"(default: the recipe's, SAM's {getattr(d, FIELDS[name])})"

    ap = argparse.ArgumentParser(prog="mjmultion train", description=__doc__, formatter_class=HelpFormatter)
    ap.add_argument("--agent", choices=LEARNED_AGENTS, default=None,
                    help="which reward to train with (default: the recipe's; without a recipe sam)")
    ap.add_argument("--recipe", default=None, metavar="FILE",
                    help=f"a recipe to start from (default: the agent's shipped one, {RECIPES_DIR}/<agent>.json)")
    group = ap.add_mutually_exclusive_group()
    group.add_argument("--hours", type=float, help=f"training time budget of the run (default: the recipe's budget, "
                                                    f"SAM's {shown})")
    group.add_argument("--steps", type=int, help="decision budget of the run (one long-term goal each)")
    group.add_argument("--env-steps", type=int, help="low-level step budget of the run")
    ap.add_argument("--out", required=True, help="run directory (new, or the run to --resume)")
    ap.add_argument("--resume", action="store_true", help="continue the run in --out (its config.json is the base)")
    ap.add_argument("--device", default="auto", choices=DEVICES,
                    help="the learner's device; auto: cuda where torch sees a GPU, else cpu")
    ap.add_argument("--workers", type=int, help=f"environment processes, 0: one in this process {rec('workers')}")
    ap.add_argument("--backend", default="local", choices=BACKENDS,
                    help="where the environment workers run: processes of this machine, or Ray actors")
    ap.add_argument("--ray-address", default=None, metavar="ADDR",
                    help="with --backend ray: join the Ray cluster at ADDR (HOST:PORT, ray://HOST:PORT, auto) "
                         "instead of starting a local Ray")
    ap.add_argument("--seed", type=int, help=rec("seed"))
    ap.add_argument("--prior", choices=PRIORS, help=f"teacher of the prior data {rec('prior')}")
    ap.add_argument("--prior-decisions", type=int, help=f"decisions of prior data first {rec('prior_decisions')}")
    ap.add_argument("--seed-decisions", type=int,
                    help=f"uniform random decisions first, only with --prior none {rec('seed_decisions')}")
    ap.add_argument("--process-bonus", type=float,
                    help=f"weight of eq. (5)'s n/N in SAM's reward (0: without it) {rec('process_bonus')}")
    ap.add_argument("--bonus-per", choices=BONUS_PER,
                    help="where SAM's n/N is paid: each low-level step (the paper's) or once per long-term goal, "
                         "over the classes remaining at its start (default: the recipe's, SAM's decision; "
                         "PSM and M-SemExp have no n/N: step)")
    ap.add_argument("--reward-scale", type=float, help=f"rewards are multiplied by this {rec('reward_scale')}")
    ap.add_argument("--fresh", type=float, help=f"share of episodes on new procedural apartments {rec('fresh')}")
    ap.add_argument("--max-steps", type=int, help="episode step limit (default: the recipe's; none: the paper's)")
    ap.add_argument("--utd", type=float, help=f"updates per decision {rec('utd')}")
    ap.add_argument("--n-step", type=int, help=f"n-step returns {rec('n_step')}")
    ap.add_argument("--discount", type=float, help=f"gamma per 25 low-level steps {rec('discount')}")
    ap.add_argument("--batch-size", type=int, help=rec("batch_size"))
    ap.add_argument("--target-entropy", type=float,
                    help="SAC's entropy target (default: the recipe's; none: -2, minus the action's dimension)")
    ap.add_argument("--log-std-max", type=float,
                    help=f"upper bound of the actor's log-std before the tanh {rec('log_std_max')}")
    ap.add_argument("--arch", choices=tuple(ARCH_STRIDES), help=f"conv strides: cpu 2,2,1,1; paper 1 {rec('arch')}")
    ap.add_argument("--view-size", type=int, help=f"cells per side of the policy's view {rec('view_size')}")
    ap.add_argument("--hidden", type=int, help=f"MLP width {rec('hidden')}")
    ap.add_argument("--buffer-gb", type=float, help=f"replay memory {rec('buffer_gb')}")
    ap.add_argument("--eval-episodes", type=int, help=f"held-out train-split episodes per evaluation "
                                                      f"{rec('eval_episodes')}")
    ap.add_argument("--eval-minutes", type=float, help=f"training minutes between evaluations {rec('eval_minutes')}")
    ap.add_argument("--checkpoint-minutes", type=float, help=rec("checkpoint_minutes"))
    ap.add_argument("--threads", type=int, help=f"torch threads of the learner {rec('threads')}")
    ap.add_argument("--semantics", choices=("gt", "predicted"),
                    help=f"the map's labels: the renderer's (gt) or the segmenter's (predicted) {rec('semantics')}")
    ap.add_argument("--segmenter", default=None, metavar="FILE",
                    help="the segmenter file for --semantics predicted (default: the shipped one)")
    ap.add_argument("--map-prior", default=None, metavar="FILE",
                    help="sam_prior: the map prior file its view holds (default: the shipped prior.pt)")
    ap.add_argument("--no-progress", action="store_true", help="no progress bar")
    return ap


def config_and_budget(args) -> tuple:
    """(TrainConfig, budget dict) from the recipe (or the resumed run's config) and the flags."""
    from mjmultion.agents.training import CONFIG, RECIPES_DIR, TrainConfig, read_recipe

    run_config = Path(args.out) / CONFIG
    if args.recipe is not None:
        base, budget = read_recipe(args.recipe)
    elif args.resume and run_config.is_file():
        base = TrainConfig.from_dict(json.loads(run_config.read_text()))
        budget = read_recipe(RECIPES_DIR / f"{base.agent}.json")[1]
    else:
        base, budget = read_recipe(RECIPES_DIR / f"{args.agent or 'sam'}.json")
    d = base.to_dict()
    if args.agent is not None and args.agent != base.agent:
        d["agent"] = args.agent
        if "bonus_per" in d and args.bonus_per is None:  # the agent's own: SAM's n/N per decision, none elsewhere
            d.pop("bonus_per")
    d.update({FIELDS[k]: v for k, v in vars(args).items() if k in FIELDS and v is not None})
    given = {k: getattr(args, k) for k in BUDGETS if getattr(args, k) is not None}
    return TrainConfig.from_dict(d), given or budget


def main(argv: list[str] | None = None) -> int:
    from mjmultion.agents.training import TrainingError, train

    ap = parser()
    args = ap.parse_args(argv)
    if any(getattr(args, k) is not None and not getattr(args, k) > 0 for k in BUDGETS):
        ap.error("the budget (--hours, --steps or --env-steps) must be positive")

    def _terminate(signum, frame):  # a kill checkpoints as Ctrl-C does
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, _terminate)
    try:
        config, budget = config_and_budget(args)
        config.validate()
        counts = train(args.out, config, resume=args.resume, progress=not args.no_progress, backend=args.backend,
                       ray_address=args.ray_address, device=args.device, **budget)
    except (TrainingError, ValueError) as err:
        print(f"mjmultion train: error: {err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"\ninterrupted: checkpoint written to {Path(args.out) / 'checkpoint.pt'}; continue with --resume",
              file=sys.stderr)
        return 130
    print(f"trained {counts['decisions']} decisions, {counts['env_steps']} env steps, {counts['updates']} updates, "
          f"{counts['train_seconds'] / 3600:.2f} h; policy: {Path(args.out) / 'policy.pt'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
