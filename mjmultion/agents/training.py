"""Training a learned goal source (SAM, PSM or M-SemExp) with SAC on decision-level environments.

`train(out, config, hours=..., steps=..., resume=...)` runs `config.workers` `DecisionEnv`
processes (Gymnasium's AsyncVectorEnv, one GL context each) on the train split's apartments and
on fresh procedural ones, and one learner in this process. The agent only chooses the reward:
``sam`` eq. (1-5), ``psm`` the pre-sequenced reward (only the current class encoded and rewarded),
``msemexp`` eq. (6); everything else is held equal.

Steps are decisions (one long-term goal each, one transition). Each round: the learner picks
actions (a teacher's during the prior phase, uniform ones during the seed phase, then samples of
the policy), the workers run them while the learner does its updates (`utd` per decision), and
the finished decisions go through the n-step folding (`sac.NStep`) into the replay buffer
(teacher transitions into a buffer of their own, sampled half and half with the online one as
RLPD does). ``prior_utd`` sets the updates per decision of the prior phase apart (0: the workers
collect it alone); with ``pretrain_epochs`` the learner, when the prior phase ends, first fits its
convs and actor to every labelled state so far by behaviour cloning alone (`SAC.pretrain`), within
the run's budget; ``bc_batch`` is the size of the label batch behind each behaviour-cloning term.

The run directory:

- ``config.json``: the `TrainConfig`; a resume with another config is refused;
- ``checkpoint.pt``: learner, optimisers, counters and generators, replaced atomically (temporary
  file + rename) every ``checkpoint_minutes``; ``policy.pt``: its acting part (`agents.learned`);
- ``replay/``: the transitions, appended in chunks at each checkpoint (views bit-packed); with
  ``label_every``, also ``labels_*.npz``: the states the teacher labelled (each decision's and those
  between decisions, `DecisionEnv.label_every`), kept in a `LabelBuffer` of half the memory budget
  on which the behaviour-cloning terms are computed;
- ``scalars.csv`` (wall time, training hours, decisions, env steps, tag, value) and TensorBoard
  event files with the same tags: ``losses/*``, ``charts/*`` (training episodes), ``eval/*``
  (the deterministic policy on held-out episodes of the train split's episode files).

`--resume` continues from the checkpoint with the same counts; the workers start new episodes.
An interrupt (Ctrl-C; SIGTERM through tools/train.py) writes a checkpoint before it stops the run.
``run(..., backend="ray")`` runs the workers as Ray actors (`agents.ray_envs.RayVectorEnv`, on a
local Ray instance or the cluster at ``ray_address``) and the learner here; the backend is not part
of the config, so a run may be resumed with either.
A NaN in a loss stops the run, naming the update and the last good checkpoint.
"""

from __future__ import annotations

import csv
import json
import math
import os
import time
from dataclasses import asdict, dataclass
from functools import partial
from pathlib import Path

import numpy as np
import torch

from mjmultion.agents.base import LEARNED_AGENTS
from mjmultion.agents.decision import TEACHERS
from mjmultion.agents.learned import save_policy
from mjmultion.agents.sac import SAC, LabelBuffer, NStep, ReplayBuffer, SACConfig, concat_batches
from mjmultion.agents.view import ViewConfig

CHECKPOINT, POLICY, CONFIG, SCALARS = "checkpoint.pt", "policy.pt", "config.json", "scalars.csv"
PRIORS = ("none",) + TEACHERS  # the prior data's teacher: none, or one of DecisionEnv's
BACKENDS = ("local", "ray")  # the environment workers: this machine's processes, or Ray actors


class TrainingError(RuntimeError):
    pass


