"""Train a learned long-term-goal policy (SAM, PSM or M-SemExp) with SAC; see mjmultion/agents/training.py.

    python tools/train.py --agent sam --hours 3 --out runs/sam [--workers 2] [--seed 0] [--resume]
        [--backend local|ray [--ray-address ADDR]]

It trains on the train split's 25 apartments and on fresh procedural ones (k drawn from {2, 3}
per episode), never on the test split. The run directory holds config.json, checkpoint.pt
(replaced atomically every few minutes), policy.pt (what `make_agent(name, policy=...)` loads),
replay/ (the transitions), scalars.csv and TensorBoard event files (tensorboard --logdir runs).
A killed run continues with --resume (same config, same counts); --hours / --steps / --env-steps are the
total budget of the run, counted in training time (evaluation excluded).
--backend ray runs the --workers environments as Ray actors (pip install .[distributed]) on a local
Ray instance or, with --ray-address HOST:PORT, on the cluster started there by `ray start --head`;
the learner stays here. The backend is not part of the run's config: a run resumes with either.
Long runs belong in the background:  nohup python tools/train.py ... --resume > runs/sam.log &
"""

from __future__ import annotations

import argparse
import signal
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def main(argv=None) -> int:
    from mjmultion.agents.base import LEARNED_AGENTS
    from mjmultion.agents.decision import BONUS_PER
    from mjmultion.agents.sac import ARCH_STRIDES
    from mjmultion.agents.training import PRIORS, TrainConfig, TrainingError, train
    from mjmultion.agents.view import CENTRES, GOAL_MODES

    d = TrainConfig()
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--agent", required=True, choices=LEARNED_AGENTS, help="which reward to train with")
    budget = ap.add_mutually_exclusive_group(required=True)
    budget.add_argument("--hours", type=float, help="training time budget of the run (hours)")
    budget.add_argument("--steps", type=int, help="decision budget of the run (one long-term goal each)")
    budget.add_argument("--env-steps", type=int, help="low-level step budget of the run (to compare goal "
                                                      "parameterisations whose decisions differ in length)")
    ap.add_argument("--out", required=True, help="run directory (new, or the run to --resume)")
    ap.add_argument("--resume", action="store_true", help="continue the run in --out")
    ap.add_argument("--workers", type=int, default=d.workers, help=f"environment processes (default {d.workers}; "
                    "0: one environment in this process)")
    ap.add_argument("--backend", default="local", choices=("local", "ray"),
                    help="where the environment workers run: processes of this machine, or Ray actors (default local)")
    ap.add_argument("--ray-address", default=None, metavar="ADDR",
                    help="with --backend ray: join the Ray cluster at ADDR (HOST:PORT, ray://HOST:PORT, auto) "
                         "instead of starting a local Ray")
    ap.add_argument("--seed", type=int, default=d.seed, help=f"default {d.seed}")
    ap.add_argument("--device", default="auto", choices=("auto", "cpu", "cuda"),
                    help="the learner's device (auto: cpu here; the shipped policies were trained on cpu)")
    ap.add_argument("--goal", default=d.goal, choices=GOAL_MODES,
                    help=f"goal parameterisation (default {d.goal}; point is the paper's)")
    ap.add_argument("--reach", type=float, default=d.reach,
                    help="share of the half window (6 m) an action reaches (default 1; 0.33: +-2 m)")
    ap.add_argument("--reward-scale", type=float, default=d.reward_scale,
                    help="rewards are multiplied by this before they are stored (default 1)")
    ap.add_argument("--process-bonus", type=float, default=d.process_bonus,
                    help="weight of eq. (5)'s n/N in SAM's reward (default 1, the paper's; 0: without it, "
                         "an ablation: n/N pays every step that nears any remaining class)")
    ap.add_argument("--bonus-per", default=d.bonus_per, choices=BONUS_PER,
                    help="where SAM's n/N is paid: at each low-level step (default, the paper's) or once per "
                         "long-term goal, over the classes remaining at its start (an ablation)")
    ap.add_argument("--target-entropy", type=float, default=d.target_entropy,
                    help="SAC's entropy target (default -2, minus the action's dimension)")
    ap.add_argument("--centre", default=d.centre, choices=CENTRES,
                    help="where the view's local window is centred: on the robot (default) or on the action's "
                         "window (with --goal residual or blob, the explorer's choice)")
    ap.add_argument("--anchor-weight", type=float, default=d.anchor_weight,
                    help="pull the actor's mean toward the action 0, the explorer's choice with --goal residual "
                         "or blob (TD3+BC's form; 0.4 is its alpha 2.5; default 0: off)")
    ap.add_argument("--aux-weight", type=float, default=d.aux_weight,
                    help="weight of an auxiliary loss: the critic's features predict where each class lies "
                         "(ground truth of the train apartments, a label only; the policy never sees it; "
                         "default 0: off)")
    ap.add_argument("--bc-weight", type=float, default=d.bc_weight,
                    help="behaviour cloning of the --prior teacher, which then labels every decision, the "
                         "learner's own included (DAgger; privileged labels in training only; TD3+BC's form, "
                         "0.4 is its alpha 2.5; default 0: off)")
    ap.add_argument("--label-every", type=int, default=d.label_every,
                    help="with --bc-weight, the teacher also labels the states between decisions, every M-th "
                         "low-level step on the way to a long-term goal (more labelled states for no extra rendering; "
                         "kept in replay/labels_*.npz, half the --buffer-gb; default 0: off)")
    ap.add_argument("--bc-batch", type=int, default=d.bc_batch,
                    help="with --label-every, labelled states behind each behaviour-cloning term (default: the "
                         "batch size, 128); fewer reuse each label less often")
    ap.add_argument("--pretrain-epochs", type=int, default=d.pretrain_epochs,
                    help="with --bc-weight, when the prior phase ends: behaviour cloning alone of the convs and "
                         "the actor on every labelled state so far, this many passes, before reinforcement "
                         "learning goes on (part of the budget; default 0: off)")
    ap.add_argument("--shift-actions", action="store_true",
                    help="move the actions and labels with their randomly shifted views (they are points of the "
                         "view's window; DrQ's actions stay put, the default)")
    ap.add_argument("--log-std-max", type=float, default=d.log_std_max,
                    help="upper bound of the actor's log-std before the tanh (default 2, DrQ's: samples of "
                         "std e^2 saturate at the window's edges; 0 keeps std <= 1)")
    ap.add_argument("--arch", default=d.arch, choices=tuple(ARCH_STRIDES),
                    help=f"conv strides (default {d.arch}: 2,2,1,1; paper: 1 everywhere)")
    ap.add_argument("--view-size", type=int, default=d.view_size, help=f"cells per side (default {d.view_size})")
    ap.add_argument("--hidden", type=int, default=d.hidden_dim, help=f"MLP width (default {d.hidden_dim})")
    ap.add_argument("--utd", type=float, default=d.utd, help=f"updates per decision (default {d.utd})")
    ap.add_argument("--n-step", type=int, default=d.n_step, help=f"n-step returns (default {d.n_step})")
    ap.add_argument("--prior", default=d.prior, choices=PRIORS, help="teacher of prior data (default none)")
    ap.add_argument("--prior-decisions", type=int, default=d.prior_decisions,
                    help="decisions of prior data collected first (part of the budget)")
    ap.add_argument("--prior-utd", type=float, default=d.prior_utd,
                    help="updates per decision during the prior phase (default: --utd; 0: collect only)")
    ap.add_argument("--fresh", type=float, default=d.fresh,
                    help=f"share of episodes on new procedural apartments (default {d.fresh})")
    ap.add_argument("--buffer-gb", type=float, default=d.buffer_gb, help=f"replay memory (default {d.buffer_gb})")
    ap.add_argument("--eval-episodes", type=int, default=d.eval_episodes,
                    help=f"held-out train-split episodes per evaluation (default {d.eval_episodes})")
    ap.add_argument("--eval-minutes", type=float, default=d.eval_minutes, help=f"default {d.eval_minutes}")
    ap.add_argument("--checkpoint-minutes", type=float, default=d.checkpoint_minutes,
                    help=f"default {d.checkpoint_minutes}")
    ap.add_argument("--max-steps", type=int, default=None, help="episode step limit (default: the paper's)")
    ap.add_argument("--threads", type=int, default=d.threads,
                    help=f"torch threads of the learner (default {d.threads}: the workers need the other cores)")
    ap.add_argument("--no-progress", action="store_true")
    args = ap.parse_args(argv)
    if args.device == "cuda":
        ap.error("--device cuda: the learner runs on the cpu in this version (it is not the bottleneck here)")
    if ((args.hours is not None and not args.hours > 0) or (args.steps is not None and args.steps < 1)
            or (args.env_steps is not None and args.env_steps < 1)):
        ap.error("the budget (--hours, --steps or --env-steps) must be positive")
    def _terminate(signum, frame):  # a kill checkpoints as Ctrl-C does
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, _terminate)
    try:
        config = TrainConfig(agent=args.agent, seed=args.seed, workers=args.workers, fresh=args.fresh,
                             goal=args.goal, reach=args.reach, centre=args.centre, reward_scale=args.reward_scale,
                             process_bonus=args.process_bonus, bonus_per=args.bonus_per,
                             target_entropy=args.target_entropy, anchor_weight=args.anchor_weight,
                             aux_weight=args.aux_weight, bc_weight=args.bc_weight,
                             label_every=args.label_every, bc_batch=args.bc_batch,
                             pretrain_epochs=args.pretrain_epochs, prior_utd=args.prior_utd,
                             shift_actions=args.shift_actions,
                             log_std_max=args.log_std_max,
                             view_size=args.view_size, arch=args.arch,
                             hidden_dim=args.hidden,
                             utd=args.utd, n_step=args.n_step, prior=args.prior,
                             prior_decisions=args.prior_decisions, buffer_gb=args.buffer_gb,
                             max_steps=args.max_steps, eval_minutes=args.eval_minutes,
                             eval_episodes=args.eval_episodes, checkpoint_minutes=args.checkpoint_minutes,
                             threads=args.threads)
        config.validate()
        counts = train(args.out, config, hours=args.hours, steps=args.steps, env_steps=args.env_steps,
                       resume=args.resume,
                       progress=not args.no_progress, backend=args.backend, ray_address=args.ray_address)
    except (TrainingError, ValueError) as err:
        print(f"train.py: error: {err}", file=sys.stderr)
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
