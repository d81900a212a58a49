"""Training a learned goal source (SAM, PSM or M-SemExp) with SAC on decision-level environments.

`train(out, config, hours=..., steps=..., resume=..., device=...)` runs `config.workers`
`DecisionEnv` processes (Gymnasium's AsyncVectorEnv, one GL context each) on the train split's
apartments and on fresh procedural ones, and one learner in this process (on a GPU with
``device="cuda"``, or ``"auto"`` where torch sees one; the environments and the held-out
evaluation stay on the CPU). The agent only chooses the reward: ``sam`` eq. (1-5), ``psm`` the
pre-sequenced reward (only the current class encoded and rewarded), ``msemexp`` eq. (6);
everything else is held equal. `TrainConfig`'s defaults are the shipped policies' recipe
(``assets/recipes/<agent>.json``).

Steps are decisions (one long-term goal each, one transition). Each round: the learner picks
actions (the prior teacher's during the prior phase, uniform ones during the seed phase when
there is no prior, then samples of the policy), the workers run them while the learner does its
updates (`utd` per decision), and the finished decisions go through the n-step folding
(`replay.NStep`) into the replay buffer (the teacher's transitions into a buffer of their own,
sampled half and half with the online one as RLPD does).

The run directory:

- ``.lock``: one training at a time. A `Trainer` holds an OS lock (``flock``, `mjmultion.locking`,
  as an evaluation does on its output directory) on this file from its creation, before anything
  else is written, to the end of `Trainer.run` (or `Trainer.close`); the kernel releases it however
  the holder dies (SIGKILL included). A second run into the directory, with or without resume, is
  refused with the holder's pid, host, start time and command;
- ``config.json``: the `TrainConfig`; a resume with another config is refused;
- ``checkpoint.pt``: learner, optimisers, counters and generators, written every
  ``checkpoint_minutes`` to a temporary file (fsync'd) that is renamed in; the checkpoint it
  replaces (one this run wrote or resumed from) is first renamed to ``checkpoint.prev.pt``, so the
  directory always holds a good checkpoint, between the two renames too. ``policy.pt``: the acting
  part of the newest (`agents.learned`);
- ``replay/``: the transitions, appended in chunks at each checkpoint (views bit-packed, each chunk
  written whole or not at all), numbered ``online_00000.npz``, ... and ``prior_*`` alike. A chunk is
  written before the checkpoint that counts it (``chunks_online``, ``chunks_prior``) and chunks are
  never removed, so each checkpoint's counts name a prefix of the chunks on disk: a resume loads
  exactly the chunks its checkpoint counted. Resuming from the previous checkpoint leaves the chunks
  written after it (those of the damaged one) unread, and the resumed run writes its own chunks over
  them under the same numbers;
- ``scalars.csv`` (wall time, training hours, decisions, env steps, tag, value) and TensorBoard
  event files with the same tags: ``losses/*``, ``charts/*`` (training episodes), ``eval/*``
  (the deterministic policy on held-out episodes of the train split's episode files).

`--resume` continues from the newest checkpoint that loads, with its counts, and says which in
one line on stderr: ``checkpoint.pt``, or ``checkpoint.prev.pt`` where ``checkpoint.pt`` is missing
or damaged (cut short, unreadable, or its replay chunks do not load), naming why; where neither
loads it is refused with one `TrainingError` line naming both files (a run with neither starts
from nothing: it was stopped before its first checkpoint). The rows of scalars.csv logged past the
checkpoint resumed from are dropped (the TensorBoard events past it are purged: ``purge_step``),
and the workers start new episodes.
An interrupt (Ctrl-C; SIGTERM through the train command) writes a checkpoint before it stops the run.
``run(..., backend="ray")`` runs the workers as Ray actors (`agents.ray_envs.RayVectorEnv`, on a
local Ray instance or the cluster at ``ray_address``) and the learner here; neither the backend nor
the device is part of the config, so a run may be resumed with either.
A NaN in a loss stops the run, naming the update and the last good checkpoint.
"""

from __future__ import annotations