@dataclass(frozen=True)
class TrainConfig:
    agent: str = "sam"
    seed: int = 0
    workers: int = 2  # DecisionEnv processes (0: one environment in this process)
    fresh: float = 0.5  # share of episodes on new procedural apartments (the rest: the 25 train scenes)
    ks: tuple = (2, 3)
    goal: str = "frontier"  # ViewConfig.goal: "point" is the paper's
    reach: float = 1.0  # ViewConfig.reach: 1 the whole window, 1/3 +-2 m (a capped residual)
    centre: str = "robot"  # ViewConfig.centre: the view's local window on the robot or on the action's window
    reward_scale: float = 1.0  # rewards are multiplied by this before they are stored
    process_bonus: float = 1.0  # TaskOptions.process_bonus: the weight of eq. (5)'s n / N (SAM's reward only)
    bonus_per: str = "step"  # DecisionEnv.bonus_per: n / N paid at each step (the paper's) or once per decision
    target_entropy: float | None = None  # SAC's temperature target (None: -|A| = -2)
    anchor_weight: float = 0.0  # SACConfig.anchor_weight: the actor pulled toward the action 0 (off)
    aux_weight: float = 0.0  # SACConfig.aux_weight: the critic's features predict where the classes are (off)
    bc_weight: float = 0.0  # SACConfig.bc_weight: behaviour cloning of the prior's teacher on every decision (off)
    label_every: int = 0  # DecisionEnv.label_every: with BC, the teacher also labels every m-th step between decisions
    bc_batch: int | None = None  # labelled states behind each BC term with label_every (None: batch_size)
    pretrain_epochs: int = 0  # with BC, when the prior phase ends: BC alone of the convs and actor, this many passes
    shift_actions: bool = False  # SACConfig.action_cell: actions and labels move with their randomly shifted views
    log_std_max: float = 2.0  # SACConfig.log_std_bounds' upper end (DrQ's 2); 0 keeps std <= 1 before the tanh
    view_size: int = 48
    arch: str = "cpu"
    hidden_dim: int = 256
    batch_size: int = 128
    utd: float = 1.0  # learner updates per decision collected
    n_step: int = 3
    discount: float = 0.99
    seed_decisions: int = 500  # uniform random actions first (without prior data)
    prior: str = "none"  # teacher of the prior data: one of PRIORS
    prior_decisions: int = 0
    prior_utd: float | None = None  # learner updates per decision during the prior phase (None: utd; 0: none)
    buffer_gb: float = 4.0
    max_steps: int | None = None  # episode step limit (None: the paper's, 600 / 1000)
    eval_minutes: float = 30.0
    eval_episodes: int = 20  # held-out episodes per evaluation (the first run used 10: too noisy to rank)
    checkpoint_minutes: float = 5.0
    threads: int = 1  # torch threads of the learner: on 2 cores beside 2 workers, 2 threads oversubscribe

    def validate(self) -> None:
        if self.agent not in LEARNED_AGENTS:
            raise ValueError(f"unknown agent {self.agent!r}; learned agents are {', '.join(LEARNED_AGENTS)}")
        if self.prior not in PRIORS:
            raise ValueError(f"unknown prior {self.prior!r}; choose one of {', '.join(PRIORS)}")
        if self.prior != "none" and self.prior_decisions < 1:
            raise ValueError("prior data needs prior_decisions >= 1")
        if self.bc_weight > 0 and self.prior == "none":
            raise ValueError("behaviour cloning (bc_weight > 0) clones the prior's teacher: give a prior")
        if self.label_every < 0 or (self.label_every and not self.bc_weight > 0):
            raise ValueError(f"label_every (steps between the teacher's labels) must be >= 0 and needs behaviour "
                             f"cloning (bc_weight > 0), got label_every={self.label_every}, bc_weight={self.bc_weight}")
        if self.bc_batch is not None and (self.bc_batch < 1 or not self.label_every):
            raise ValueError(f"bc_batch (labelled states per behaviour-cloning term) must be >= 1 and needs "
                             f"label_every (a buffer of labelled states), got bc_batch={self.bc_batch}, "
                             f"label_every={self.label_every}")
        if self.pretrain_epochs < 0 or (self.pretrain_epochs and not (self.bc_weight > 0 and self.prior_decisions)):
            raise ValueError(f"pretrain_epochs (passes of behaviour cloning over the labelled states when the prior "
                             f"phase ends) must be >= 0 and needs bc_weight > 0 and prior decisions, got "
                             f"pretrain_epochs={self.pretrain_epochs}")
        if self.prior_utd is not None and (not (self.prior_utd >= 0 and math.isfinite(self.prior_utd))
                                           or self.prior == "none"):
            raise ValueError(f"prior_utd (updates per decision of the prior phase) must be a number >= 0 and needs "
                             f"a prior, got prior_utd={self.prior_utd}, prior={self.prior!r}")
        for name in ("workers", "seed_decisions", "prior_decisions", "eval_episodes"):
            if getattr(self, name) < 0:
                raise ValueError(f"{name} must be >= 0, not {getattr(self, name)}")
        for name in ("n_step", "batch_size", "threads"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name} must be >= 1, not {getattr(self, name)}")
        if self.seed < 0:
            raise ValueError(f"seed must be >= 0, not {self.seed}")
        if not (self.reward_scale > 0 and math.isfinite(self.reward_scale)):
            raise ValueError(f"reward_scale must be a positive number, not {self.reward_scale}")
        from mjmultion.task.multion import TaskOptions

        TaskOptions(process_bonus=self.process_bonus).validate()  # the task's own check of the number
        if self.process_bonus != 1.0 and self.agent != "sam":
            raise ValueError(f"process_bonus weighs a term of SAM's reward; {self.agent} has none")
        from mjmultion.agents.decision import check_bonus_per

        check_bonus_per(self.bonus_per, self.agent)  # the agent names its reward (make_env)
        if self.target_entropy is not None and not math.isfinite(self.target_entropy):
            raise ValueError(f"target_entropy must be a finite number or None, not {self.target_entropy}")
        if not self.utd > 0:
            raise ValueError(f"utd must be > 0, not {self.utd}")
        if self.aux_weight > 0:
            from mjmultion.agents.view import check_truth_size

            check_truth_size(self.view_size)
        self.view()
        self.sac()

    def view(self) -> ViewConfig:
        return ViewConfig(size=self.view_size, goal=self.goal, reach=self.reach, centre=self.centre)

    def sac(self) -> SACConfig:
        return SACConfig(arch=self.arch, view_size=self.view_size, hidden_dim=self.hidden_dim,
                         batch_size=self.batch_size, discount=self.discount, target_entropy=self.target_entropy,
                         anchor_weight=self.anchor_weight, log_std_bounds=(-10.0, self.log_std_max),
                         aux_weight=self.aux_weight, bc_weight=self.bc_weight,
                         action_cell=self.view().cell if self.shift_actions else 0.0)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["ks"] = list(self.ks)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> TrainConfig:
        d = dict(d)
        d["ks"] = tuple(d["ks"])
        return cls(**d)


