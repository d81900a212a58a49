"""Agents: the modular navigator (map + long-term-goal source + FMM local policy) and baselines.

`make_agent(name, seed)` builds one by name; `AGENTS` lists the names. `env_options(name)`
says how the environment must be loaded for that agent (PSM runs pre-sequenced episodes).
The learned agents (sam, psm, msemexp) load their policy file, by default the shipped
``assets/policies/<name>.pt`` (`agents.learned`).
"""

from __future__ import annotations

import numpy as np

from mjmultion.agents.base import LEARNED_AGENTS
from mjmultion.agents.baselines import FrontierSource, OracleSource, RandomAgent, RoomOracleSource
from mjmultion.agents.modular import ModularNavigator
from mjmultion.planning import PlannerConfig

AGENTS = ("random", "frontier", "oracle", "room_oracle") + LEARNED_AGENTS  # room_oracle: a diagnostic
_POLICIES: dict = {}  # (path, mtime) -> Policy: evaluation builds an agent per episode


def env_options(name: str) -> dict:
    """Options for `mjmultion.load` that an agent needs (e.g. PSM's pre-sequenced reward)."""
    _check(name)
    return {"reward": "psm"} if name == "psm" else {}


def _check(name: str) -> None:
    if name not in AGENTS:
        raise ValueError(f"unknown agent {name!r}; agents are {', '.join(AGENTS)}")


def _policy(name: str, path):
    from pathlib import Path

    from mjmultion.agents.learned import default_policy_path, load_policy  # torch: only when needed

    path = Path(path) if path is not None else default_policy_path(name)
    key = (str(path.resolve()), path.stat().st_mtime_ns if path.is_file() else None)
    if key not in _POLICIES:
        _POLICIES[key] = load_policy(path, name)
    return _POLICIES[key]


def make_agent(name: str, seed: int | None = 0, policy=None, **kwargs):
    """An agent by name, with its own np.random.Generator made from `seed`.

    policy: for the learned agents, the policy file (default: the shipped one)."""
    _check(name)
    rng = np.random.default_rng(seed)
    if name == "random":
        return RandomAgent(rng)
    if name == "frontier":
        return ModularNavigator(FrontierSource(), rng=rng, **kwargs)
    if name == "room_oracle":
        return ModularNavigator(RoomOracleSource(), rng=rng, **kwargs)
    if name == "oracle":
        # its goals are the success regions themselves: no SemExp dilation, drive in until found;
        # its obstacles are the exact non-navigable cells: no dilation either
        kwargs.setdefault("planner_config", PlannerConfig(goal_dilation=0, stop_cells=0, obstacle_dilation=0))
        return ModularNavigator(OracleSource(), confirm=False, rng=rng, **kwargs)
    if name in LEARNED_AGENTS:
        from mjmultion.agents.learned import LearnedSource

        source = LearnedSource(_policy(name, policy), name)
        source.train(False)
        return ModularNavigator(source, rng=rng, **kwargs)
    raise AssertionError(name)  # pragma: no cover - every name in AGENTS is built above