import csv
import json
import math
import os
import sys
import time
from dataclasses import asdict, dataclass, fields
from functools import partial
from pathlib import Path

import numpy as np
import torch

from mjmultion import paths
from mjmultion.agents.base import LEARNED_AGENTS, REWARD_OF
from mjmultion.agents.decision import TEACHERS
from mjmultion.agents.learned import save_policy
from mjmultion.agents.replay import NStep, ReplayBuffer, TrainingError, concat_batches, save_chunk
from mjmultion.agents.sac import SAC, SACConfig
from mjmultion.agents.view import ViewConfig
from mjmultion.locking import release_lock, take_lock

__all__ = ["TrainConfig", "Trainer", "TrainingError", "train", "resolve_device", "RECIPES_DIR"]

CHECKPOINT, POLICY, CONFIG, SCALARS = "checkpoint.pt", "policy.pt", "config.json", "scalars.csv"
PREVIOUS = "checkpoint.prev.pt"  # the checkpoint before the newest, kept while the newest is written
PRIORS = ("none",) + TEACHERS  # the prior data's teacher: none, or one of DecisionEnv's
BACKENDS = ("local", "ray")  # the environment workers: this machine's processes, or Ray actors
DEVICES = ("auto", "cpu", "cuda")  # the learner's; auto: cuda where torch sees one
RECIPES_DIR = paths.ASSETS_DIR / "recipes"  # each shipped policy's TrainConfig and budget (checkout or wheel)
ANY = object()
# options of earlier versions (config.json of their runs, the shipped policies' .json), each with the value
# this version behaves as (ANY: any value, an option that meant nothing with point goals)
RETIRED = {"goal": "point", "reach": 1.0, "centre": ANY, "anchor_weight": 0.0, "aux_weight": 0.0, "bc_weight": 0.0,
           "label_every": 0, "bc_batch": None, "pretrain_epochs": 0, "shift_actions": False, "prior_utd": None}
# options added after the shipped policies were trained, each with the value those runs had (a run's
# config.json without one reads as this, `TrainConfig.from_dict` taking the default)
ADDED = {"semantics": "gt", "segmenter": None, "map_prior": None}