def make_env(config: TrainConfig, seed: int, teacher: str | None):
    from mjmultion.agents.decision import DecisionEnv
    from mjmultion.scene.scene import list_scenes

    return DecisionEnv(list_scenes("train"), ks=config.ks, split="train", reward=config.agent,
                       view=config.view(), seed=seed, fresh=config.fresh, max_steps=config.max_steps,
                       teacher=teacher, process_bonus=config.process_bonus, bonus_per=config.bonus_per,
                       truth=config.aux_weight > 0, label_every=config.label_every)


def heldout_eval(make_agent, n: int, max_steps: int | None = None, psm: bool = False) -> dict:
    """An agent (``make_agent(i)``, i the episode's index in its file) on the first n held-out episodes
    (`eval_episodes`)."""
    import mjmultion
    from mjmultion.evaluation.runner import run_episode

    results = []
    for scene, k, i in eval_episodes(n):
        options = {"reward": "psm"} if psm else {}
        env = mjmultion.load(scene, k=k, split="train", episode=i, max_steps=max_steps, **options)
        result, _ = run_episode(env, make_agent(i))
        env.close()
        results.append(result)
    return {"success": float(np.mean([r.success for r in results])),
            "g_spl": float(np.mean([r.g_spl for r in results])),
            "sub_success": float(np.mean([r.sub_success for r in results])), "episodes": len(results)}


def policy_heldout(policy, n: int, seed: int = 0, max_steps: int | None = None) -> dict:
    """A policy (`learned.Policy`), deterministic, on the held-out episodes (`heldout_eval`)."""
    from mjmultion.agents.learned import LearnedSource
    from mjmultion.agents.modular import ModularNavigator

    return heldout_eval(lambda i: ModularNavigator(LearnedSource(policy), rng=np.random.default_rng([seed, i])),
                        n, max_steps, psm=policy.agent == "psm")


