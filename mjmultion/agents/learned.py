"""Learned goal sources: a trained actor (`agents.sac`) picking long-term goals, and its policy files.

A policy file (``assets/policies/<agent>.pt``, written by `save_policy`) holds the convs and
the actor of one SAC learner (on the CPU, wherever it was trained) with everything needed to act
as it was trained: which agent it is (sam, psm, msemexp), the networks' `SACConfig`, the
`ViewConfig` (view size) and the map layout it saw, and metadata (counts, the training config).
`load_policy` refuses a file that is missing, damaged, of another agent or of another map layout,
naming the file and what was expected.

Files written by earlier versions carry keys this version no longer knows (`RETIRED`): training
options that acting never read are dropped, silently where their value is what this code does
(every shipped policy's), with one warning naming them otherwise; a file whose retired key would
change how it acts (another goal parameterisation) is refused.
"""

from __future__ import annotations

import copy
import dataclasses
import os
import warnings
from pathlib import Path

import numpy as np
import torch

from mjmultion import paths
from mjmultion.agents.base import EpisodeInfo, GoalRequest, GroundTruth, SourceBase
from mjmultion.agents.sac import SAC, Actor, Convs, SACConfig, act
from mjmultion.agents.view import GoalDecoder, ViewConfig
from mjmultion.mapping.semantic_map import NUM_CHANNELS, MapConfig

POLICY_FORMAT = "mjmultion-policy"
POLICY_VERSION = 1
POLICY_DIR = paths.POLICIES_DIR  # assets/policies of the repository or of the installed package
PREVIOUS_DIR = POLICY_DIR / "previous"  # the .json of each policy shipped before (tools/ship_policy.py)


def policy_sha(path: Path) -> str:
    """The first 16 hex digits of a policy file's sha256: what an evaluation's config.json records of
    the file its rows ran, and what names a replaced shipped policy in PREVIOUS_DIR."""
    return paths.file_sha(path)


class PolicyError(ValueError):
    """A policy file that cannot be used as asked."""


# keys of earlier policy files that this version no longer reads, each with the value this code
# behaves as: ``None``, any value (a key that only meant something beside another retired option)
RETIRED = {
    "sac": {"anchor_weight": 0.0, "aux_weight": 0.0, "bc_weight": 0.0, "action_cell": 0.0, "truth_shape": None},
    "view": {"goal": "point", "reach": 1.0, "centre": None},  # with point goals any centre is the robot
}
ACTING = {"view": ("goal", "reach")}  # retired keys that change how a policy acts: another value is refused


def _known(section: str, d: dict, cls, path: Path) -> tuple[dict, list[str]]:
    """The keys of a policy file's section that ``cls`` knows, and the dropped keys worth a warning."""
    names = {f.name for f in dataclasses.fields(cls)}
    noted = []
    for key, value in d.items():
        if key in names:
            continue
        same = RETIRED[section].get(key, "unknown")
        if key in RETIRED[section] and (same is None or value == same):
            continue
        if key in ACTING.get(section, ()):
            raise PolicyError(f"{path} was trained with {section}.{key}={value!r}, which this version no longer "
                              f"supports (only {same!r}): use the version that wrote it")
        noted.append(f"{section}.{key}={value!r}")
    return {k: v for k, v in d.items() if k in names}, noted


def map_layout(config: MapConfig | None = None) -> dict:
    config = config or MapConfig()
    return {"channels": NUM_CHANNELS, "size": config.size, "res": config.res, "local_size": config.local_size}