@dataclass(frozen=True)
class TrainConfig:
    """One training run; the defaults are the shipped policies' recipe (assets/recipes/)."""

    agent: str = "sam"
    seed: int = 0
    workers: int = 1  # DecisionEnv processes (0: one environment in this process)
    fresh: float = 0.5  # share of episodes on new procedural apartments (the rest: the 25 train scenes)
    ks: tuple = (2, 3)
    reward_scale: float = 1.0  # rewards are multiplied by this before they are stored
    process_bonus: float = 1.0  # TaskOptions.process_bonus: the weight of eq. (5)'s n / N (SAM's reward only)
    bonus_per: str | None = None  # DecisionEnv.bonus_per; None: the recipe's, "decision" for SAM, else "step"
    target_entropy: float | None = None  # SAC's temperature target (None: -|A| = -2)
    log_std_max: float = 2.0  # SACConfig.log_std_bounds' upper end (DrQ's 2)
    view_size: int = 48
    arch: str = "cpu"
    hidden_dim: int = 256
    batch_size: int = 128
    utd: float = 1.0  # learner updates per decision collected
    n_step: int = 3
    discount: float = 0.99  # SACConfig.discount: gamma per 25 low-level steps
    seed_decisions: int = 500  # uniform random actions first (only without prior data)
    prior: str = "oracle"  # teacher of the prior data: one of PRIORS
    prior_decisions: int = 1000  # the teacher's decisions first (part of the budget)
    buffer_gb: float = 4.0
    max_steps: int | None = None  # episode step limit (None: the paper's, 600 / 1000)
    eval_minutes: float = 20.0
    eval_episodes: int = 20  # held-out episodes per evaluation
    checkpoint_minutes: float = 5.0
    threads: int = 1  # torch threads of the learner: on 2 cores beside 2 workers, 2 threads oversubscribe
    semantics: str = "gt"  # the map's labels while training and in held-out evaluations (TaskOptions.semantics)
    segmenter: str | None = None  # the segmenter file for "predicted" (None: the shipped one)
    map_prior: str | None = None  # sam_prior: the map prior file its view holds (None: the shipped prior.pt)

    def __post_init__(self):
        if self.bonus_per is None:  # frozen: the recipe's value, resolved once
            object.__setattr__(self, "bonus_per", "decision" if self.reward == "sam" else "step")

    @property
    def reward(self) -> str:
        """The reward the agent learns with (base.REWARD_OF: sam_prior learns SAM's)."""
        return REWARD_OF.get(self.agent, self.agent)

    def validate(self) -> None:
        from mjmultion.agents.decision import check_bonus_per
        from mjmultion.task.multion import TaskOptions

        if self.agent not in LEARNED_AGENTS:
            raise ValueError(f"unknown agent {self.agent!r}; learned agents are {', '.join(LEARNED_AGENTS)}")
        if self.prior not in PRIORS:
            raise ValueError(f"unknown prior {self.prior!r}; choose one of {', '.join(PRIORS)}")
        if self.prior != "none" and self.prior_decisions < 1:
            raise ValueError("prior data needs prior_decisions >= 1 (or prior='none')")
        for name, low in (("workers", 0), ("seed", 0), ("seed_decisions", 0), ("prior_decisions", 0),
                          ("eval_episodes", 0), ("n_step", 1), ("batch_size", 1), ("threads", 1)):
            if getattr(self, name) < low:
                raise ValueError(f"{name} must be >= {low}, not {getattr(self, name)}")
        for name in ("reward_scale", "utd", "buffer_gb", "eval_minutes", "checkpoint_minutes"):
            if not (getattr(self, name) > 0 and math.isfinite(getattr(self, name))):
                raise ValueError(f"{name} must be a positive number, not {getattr(self, name)}")
        TaskOptions(process_bonus=self.process_bonus).validate()  # the task's own check of the number
        if self.process_bonus != 1.0 and self.reward != "sam":
            raise ValueError(f"process_bonus weighs a term of SAM's reward; {self.agent} has none")
        check_bonus_per(self.bonus_per, self.reward)  # the agent names its reward (make_env)
        if self.map_prior is not None and self.agent != "sam_prior":
            raise ValueError(f"map_prior is the prior file of sam_prior's view; {self.agent}'s view has none")
        if self.agent == "sam_prior":
            from mjmultion.prior.net import load_prior

            load_prior(self.map_prior)  # the file, checked before any worker starts (PriorError names it)
        if self.target_entropy is not None and not math.isfinite(self.target_entropy):
            raise ValueError(f"target_entropy must be a finite number or None, not {self.target_entropy}")
        from mjmultion.mapping.segmenter import segmenter_for

        segmenter_for(self.semantics, self.segmenter)  # the file, checked before any worker starts
        self.view()
        self.sac()

    def env_options(self) -> dict:
        """The options of `mjmultion.load` that every environment of this run (and its held-out
        evaluation) gets: the semantics."""
        if self.semantics == "gt":
            return {}
        return {"semantics": self.semantics, "segmenter": self.segmenter}

    def view(self) -> ViewConfig:
        return ViewConfig(size=self.view_size, prior=self.agent == "sam_prior")

    def sac(self) -> SACConfig:
        return SACConfig(arch=self.arch, view_size=self.view_size, hidden_dim=self.hidden_dim,
                         in_channels=self.view().channels,
                         batch_size=self.batch_size, discount=self.discount, target_entropy=self.target_entropy,
                         log_std_bounds=(-10.0, self.log_std_max))

    def to_dict(self) -> dict:
        d = asdict(self)
        d["ks"] = list(self.ks)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> TrainConfig:
        """A config from its dict (a recipe, a run's config.json): missing fields take their defaults;
        options of earlier versions are dropped where their value is what this version does, and
        refused otherwise; unknown keys are refused."""
        known = {f.name for f in fields(cls)}
        out, bad = {}, []
        for key, value in d.items():
            if key in known:
                out[key] = tuple(value) if key == "ks" else value
            elif key in RETIRED and (RETIRED[key] is ANY or RETIRED[key] == value):
                continue
            else:
                bad.append(f"{key}={value!r}" + (f" (this version only does {RETIRED[key]!r})" if key in RETIRED
                                                 else " (unknown)"))
        if bad:
            raise ValueError(f"not a training option of this version: {', '.join(bad)}; "
                             f"the options are {', '.join(sorted(known))}")
        return cls(**out)

    @classmethod
    def recipe(cls, agent: str) -> TrainConfig:
        """The shipped policy's recipe (assets/recipes/<agent>.json)."""
        return read_recipe(RECIPES_DIR / f"{agent}.json")[0]