def eval_episodes(n: int) -> list[tuple[str, int, int]]:
    """Held-out (scene, k, index) of the train split's episode files, spread over scenes and k."""
    from mjmultion.scene.scene import list_scenes

    scenes = list_scenes("train")
    return [(scenes[i % len(scenes)], 2 + i % 2, i // len(scenes)) for i in range(n)]


class Trainer:
    def __init__(self, out, config: TrainConfig, resume: bool = False):
        config.validate()
        self.out, self.config = Path(out), config
        self._check_dir(resume)
        torch.set_num_threads(config.threads)
        self.sac = SAC(config.sac(), seed=config.seed)
        shape = (config.view().channels, config.view_size, config.view_size)
        budget = int(config.buffer_gb * 2 ** 30)
        truth = config.sac().truth_shape if config.aux_weight > 0 else None
        keep = {"truth_shape": truth, "label": config.bc_weight > 0}
        self.labels = LabelBuffer(shape, budget=budget // 2) if config.label_every else None  # half the budget
        budget -= budget // 2 if self.labels is not None else 0
        self.online = ReplayBuffer(shape, budget=budget // (2 if config.prior != "none" else 1), **keep)
        self.prior = ReplayBuffer(shape, budget=budget // 2, **keep) if config.prior != "none" else None
        self.rng = np.random.default_rng([config.seed, 1])
        self.count = {"decisions": 0, "env_steps": 0, "updates": 0, "episodes": 0, "train_seconds": 0.0,
                      "chunks_online": 0, "chunks_prior": 0, "chunks_labels": 0, "starts": 0, "pretrained": 0,
                      "eval_seconds": 0.0}  # the training time of the last held-out evaluation
        self._new = {"online": [], "prior": [], "labels": []}  # transitions (labelled states) since the last checkpoint
        self.checkpointed = None
        if resume:
            self._load()
        self.writer = None

    # ---- run directory -----------------------------------------------------------------------
    def _check_dir(self, resume: bool) -> None:
        path = self.out / CONFIG
        if resume:
            if not path.is_file():
                raise TrainingError(f"nothing to resume in {self.out}: it has no {CONFIG}")
            saved = {**TrainConfig().to_dict(), **json.loads(path.read_text())}  # a field added since: its default
            if saved != self.config.to_dict():
                diff = {k: (saved.get(k), v) for k, v in self.config.to_dict().items() if saved.get(k) != v}
                raise TrainingError(f"{self.out} holds a run with another config; refusing to resume it with "
                                    f"{', '.join(f'{k}={new!r} (run: {old!r})' for k, (old, new) in diff.items())}")
            return
        if path.exists():
            raise TrainingError(f"{self.out} already holds a run; pass --resume to continue it or choose another --out")
        if self.out.exists() and not self.out.is_dir():
            raise TrainingError(f"--out {self.out} is a file, not a directory")
        self.out.mkdir(parents=True, exist_ok=True)
        (self.out / "replay").mkdir(exist_ok=True)
        path.write_text(json.dumps(self.config.to_dict(), indent=1) + "\n")

    def _load(self) -> None:
        path = self.out / CHECKPOINT
        if not path.is_file():
            return  # killed before its first checkpoint: start again from nothing
        state = torch.load(path, map_location="cpu", weights_only=False)
        self.sac.load_training_state(state["sac"])
        self.count.update(state["count"])
        if "eval_seconds" not in state["count"]:  # a checkpoint from before it was kept: count from here
            self.count["eval_seconds"] = self.count["train_seconds"]
        self.rng.bit_generator.state = state["rng"]
        for name, buf in (("online", self.online), ("prior", self.prior)):
            for i in range(self.count[f"chunks_{name}"]):
                _load_chunk(self.out / "replay" / f"{name}_{i:05d}.npz", buf)
        for i in range(self.count["chunks_labels"]):
            _load_label_chunk(self.out / "replay" / f"labels_{i:05d}.npz", self.labels)
        self.checkpointed = path

    def checkpoint(self) -> Path:
        for name in ("online", "prior", "labels"):
            if self._new[name]:
                i = self.count[f"chunks_{name}"]
                save = _save_label_chunk if name == "labels" else _save_chunk
                save(self.out / "replay" / f"{name}_{i:05d}.npz", self._new[name])
                self.count[f"chunks_{name}"] = i + 1
                self._new[name] = []
        state = {"sac": self.sac.training_state(), "count": dict(self.count), "rng": self.rng.bit_generator.state,
                 "config": self.config.to_dict()}
        path = self.out / CHECKPOINT
        tmp = path.with_name(path.name + ".tmp")
        torch.save(state, tmp)
        os.replace(tmp, path)
        save_policy(self.out / POLICY, self.sac, self.config.agent, self.config.view(),
                    meta={"decisions": self.count["decisions"], "env_steps": self.count["env_steps"],
                          "updates": self.count["updates"], "episodes": self.count["episodes"],
                          "train_hours": self.count["train_seconds"] / 3600, "config": self.config.to_dict()})
        self.checkpointed = path
        return path

    # ---- logging -----------------------------------------------------------------------------
    def log(self, tag: str, value: float) -> None:
        hours = self.count["train_seconds"] / 3600
        new = not (self.out / SCALARS).exists()
        with open(self.out / SCALARS, "a", newline="") as f:
            w = csv.writer(f)
            if new:
                w.writerow(["wall_time", "train_hours", "decisions", "env_steps", "tag", "value"])
            w.writerow([f"{time.time():.1f}", f"{hours:.4f}", self.count["decisions"], self.count["env_steps"], tag,
                        f"{value:.6g}"])
        if self.writer is not None:
            self.writer.add_scalar(tag, value, self.count["decisions"])

    # ---- the loop ----------------------------------------------------------------------------
    def _actions(self, envs, obs, n: int) -> tuple[np.ndarray, str, np.ndarray | None]:
        """(actions, the buffer they go to, the teacher's actions as labels or None): with
        behaviour cloning the teacher labels every decision, the learner's own included (DAgger)."""
        c, cfg = self.count, self.config
        teacher = None
        if cfg.prior != "none" and (cfg.bc_weight > 0 or c["decisions"] < cfg.prior_decisions):
            teacher = np.stack(envs.call("teacher_action")).astype(np.float32)
        label = teacher if cfg.bc_weight > 0 else None
        if cfg.prior != "none" and c["decisions"] < cfg.prior_decisions:
            return teacher, "prior", label
        if cfg.prior == "none" and c["decisions"] < cfg.seed_decisions:
            return self.rng.uniform(-1, 1, (n, 2)).astype(np.float32), "online", label
        return self.sac.act(obs["map"], obs["targets"], sample=True).astype(np.float32), "online", label

    def _sample(self) -> dict | None:
        b = self.config.batch_size
        if self.prior is not None and self.prior.size >= b // 2:
            if self.online.size >= b // 2:
                return concat_batches(self.online.sample(b - b // 2, self.rng), self.prior.sample(b // 2, self.rng))
            return self.prior.sample(b, self.rng)
        return self.online.sample(b, self.rng) if self.online.size >= b else None

    def _update(self, n: int, losses: dict) -> None:
        b = self.config.batch_size
        for _ in range(n):
            batch = self._sample()
            if batch is None:
                return
            bc_b = self.config.bc_batch or b
            if self.labels is not None and self.labels.size >= bc_b:  # BC on the labelled states, not the batch's
                out = self.sac.update(batch, self.labels.sample(bc_b, self.rng))
            else:
                out = self.sac.update(batch)
            self.count["updates"] += 1
            for k, v in out.items():
                if not math.isfinite(v):
                    last = self.checkpointed or "none (no checkpoint yet)"
                    raise TrainingError(f"{k} is {v} at update {self.count['updates']} (decision "
                                        f"{self.count['decisions']}); the last good checkpoint is {last}")
                losses.setdefault(k, []).append(v)

    def pretrain(self) -> float:
        """Behaviour cloning alone (`SAC.pretrain`) on every labelled state so far: the label buffer's
        with label_every, else the prior buffer's transitions'. Returns the last pass's mean error."""
        buf = self.labels if self.labels is not None else self.prior
        n = buf.size
        if n == 0:
            raise TrainingError("nothing to pretrain on: no labelled state was collected in the prior phase")
        threads = torch.get_num_threads()
        torch.set_num_threads(max(threads, self.config.workers))  # the workers wait: their cores are free
        try:
            loss = self.sac.pretrain(buf.view[:n], buf.targets[:n], buf.label[:n], self.config.pretrain_epochs)
        finally:
            torch.set_num_threads(threads)
        self.count["pretrained"] = 1
        return loss

    def evaluate(self) -> dict:
        """The deterministic policy on the held-out episodes; success and G-SPL."""
        from mjmultion.agents.learned import Policy

        policy = Policy.from_sac(self.sac, self.config.agent, self.config.view())
        return policy_heldout(policy, self.config.eval_episodes, self.config.seed, self.config.max_steps)

    def run(self, hours: float | None = None, steps: int | None = None, progress: bool = True,
            backend: str = "local", ray_address: str | None = None, env_steps: int | None = None) -> dict:
        """Train until a budget is spent: training hours, decisions (`steps`) or low-level steps
        (`env_steps`; the decision in flight ends first, so a run stops within one decision past it)."""
        from gymnasium.vector import AsyncVectorEnv, AutoresetMode, SyncVectorEnv
        from torch.utils.tensorboard import SummaryWriter
        from tqdm import tqdm

        if hours is None and steps is None and env_steps is None:
            raise ValueError("give a budget: hours, steps or env_steps")
        cfg, c = self.config, self.count
        if backend not in BACKENDS:
            raise TrainingError(f"unknown backend {backend!r}; backends are {', '.join(BACKENDS)}")
        if backend == "ray":
            if not cfg.workers:
                raise TrainingError("the ray backend runs the environments as Ray actors: give workers >= 1")
            from mjmultion.distributed import import_ray

            import_ray(TrainingError)  # before anything is written
        if ray_address is not None and backend != "ray":
            raise TrainingError("a Ray address is for the ray backend: add --backend ray (or drop --ray-address)")
        self.writer = SummaryWriter(str(self.out), purge_step=c["decisions"] or None)
        c["starts"] += 1
        teacher = cfg.prior if cfg.prior != "none" else None
        n = max(cfg.workers, 1)
        fns = [partial(make_env, cfg, int(np.random.SeedSequence([cfg.seed, c["starts"], i]).generate_state(1)[0]),
                       teacher) for i in range(n)]
        if backend == "ray":
            from mjmultion.agents.ray_envs import RayVectorEnv

            envs = RayVectorEnv(fns, address=ray_address)
        else:
            envs = (AsyncVectorEnv(fns, context="spawn", autoreset_mode=AutoresetMode.SAME_STEP) if cfg.workers
                    else SyncVectorEnv(fns, autoreset_mode=AutoresetMode.SAME_STEP))
        folds = [NStep(cfg.n_step, cfg.discount) for _ in range(n)]
        interrupted = False
        bar = tqdm(total=steps, initial=c["decisions"], unit="dec", disable=not progress, dynamic_ncols=True)
        try:
            obs, _ = envs.reset()
            start = time.monotonic()
            base_seconds = c["train_seconds"]
            last_ckpt = last_log = time.monotonic()
            losses, episodes, debt = {}, [], 0.0

            def done() -> bool:
                return ((steps is not None and c["decisions"] >= steps)
                        or (env_steps is not None and c["env_steps"] >= env_steps)
                        or (hours is not None and c["train_seconds"] >= hours * 3600))

            while not done():
                in_prior = cfg.prior != "none" and c["decisions"] < cfg.prior_decisions
                if cfg.pretrain_epochs and not in_prior and not c["pretrained"]:  # the prior phase has ended
                    t = time.monotonic()
                    self.log("losses/pretrain_loss", self.pretrain())
                    self.log("charts/pretrain_minutes", (time.monotonic() - t) / 60)
                    self.checkpoint()
                    last_ckpt = time.monotonic()
                actions, kind, labels = self._actions(envs, obs, n)
                if cfg.workers:
                    envs.step_async(actions)  # the workers run the decisions while the learner updates
                rate = cfg.prior_utd if in_prior and cfg.prior_utd is not None else cfg.utd
                debt += rate * n if self.online.size + (self.prior.size if self.prior else 0) else 0.0
                self._update(int(debt), losses)
                debt -= int(debt)
                step = envs.step_wait() if cfg.workers else envs.step(actions)
                next_obs, reward, terminated, truncated, info = step
                between = envs.call("take_labels") if self.labels is not None else [[]] * n
                for i in range(n):
                    end = bool(terminated[i] or truncated[i])
                    nv = info["final_obs"][i] if end else {"map": next_obs["map"][i], "targets": next_obs["targets"][i]}
                    src = info["final_info"] if end else info
                    c["env_steps"] += int(src["steps"][i])
                    r = float(reward[i]) * cfg.reward_scale
                    truth = obs["truth"][i] if "truth" in obs else None
                    label = labels[i] if labels is not None else None
                    if self.labels is not None:  # the decision's own state, then those the teacher labelled on the way
                        for item in [(obs["map"][i], obs["targets"][i], label), *between[i]]:
                            self.labels.add(*item)
                            self._new["labels"].append(item)
                    for t in folds[i].push(obs["map"][i], obs["targets"][i], actions[i], r, src["steps"][i],
                                           nv["map"], nv["targets"], bool(terminated[i]), bool(truncated[i]), truth,
                                           label):
                        (self.prior if kind == "prior" else self.online).add(*t)
                        self._new[kind].append(t)
                    if end:
                        c["episodes"] += 1
                        episodes.append({k: float(src[k][i]) for k in ("success", "g_spl", "found", "timesteps")})
                c["decisions"] += n
                obs = next_obs
                bar.update(n)
                now = time.monotonic()
                c["train_seconds"] = base_seconds + (now - start)
                if now - last_log > 60 or done():
                    for k, v in losses.items():
                        self.log(f"losses/{k}", float(np.mean(v)))
                    for k in ("success", "g_spl", "found", "timesteps"):
                        if episodes:
                            self.log(f"charts/episode_{k}", float(np.mean([e[k] for e in episodes])))
                    self.log("charts/decisions_per_hour", c["decisions"] / max(c["train_seconds"], 1) * 3600)
                    self.log("charts/env_steps_per_s", c["env_steps"] / max(c["train_seconds"], 1))
                    bar.set_postfix(ep=c["episodes"], upd=c["updates"],
                                    succ=f"{np.mean([e['success'] for e in episodes]):.2f}" if episodes else "-")
                    losses, episodes, last_log = {}, [], now
                # every eval_minutes of training time, counted across resumes (a run paused more
                # often than that still evaluates)
                if cfg.eval_episodes and (c["train_seconds"] - c["eval_seconds"] > cfg.eval_minutes * 60 or done()):
                    t = time.monotonic()
                    for k, v in self.evaluate().items():
                        self.log(f"eval/{k}", v)
                    start += time.monotonic() - t  # evaluation time is not training time
                    c["eval_seconds"] = c["train_seconds"]
                if now - last_ckpt > cfg.checkpoint_minutes * 60 or done():
                    self.checkpoint()
                    last_ckpt = time.monotonic()
        except KeyboardInterrupt:  # Ctrl-C, or SIGTERM through tools/train.py: keep what was learned
            interrupted = True
            if c["decisions"]:
                self.checkpoint()
            raise
        finally:
            bar.close()
            try:
                # after an interrupt the decisions in flight are not kept: end the workers rather than
                # wait for them (a plain close waited on a pending step for over a minute here)
                envs.close(terminate=interrupted)
            except Exception:  # noqa: BLE001 - workers an interrupt already ended
                pass
            self.writer.close()
        return dict(c)


def train(out, config: TrainConfig, hours: float | None = None, steps: int | None = None, resume: bool = False,
          progress: bool = True, backend: str = "local", ray_address: str | None = None,
          env_steps: int | None = None) -> dict:
    return Trainer(out, config, resume).run(hours, steps, progress, backend, ray_address, env_steps)


# ---- replay chunks: bit-packed views (their values are 0/1) ------------------------------------
def _check_binary(*views: np.ndarray) -> None:
    for v in views:
        if v.max(initial=0) > 1:
            raise TrainingError("views hold values above 1: they cannot be bit-packed")


def _write_npz(path: Path, **arrays) -> None:
    """np.savez to a temporary file, then renamed: a chunk on disk is whole or absent."""
    tmp = path.with_name(path.name + ".tmp.npz")
    np.savez(tmp, **arrays)
    os.replace(tmp, path)


def _unpack(bits: np.ndarray, shape) -> np.ndarray:
    shape = tuple(int(v) for v in shape)
    return np.unpackbits(bits, count=int(np.prod(shape))).reshape(shape)


def _save_chunk(path: Path, transitions: list) -> None:
    """Transitions (`NStep.push`'s) as one .npz, the views (and truth labels, when kept) bit-packed,
    the teacher's actions (when kept) as they are."""
    view, targets, action, reward, discount, next_view, next_targets = (np.stack(x) for x in
                                                                        list(zip(*transitions))[:7])
    _check_binary(view, next_view)
    extra = {}
    if transitions[0][7] is not None:
        truth = np.stack([t[7] for t in transitions])
        extra = {"truth_shape": np.array(truth.shape), "truth": np.packbits(truth)}
    if transitions[0][8] is not None:
        extra["label"] = np.stack([t[8] for t in transitions])
    _write_npz(path, shape=np.array(view.shape), view=np.packbits(view), next_view=np.packbits(next_view),
               targets=targets, action=action, reward=reward, discount=discount, next_targets=next_targets, **extra)


def read_chunk(path: Path) -> dict:
    """One replay chunk (`_save_chunk`) as arrays: the views unpacked to uint8 (N, C, S, S), the truth
    labels (None where the run kept none) to (N, 32, 12, 12); the teacher's actions (N, 2) or None."""
    with np.load(path) as z:
        chunk = {name: z[name] for name in ("targets", "action", "reward", "discount", "next_targets")}
        for name in ("view", "next_view"):
            chunk[name] = _unpack(z[name], z["shape"])
        chunk["truth"] = _unpack(z["truth"], z["truth_shape"]) if "truth" in z else None
        chunk["label"] = z["label"] if "label" in z else None
    return chunk


MAX_CANDIDATES = 32  # blobs kept per labelled state (the nearest), the rest of the row NaN


def _save_label_chunk(path: Path, items: list) -> None:
    """Labelled states (view, targets, the teacher's action[, the candidates' actions (K, 2)]) as one
    .npz, the views bit-packed; candidates padded with NaN to MAX_CANDIDATES rows."""
    view, targets, label = (np.stack([item[i] for item in items]) for i in range(3))
    _check_binary(view)
    extra = {}
    if len(items[0]) > 3:
        cands = np.full((len(items), MAX_CANDIDATES, 2), np.nan, np.float32)
        for i, item in enumerate(items):
            k = min(len(item[3]), MAX_CANDIDATES)
            cands[i, :k] = item[3][:k]
        extra["candidates"] = cands
    _write_npz(path, shape=np.array(view.shape), view=np.packbits(view), targets=targets, label=label, **extra)


def read_label_chunk(path: Path) -> dict:
    """One chunk of labelled states (`_save_label_chunk`): view uint8 (N, C, S, S), targets, label, and
    candidates (N, MAX_CANDIDATES, 2), NaN-padded, or None where none were kept."""
    with np.load(path) as z:
        return {"view": _unpack(z["view"], z["shape"]), "targets": z["targets"], "label": z["label"],
                "candidates": z["candidates"] if "candidates" in z else None}


def _load_label_chunk(path: Path, buf: LabelBuffer) -> None:
    if not path.is_file():
        raise TrainingError(f"the checkpoint needs label chunk {path}, which is missing")
    c = read_label_chunk(path)
    for i in range(len(c["view"])):
        buf.add(c["view"][i], c["targets"][i], c["label"][i])


def _load_chunk(path: Path, buf: ReplayBuffer) -> None:
    if not path.is_file():
        raise TrainingError(f"the checkpoint needs replay chunk {path}, which is missing")
    c = read_chunk(path)
    for i in range(len(c["view"])):
        buf.add(c["view"][i], c["targets"][i], c["action"][i], c["reward"][i], c["discount"][i], c["next_view"][i],
                c["next_targets"][i], *(None if c[k] is None else c[k][i] for k in ("truth", "label")))