def save_policy(path, sac: SAC, agent: str, view: ViewConfig, meta: dict | None = None, prior=None) -> Path:
    """Write the acting part of a learner atomically (temporary file, then rename). prior: with a view
    holding the map prior, its file (None: the shipped one), recorded by path and sha256."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    payload = {"format": POLICY_FORMAT, "version": POLICY_VERSION, "agent": agent, "sac": sac.cfg.to_dict(),
               "view": view.to_dict(), "map": map_layout(), "policy": sac.policy_state(), "meta": meta or {}}
    if view.prior:
        from mjmultion.prior.net import SHIPPED_PRIOR

        file = Path(prior) if prior is not None else SHIPPED_PRIOR
        payload["prior"] = {"path": paths.data_relative(file), "sha256": paths.file_sha(file)}
    tmp = path.with_name(path.name + ".tmp")
    torch.save(payload, tmp)
    os.replace(tmp, path)
    return path


class Policy:
    """A loaded actor: `act(view, targets)` gives the mean action (deterministic) or a sample."""

    def __init__(self, payload: dict, path: Path):
        # Acting is a batch of one: one torch thread does it in 2.5 ms, while two threads beside other
        # busy processes (evaluation workers) spin in OpenMP and took 117 ms here. This sets the process's.
        torch.set_num_threads(1)
        self.path, self.agent, self.meta = path, payload["agent"], payload.get("meta", {})
        cfg, noted = _known("sac", payload["sac"], SACConfig, path)
        view, more = _known("view", payload["view"], ViewConfig, path)
        if noted + more:
            warnings.warn(f"{path}: ignoring training options this version no longer has: {', '.join(noted + more)}",
                          stacklevel=3)
        cfg["log_std_bounds"] = tuple(cfg["log_std_bounds"])
        self.sac_config, self.view = SACConfig(**cfg), ViewConfig(**view)
        self.conv = Convs(self.sac_config).to(memory_format=torch.channels_last)
        self.actor = Actor(self.conv.out_dim, self.sac_config)
        self.conv.load_state_dict(payload["policy"]["conv"])
        self.actor.load_state_dict(payload["policy"]["actor"])
        self.conv.eval()
        self.actor.eval()
        self.generator = torch.Generator().manual_seed(0)
        self.prior = _policy_prior(payload, path) if self.view.prior else None

    @classmethod
    def from_sac(cls, sac: SAC, agent: str, view: ViewConfig, prior=None) -> Policy:
        """The networks of a learner, for evaluation during training: the live ones (no copy) on a CPU,
        a CPU copy of a learner on a GPU (evaluation runs on the CPU)."""
        policy = cls.__new__(cls)
        policy.path, policy.agent, policy.meta = None, agent, {}
        conv, actor = sac.conv, sac.actor
        if sac.device.type != "cpu":
            conv, actor = copy.deepcopy(conv).cpu(), copy.deepcopy(actor).cpu()
        policy.sac_config, policy.view, policy.conv, policy.actor = sac.cfg, view, conv, actor
        policy.generator = torch.Generator().manual_seed(0)
        if view.prior and prior is None:
            raise PolicyError(f"a {agent} policy's view holds the map prior: give its Prior")
        policy.prior = prior
        return policy

    def act(self, view: np.ndarray, targets: np.ndarray, sample: bool = False) -> np.ndarray:
        return act(self.conv, self.actor, view[None], targets[None], sample, self.generator)[0]


def _policy_prior(payload: dict, path: Path):
    """The map prior a sam_prior policy was trained with: the file it records, checked by sha256."""
    from mjmultion.prior.net import PriorError, load_prior

    record = payload.get("prior")
    if not isinstance(record, dict) or "path" not in record:
        raise PolicyError(f"{path}: its view holds the map prior, but the file records no prior")
    file = Path(record["path"])
    if not file.is_absolute():
        file = paths.DATA_ROOT / file
    if not file.is_file():
        raise PolicyError(f"{path} acts with the map prior {record['path']} (sha256 {record.get('sha256')}), "
                          f"which does not exist; ship or train it (docs/prior.md)")
    if paths.file_sha(file) != record.get("sha256"):
        raise PolicyError(f"{path} was trained with the map prior {record['path']} of sha256 {record.get('sha256')}; "
                          f"that file is now {paths.file_sha(file)}")
    try:
        return load_prior(file)
    except PriorError as err:
        raise PolicyError(f"{path}: its map prior cannot be used: {err}") from None


def default_policy_path(agent: str) -> Path:
    return POLICY_DIR / f"{agent}.pt"


def load_policy(path, agent: str | None = None, map_config: MapConfig | None = None) -> Policy:
    """A policy file, checked: it must be a readable policy of `agent` for this map layout."""
    path = Path(path)
    if not path.is_file():
        raise PolicyError(f"policy file {path} does not exist"
                          + (f" (train one with: mjmultion train --agent {agent} --out runs/{agent})" if agent else ""))
    try:
        payload = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as err:  # noqa: BLE001 - torch raises many kinds for a damaged file
        raise PolicyError(f"policy file {path} cannot be read (truncated or not a policy file): "
                          f"{type(err).__name__}: {err}") from None
    if not isinstance(payload, dict) or payload.get("format") != POLICY_FORMAT:
        raise PolicyError(f"{path} is not a {POLICY_FORMAT} file (a training checkpoint? "
                          f"use the run's policy.pt)")
    if payload.get("version") != POLICY_VERSION:
        raise PolicyError(f"{path} is a version {payload.get('version')} policy file; "
                          f"this code reads version {POLICY_VERSION}")
    if agent is not None and payload.get("agent") != agent:
        raise PolicyError(f"{path} holds a {payload.get('agent')!r} policy, not a {agent!r} one")
    expected = map_layout(map_config)
    if payload.get("map") != expected:
        raise PolicyError(f"{path} was trained on the map layout {payload.get('map')}, "
                          f"this navigator's map is {expected}")
    try:
        return Policy(payload, path)
    except PolicyError:
        raise
    except (KeyError, TypeError, RuntimeError, ValueError, AttributeError) as err:
        raise PolicyError(f"policy file {path} is damaged: {type(err).__name__}: {err}") from None


class LearnedSource(SourceBase):
    """Long-term goals from a trained actor: the mean action in evaluation mode, a sample in
    training mode (from the generator handed over at reset)."""

    def __init__(self, policy: Policy, name: str | None = None):
        self.policy, self.name = policy, name or policy.agent
        self.decoder = GoalDecoder(policy.view, policy.prior)

    def reset(self, info: EpisodeInfo, rng: np.random.Generator, truth: GroundTruth | None = None) -> None:
        super().reset(info, rng)
        self.policy.generator.manual_seed(int(rng.integers(2 ** 62)))

    def choose(self, request: GoalRequest) -> np.ndarray:
        view = self.decoder.view(request)
        action = self.policy.act(view, request.targets, sample=self.training)
        return self.decoder.decode(action, request)