BUDGETS = ("hours", "steps", "env_steps")  # `train`'s budgets


def read_recipe(path) -> tuple[TrainConfig, dict]:
    """A recipe file: a JSON object of `TrainConfig` fields (missing ones take their defaults) and
    optionally ``"budget"``: {"hours" | "steps" | "env_steps": number}. Returns (config, budget: {} if none)."""
    path = Path(path)
    try:
        d = json.loads(path.read_text())
    except FileNotFoundError:
        raise ValueError(f"recipe {path} does not exist (the shipped ones: {RECIPES_DIR})") from None
    except json.JSONDecodeError as err:
        raise ValueError(f"recipe {path} is not valid JSON: {err}") from None
    if not isinstance(d, dict):
        raise ValueError(f"recipe {path} must hold a JSON object of training options, not {type(d).__name__}")
    budget = d.pop("budget", {})
    if (not isinstance(budget, dict) or len(budget) > 1 or any(k not in BUDGETS for k in budget)
            or not all(isinstance(v, (int, float)) and v > 0 for v in budget.values())):
        raise ValueError(f"recipe {path}: budget must be one of {', '.join(BUDGETS)} with a positive number, "
                         f"not {budget!r}")
    try:
        return TrainConfig.from_dict(d), budget
    except (TypeError, ValueError) as err:
        raise ValueError(f"recipe {path}: {err}") from None


def resolve_device(device: str) -> torch.device:
    """The learner's device: "cpu", "cuda" (refused where torch sees no GPU) or "auto" (cuda where it does)."""
    if device not in DEVICES:
        raise TrainingError(f"unknown device {device!r}; choose one of {', '.join(DEVICES)}")
    if device == "auto":
        device = "cuda" if torch.cuda.is_available() else "cpu"
    if device == "cuda" and not torch.cuda.is_available():
        raise TrainingError("--device cuda: torch sees no CUDA GPU here (a CPU-only torch, or no driver); "
                            "use --device cpu or auto")
    return torch.device(device)


def make_env(config: TrainConfig, seed: int, teacher: str | None):
    from mjmultion.agents.decision import DecisionEnv
    from mjmultion.scene.scene import list_scenes

    return DecisionEnv(list_scenes("train"), ks=config.ks, split="train", reward=config.reward,
                       view=config.view(), seed=seed, fresh=config.fresh, max_steps=config.max_steps,
                       teacher=teacher, process_bonus=config.process_bonus, bonus_per=config.bonus_per,
                       env_options=config.env_options(), map_prior=config.map_prior)


def heldout_eval(make_agent, n: int, max_steps: int | None = None, psm: bool = False,
                 env_options: dict | None = None) -> dict:
    """An agent (``make_agent(i)``, i the episode's index in its file) on the first n held-out episodes
    (`eval_episodes`); env_options: more options of `mjmultion.load` (the semantics)."""
    import mjmultion
    from mjmultion.runner import run_episode

    results = []
    for scene, k, i in eval_episodes(n):
        options = {"reward": "psm"} if psm else {}
        options.update(env_options or {})
        env = mjmultion.load(scene, k=k, split="train", episode=i, max_steps=max_steps, **options)
        result, _ = run_episode(env, make_agent(i))
        env.close()
        results.append(result)
    return {"success": float(np.mean([r.success for r in results])),
            "g_spl": float(np.mean([r.g_spl for r in results])),
            "sub_success": float(np.mean([r.sub_success for r in results])), "episodes": len(results)}


def policy_heldout(policy, n: int, seed: int = 0, max_steps: int | None = None,
                   env_options: dict | None = None) -> dict:
    """A policy (`learned.Policy`), deterministic, on the held-out episodes (`heldout_eval`)."""
    from mjmultion.agents.learned import LearnedSource
    from mjmultion.agents.modular import ModularNavigator

    return heldout_eval(lambda i: ModularNavigator(LearnedSource(policy), rng=np.random.default_rng([seed, i])),
                        n, max_steps, psm=policy.agent == "psm", env_options=env_options)


def eval_episodes(n: int) -> list[tuple[str, int, int]]:
    """Held-out (scene, k, index) of the train split's episode files, spread over scenes and k."""
    from mjmultion.scene.scene import list_scenes

    scenes = list_scenes("train")
    return [(scenes[i % len(scenes)], 2 + i % 2, i // len(scenes)) for i in range(n)]


class Trainer:
    """One run directory's learner. It holds the directory's lock (``.lock``) from its creation to
    the end of `run` or `close` (a later `run` takes it again)."""

    def __init__(self, out, config: TrainConfig, resume: bool = False, device: str = "auto"):
        config.validate()
        self.out, self.config = Path(out), config
        self.device = resolve_device(device)
        self._lock = None
        self.writer = None
        self._check_dir(resume)  # takes the lock before it writes anything
        try:
            torch.set_num_threads(config.threads)
            self.sac = SAC(config.sac(), seed=config.seed, device=self.device)
            shape = (config.view().channels, config.view_size, config.view_size)
            budget = int(config.buffer_gb * 2 ** 30)
            self.online = ReplayBuffer(shape, budget=budget // (2 if config.prior != "none" else 1))
            self.prior = ReplayBuffer(shape, budget=budget // 2) if config.prior != "none" else None
            self.rng = np.random.default_rng([config.seed, 1])
            self.count = {"decisions": 0, "env_steps": 0, "updates": 0, "episodes": 0, "train_seconds": 0.0,
                          "chunks_online": 0, "chunks_prior": 0, "starts": 0,
                          "eval_seconds": 0.0}  # the training time of the last held-out evaluation
            self._new = {"online": [], "prior": []}  # transitions since the last checkpoint
            self.checkpointed = None  # the last good checkpoint (written or resumed from)
            self._prior_net = None  # sam_prior's map prior, loaded for the held-out evaluations
            self.resumed_from = None  # the checkpoint file a resume loaded
            self._rotate = False  # checkpoint.pt is a good one (this trainer's or resumed from): keep it as prev
            if resume:
                self._load()
        except BaseException:
            self.close()
            raise

    # ---- run directory -----------------------------------------------------------------------
    def _take_lock(self) -> None:
        if self._lock is None:
            self._lock = take_lock(
                self.out, busy=lambda holder: TrainingError(f"{self.out} is in use by another training run "
                                                            f"({holder}); wait for it to finish or use another --out"),
                unwritable=lambda err: TrainingError(f"cannot write into the run directory {self.out}: {err}"))

    def close(self) -> None:
        """Release the run directory's lock (`run` does at its end)."""
        release_lock(self._lock)
        self._lock = None

    def __del__(self):
        if getattr(self, "_lock", None) is not None:
            try:
                self.close()
            except Exception:  # noqa: BLE001 - at interpreter exit: the kernel releases it anyway
                pass

    def _check_dir(self, resume: bool) -> None:
        path = self.out / CONFIG
        # the refusals that need no lock first: they write nothing, not even the lock file
        if resume and not path.is_file():
            raise TrainingError(f"nothing to resume in {self.out}: it has no {CONFIG}")
        if self.out.exists() and not self.out.is_dir():
            raise TrainingError(f"--out {self.out} is a file, not a directory")
        self._take_lock()
        try:
            self._check_config(resume)
        except BaseException:
            self.close()
            raise

    def _check_config(self, resume: bool) -> None:
        path = self.out / CONFIG
        if resume:
            try:
                saved = TrainConfig.from_dict(json.loads(path.read_text())).to_dict()  # a field added since: default
            except ValueError as err:
                raise TrainingError(f"{self.out} holds a run of an earlier version that this one cannot resume: "
                                    f"{err}") from None
            if saved != self.config.to_dict():
                diff = {k: (saved.get(k), v) for k, v in self.config.to_dict().items() if saved.get(k) != v}
                raise TrainingError(f"{self.out} holds a run with another config; refusing to resume it with "
                                    f"{', '.join(f'{k}={new!r} (run: {old!r})' for k, (old, new) in diff.items())}")
            return
        if path.exists():
            raise TrainingError(f"{self.out} already holds a run; pass --resume to continue it or choose another --out")
        (self.out / "replay").mkdir(exist_ok=True)
        path.write_text(json.dumps(self.config.to_dict(), indent=1) + "\n")

    def _load(self) -> None:
        """Resume from the newest checkpoint that loads (checkpoint.pt, else checkpoint.prev.pt) and say
        which; refused, naming both files, where neither loads. Neither there: start from nothing."""
        newest, previous = self.out / CHECKPOINT, self.out / PREVIOUS
        if not newest.exists() and not previous.exists():
            return  # killed before its first checkpoint: start again from nothing
        problems = []
        for path in (newest, previous):
            if not path.exists():
                problems.append(f"{path.name} is missing")
                continue
            try:
                self._restore(path)
            except Exception as err:  # any failure to read it: torch's, pickle's, numpy's, a missing chunk
                self._empty_buffers()
                problems.append(f"{path.name} {_damage(err)}")
                continue
            self.resumed_from = self.checkpointed = path
            self._rotate = path == newest  # a damaged checkpoint.pt is replaced, never kept as the previous
            line = (f"resuming from {path.name} ({self.count['decisions']} decisions, {self.count['updates']} "
                    f"updates)")
            print(line + (f": {'; '.join(problems)}" if problems else ""), file=sys.stderr)
            self._trim_scalars()
            return
        raise TrainingError(f"cannot resume {self.out}: no checkpoint loads: {'; '.join(problems)}; start a new "
                            "run in another --out")

    def _restore(self, path: Path) -> None:
        """The learner, counts, generator and replay of one checkpoint file (raises where any part fails)."""
        state = torch.load(path, map_location="cpu", weights_only=False)  # then onto this run's device
        if not isinstance(state, dict) or not {"sac", "count", "rng"} <= set(state):
            raise ValueError("not a checkpoint of this trainer")
        count = {**self.count, **state["count"]}
        for name, buf in (("online", self.online), ("prior", self.prior)):
            if count[f"chunks_{name}"] and buf is None:
                raise ValueError(f"it counts {name} replay chunks that this config has no buffer for")
            for i in range(count[f"chunks_{name}"]):  # the chunks this checkpoint knew, no later ones
                chunk = self.out / "replay" / f"{name}_{i:05d}.npz"
                try:
                    buf.load_chunk(chunk)
                except TrainingError:
                    raise
                except Exception as err:  # a chunk cut short: numpy's or zipfile's error
                    raise TrainingError(f"its replay chunk replay/{chunk.name} is damaged ({_why(err)})") from err
        self.sac.load_training_state(state["sac"])
        self.rng.bit_generator.state = state["rng"]
        self.count = count

    def _empty_buffers(self) -> None:
        for buf in (self.online, self.prior):
            if buf is not None:
                buf.size = buf.pos = 0

    def _trim_scalars(self) -> None:
        """Drop the scalars.csv rows logged after the checkpoint resumed from (decisions past its count):
        the resumed run logs those decisions again."""
        path = self.out / SCALARS
        if not path.is_file():
            return
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
        keep = rows[:1] + [r for r in rows[1:] if len(r) > 2 and r[2].isdigit()
                           and int(r[2]) <= self.count["decisions"]]
        if len(keep) < len(rows):
            tmp = path.with_name(path.name + ".tmp")
            with open(tmp, "w", newline="") as f:
                csv.writer(f).writerows(keep)
            os.replace(tmp, path)

    def checkpoint(self) -> Path:
        for name in ("online", "prior"):
            if self._new[name]:
                i = self.count[f"chunks_{name}"]
                save_chunk(self.out / "replay" / f"{name}_{i:05d}.npz", self._new[name])
                self.count[f"chunks_{name}"] = i + 1
                self._new[name] = []
        state = {"sac": self.sac.training_state(), "count": dict(self.count), "rng": self.rng.bit_generator.state,
                 "config": self.config.to_dict()}
        path = self.out / CHECKPOINT
        tmp = path.with_name(path.name + ".tmp")
        with open(tmp, "wb") as f:
            torch.save(state, f)
            f.flush()
            os.fsync(f.fileno())  # whole on disk before it is renamed in
        if self._rotate and path.exists():
            os.replace(path, self.out / PREVIOUS)  # the last good one stays until the new one is in
        os.replace(tmp, path)
        self._rotate = True
        save_policy(self.out / POLICY, self.sac, self.config.agent, self.config.view(), prior=self.config.map_prior,
                    meta={"decisions": self.count["decisions"], "env_steps": self.count["env_steps"],
                          "updates": self.count["updates"], "episodes": self.count["episodes"],
                          "train_hours": self.count["train_seconds"] / 3600, "config": self.config.to_dict(),
                          "device": self.device.type, "semantics": self.config.semantics,
                          "segmenter_sha": _segmenter_sha(self.config)})
        self.checkpointed = path
        return path

    def _map_prior(self):
        """sam_prior's map prior (loaded once, for the held-out evaluations), else None."""
        if not self.config.view().prior:
            return None
        if self._prior_net is None:
            from mjmultion.prior.net import load_prior

            self._prior_net = load_prior(self.config.map_prior)
        return self._prior_net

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
    def _actions(self, envs, obs, n: int) -> tuple[np.ndarray, str]:
        """(actions, the buffer their transitions go to): the teacher's in the prior phase, uniform
        ones in the seed phase (without prior data), else samples of the policy."""
        c, cfg = self.count, self.config
        if cfg.prior != "none" and c["decisions"] < cfg.prior_decisions:
            return np.stack(envs.call("teacher_action")).astype(np.float32), "prior"
        if cfg.prior == "none" and c["decisions"] < cfg.seed_decisions:
            return self.rng.uniform(-1, 1, (n, 2)).astype(np.float32), "online"
        return self.sac.act(obs["map"], obs["targets"], sample=True).astype(np.float32), "online"

    def _sample(self) -> dict | None:
        b = self.config.batch_size
        if self.prior is not None and self.prior.size >= b // 2:
            if self.online.size >= b // 2:
                return concat_batches(self.online.sample(b - b // 2, self.rng), self.prior.sample(b // 2, self.rng))
            return self.prior.sample(b, self.rng)
        return self.online.sample(b, self.rng) if self.online.size >= b else None

    def _update(self, n: int, losses: dict) -> None:
        for _ in range(n):
            batch = self._sample()
            if batch is None:
                return
            out = self.sac.update(batch)
            self.count["updates"] += 1
            for k, v in out.items():
                if not math.isfinite(v):
                    last = self.checkpointed or "none (no checkpoint yet)"
                    raise TrainingError(f"{k} is {v} at update {self.count['updates']} (decision "
                                        f"{self.count['decisions']}); the last good checkpoint is {last}")
                losses.setdefault(k, []).append(v)

    def evaluate(self) -> dict:
        """The deterministic policy on the held-out episodes; success and G-SPL."""
        from mjmultion.agents.learned import Policy

        policy = Policy.from_sac(self.sac, self.config.agent, self.config.view(), self._map_prior())
        return policy_heldout(policy, self.config.eval_episodes, self.config.seed, self.config.max_steps,
                              self.config.env_options())

    def _envs(self, backend: str, ray_address: str | None):
        from gymnasium.vector import AsyncVectorEnv, AutoresetMode, SyncVectorEnv

        cfg, c = self.config, self.count
        teacher = cfg.prior if cfg.prior != "none" else None
        fns = [partial(make_env, cfg, int(np.random.SeedSequence([cfg.seed, c["starts"], i]).generate_state(1)[0]),
                       teacher) for i in range(max(cfg.workers, 1))]
        if backend == "ray":
            from mjmultion.agents.ray_envs import RayVectorEnv

            return RayVectorEnv(fns, address=ray_address)
        return (AsyncVectorEnv(fns, context="spawn", autoreset_mode=AutoresetMode.SAME_STEP) if cfg.workers
                else SyncVectorEnv(fns, autoreset_mode=AutoresetMode.SAME_STEP))

    def run(self, hours: float | None = None, steps: int | None = None, progress: bool = True,
            backend: str = "local", ray_address: str | None = None, env_steps: int | None = None) -> dict:
        """Train until a budget is spent: training hours, decisions (`steps`) or low-level steps
        (`env_steps`; the decision in flight ends first, so a run stops within one decision past it).
        The run directory's lock is released at the end, however the run ends."""
        self._take_lock()
        try:
            return self._run(hours, steps, progress, backend, ray_address, env_steps)
        finally:
            self.close()

    def _run(self, hours, steps, progress, backend, ray_address, env_steps) -> dict:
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
        n = max(cfg.workers, 1)
        envs = self._envs(backend, ray_address)
        folds = [NStep(cfg.n_step, self.sac.cfg.discount) for _ in range(n)]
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
                actions, kind = self._actions(envs, obs, n)
                if cfg.workers:
                    envs.step_async(actions)  # the workers run the decisions while the learner updates
                debt += cfg.utd * n if self.online.size + (self.prior.size if self.prior else 0) else 0.0
                self._update(int(debt), losses)
                debt -= int(debt)
                step = envs.step_wait() if cfg.workers else envs.step(actions)
                next_obs, reward, terminated, truncated, info = step
                for i in range(n):
                    end = bool(terminated[i] or truncated[i])
                    nv = info["final_obs"][i] if end else {"map": next_obs["map"][i], "targets": next_obs["targets"][i]}
                    src = info["final_info"] if end else info
                    c["env_steps"] += int(src["steps"][i])
                    for t in folds[i].push(obs["map"][i], obs["targets"][i], actions[i],
                                           float(reward[i]) * cfg.reward_scale, src["steps"][i], nv["map"],
                                           nv["targets"], bool(terminated[i]), bool(truncated[i])):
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
        except KeyboardInterrupt:  # Ctrl-C, or SIGTERM through the train command: keep what was learned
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


def _segmenter_sha(config: TrainConfig) -> str | None:
    """The sha256 (16 hex digits) of the segmenter a predicted-semantics run maps with; None for gt."""
    from mjmultion.mapping.segmenter import segmenter_for

    seg = segmenter_for(config.semantics, config.segmenter)
    return None if seg is None else seg.sha


def _why(err: Exception) -> str:
    """An exception in one short line: its type and message."""
    text = " ".join(str(err).split()) or "no message"
    return f"{type(err).__name__}: {text if len(text) <= 160 else text[:157] + '...'}"


def _damage(err: Exception) -> str:
    """Why a checkpoint does not load: the file itself (cut short, not a checkpoint) or its replay chunks."""
    if isinstance(err, TrainingError):  # its replay chunks: missing, damaged, of an older version
        return f"cannot be resumed ({' '.join(str(err).split())})"
    return f"is damaged ({_why(err)})"


def train(out, config: TrainConfig, hours: float | None = None, steps: int | None = None, resume: bool = False,
          progress: bool = True, backend: str = "local", ray_address: str | None = None,
          env_steps: int | None = None, device: str = "auto") -> dict:
    return Trainer(out, config, resume, device).run(hours, steps, progress, backend, ray_address, env_steps)
