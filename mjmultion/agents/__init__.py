"""Agents: the modular navigator (map + long-term-goal source + FMM local policy) and baselines.

`make_agent(name, seed)` builds one by name; `AGENTS` lists the names. `env_options(name)`
says how the environment must be loaded for that agent (PSM runs pre-sequenced episodes).
The learned agents (sam, psm, msemexp) load their policy file, by default the shipped
``assets/policies/<name>.pt`` (`agents.learned`).

An agent of one's own is a class: ``make_agent("examples/my_agent.py:MyAgent", seed)`` loads it from
a file (or ``"package.module:Class"`` from an importable module). A class implementing `base.Agent`
is built as ``Class(rng)`` (or ``Class()`` if its constructor takes no argument); one implementing
`base.GoalSource` as ``Class()`` and driven by the modular navigator (mapper + that source + the
FMM local policy), as the built-in sources are. `load_class` checks the protocol and says what is
missing; a bad spec, a missing file or class raises `AgentClassError`.
"""

from __future__ import annotations

import importlib
import importlib.util
import inspect
import sys
from pathlib import Path

import numpy as np

from mjmultion.agents.base import LEARNED_AGENTS
from mjmultion.agents.baselines import FrontierSource, OracleSource, RandomAgent, RoomOracleSource
from mjmultion.agents.modular import ModularNavigator
from mjmultion.mapping.segmenter import segmenter_for
from mjmultion.paths import file_sha
from mjmultion.planning import PlannerConfig

AGENTS = ("random", "frontier", "oracle", "room_oracle", "prior") + LEARNED_AGENTS  # room_oracle: a diagnostic
FILE_AGENTS = LEARNED_AGENTS + ("prior",)  # agents that act from a trained file (`policy`: default the shipped one)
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


def _prior(path):
    from pathlib import Path

    from mjmultion.prior.net import SHIPPED_PRIOR, load_prior  # torch: only when needed

    path = Path(path) if path is not None else SHIPPED_PRIOR
    key = ("prior", str(path.resolve()), path.stat().st_mtime_ns if path.is_file() else None)
    if key not in _POLICIES:
        _POLICIES[key] = load_prior(path)
    return _POLICIES[key]


def make_agent(name: str, seed: int | None = 0, policy=None, semantics: str = "gt", segmenter=None, **kwargs):
    """An agent by name, with its own np.random.Generator made from `seed`.

    name: one of `AGENTS`, or a class of one's own, ``"path/to/file.py:Class"`` or
    ``"package.module:Class"`` (an `Agent`, or a `GoalSource` the modular navigator drives).
    policy: for the learned agents, the policy file; for "prior", the prior file (default: the shipped one).
    semantics: "gt" maps the labels observation; "predicted" maps what the segmenter (``segmenter``:
    its file, default the shipped one) sees in the RGB frame, whatever the environment's labels are
    (`mjmultion.load(..., semantics="predicted")` gives every agent predicted labels instead)."""
    seg = segmenter_for(semantics, segmenter)
    if seg is not None:
        kwargs["segmenter"] = seg
    if ":" in name:
        cls = load_class(name)
        if seg is not None and class_kind(cls) == "agent":
            raise AgentClassError(f"{name} is an Agent, which maps (or not) by itself: give it predicted labels "
                                  "with mjmultion.load(..., semantics='predicted') instead")
        return build_class(cls, seed, **kwargs)
    _check(name)
    rng = np.random.default_rng(seed)
    if name == "random":
        return RandomAgent(rng)  # it maps nothing: semantics do not change it
    if name == "frontier":
        return ModularNavigator(FrontierSource(), rng=rng, **kwargs)
    if name == "prior":  # PONI's rule over the learned map prior (agents.prior_source)
        from mjmultion.agents.prior_source import PriorSource

        return ModularNavigator(PriorSource(_prior(policy)), rng=rng, **kwargs)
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


# ---- classes of one's own ---------------------------------------------------------------------------------
AGENT_MEMBERS = ("name", "privileged", "reset", "act", "finish")  # base.Agent
SOURCE_MEMBERS = ("name", "privileged", "reset", "choose", "finish", "planning_obstacles", "train")  # base.GoalSource
KINDS = ("agent", "goal source")
_CLASSES: dict = {}  # (file or module, class, sha256) -> class: a worker builds an agent per episode


class AgentClassError(ValueError):
    """A class of one's own that cannot be used: a bad spec, a missing file or class, a broken
    module, or a class that does not implement the protocol it is given as."""


def split_spec(spec: str) -> tuple[str, str]:
    """'FILE.py:Class' or 'package.module:Class' as (file or module, class name)."""
    where, sep, cls = str(spec).rpartition(":")
    if not sep or not where.strip() or not cls.strip().isidentifier():
        raise AgentClassError(f"{spec!r} is not a class: give it as path/to/file.py:ClassName or "
                              "package.module:ClassName")
    return where.strip(), cls.strip()


def _is_file_spec(where: str) -> bool:
    return where.endswith(".py") or "/" in where or "\\" in where


def class_file(spec: str) -> Path:
    """The file that defines a spec's class (the file given, or the module's file)."""
    where, _ = split_spec(spec)
    if _is_file_spec(where):
        path = Path(where).expanduser()
        if not path.is_file():
            raise AgentClassError(f"{spec}: no such file {path}" + (" (it is a directory)" if path.is_dir() else ""))
        return path.resolve()
    try:
        found = importlib.util.find_spec(where)
    except (ImportError, ValueError) as err:
        raise AgentClassError(f"{spec}: cannot find module {where} ({type(err).__name__}: {err})") from None
    if found is None or not found.origin or not Path(found.origin).is_file():
        raise AgentClassError(f"{spec}: no module {where} (give a file as path/to/file.py:{split_spec(spec)[1]})")
    return Path(found.origin).resolve()


def class_sha(spec: str) -> str:
    """The sha256 (first 16 hex digits, as policy files are named) of the file defining a spec's class."""
    return file_sha(class_file(spec))


def _module(spec: str, path: Path, sha: str):
    where, _ = split_spec(spec)
    if not _is_file_spec(where):
        try:
            return importlib.import_module(where)
        except Exception as err:  # noqa: BLE001 - whatever the user's module raises, said with its name
            raise AgentClassError(f"{spec}: importing {where} failed: {type(err).__name__}: {err}") from err
    name = f"mjmultion_user_{path.stem}_{sha}"  # one module per file version; in sys.modules for pickle/dataclasses
    if name in sys.modules:
        return sys.modules[name]
    loader = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(loader)
    sys.modules[name] = module
    try:
        loader.loader.exec_module(module)
    except Exception as err:  # noqa: BLE001 - a syntax or import error in the user's file
        del sys.modules[name]
        raise AgentClassError(f"{spec}: importing {path} failed: {type(err).__name__}: {err}") from err
    return module


def class_kind(cls: type) -> str | None:
    """'agent' or 'goal source': the protocol a class implements (None: neither)."""
    for kind, members in (("agent", AGENT_MEMBERS), ("goal source", SOURCE_MEMBERS)):
        if not _missing(cls, members):
            return kind
    return None


def _missing(cls: type, members) -> list[str]:
    out = []
    for m in members:
        value = inspect.getattr_static(cls, m, None)
        if m == "name" and not isinstance(value, str):
            out.append("name (a str class attribute: the agent's name)")
        elif m == "privileged" and not isinstance(value, bool):
            out.append("privileged (a bool class attribute: whether it is handed the ground truth)")
        elif m not in ("name", "privileged") and not callable(getattr(cls, m, None)):
            out.append(f"{m}()")
    return out


def load_class(spec: str, kind: str | None = None) -> type:
    """The class a spec names, checked against its protocol (``kind``: 'agent' or 'goal source';
    None: either). Raises AgentClassError naming what is wrong."""
    if kind is not None and kind not in KINDS:
        raise ValueError(f"kind must be one of {KINDS}, not {kind!r}")
    path = class_file(spec)
    sha = file_sha(path)
    key = (str(path), split_spec(spec)[1], sha)
    if key in _CLASSES:
        cls = _CLASSES[key]
    else:
        module = _module(spec, path, sha)
        cls_name = split_spec(spec)[1]
        cls = getattr(module, cls_name, None)
        if cls is None:
            classes = sorted(n for n, v in vars(module).items()
                             if isinstance(v, type) and v.__module__ == module.__name__)
            raise AgentClassError(f"{spec}: {path} has no class {cls_name}; its classes are "
                                  f"{', '.join(classes) or 'none'}")
        if not isinstance(cls, type):
            raise AgentClassError(f"{spec}: {cls_name} in {path} is a {type(cls).__name__}, not a class")
        _CLASSES[key] = cls
    for want in ([kind] if kind else []):
        missing = _missing(cls, AGENT_MEMBERS if want == "agent" else SOURCE_MEMBERS)
        if missing:
            other = class_kind(cls)
            hint = f" (it is a {other}: give it as one)" if other else ""
            protocol = "Agent" if want == "agent" else "GoalSource"
            raise AgentClassError(f"{spec}: {cls.__name__} does not implement the {protocol} protocol "
                                  f"(mjmultion.agents.base.{protocol}): it lacks {', '.join(missing)}{hint}")
    if kind is None and class_kind(cls) is None:
        raise AgentClassError(f"{spec}: {cls.__name__} implements neither the Agent protocol (it lacks "
                              f"{', '.join(_missing(cls, AGENT_MEMBERS))}) nor the GoalSource protocol (it lacks "
                              f"{', '.join(_missing(cls, SOURCE_MEMBERS))}); see mjmultion.agents.base")
    return cls


def build_class(cls: type, seed: int | None = 0, name: str | None = None, **kwargs):
    """An agent from a checked class (`load_class`), seeded as `make_agent` seeds the built-in ones:
    an Agent as ``cls(rng)`` (or ``cls()``), a GoalSource as ``cls()`` inside a ModularNavigator
    (``name``: the navigator's name, default the source's; ``kwargs`` go to the navigator)."""
    rng = np.random.default_rng(seed)
    kind = class_kind(cls)
    if kind == "agent":
        if kwargs:
            raise AgentClassError(f"{cls.__name__} is an Agent: {', '.join(kwargs)} are options of the modular "
                                  "navigator, which drives goal sources")
        return _construct(cls, rng)
    if kind == "goal source":
        return ModularNavigator(_construct(cls, None), name=name, rng=rng, **kwargs)
    raise AgentClassError(f"{cls.__name__} implements neither the Agent nor the GoalSource protocol")


def _construct(cls: type, rng):
    """cls(rng) when its constructor takes one argument (and an rng is offered), else cls()."""
    try:
        signature = inspect.signature(cls)
    except (TypeError, ValueError):
        signature = None
    for args in ([rng], []) if rng is not None else ([],):
        if signature is None or _binds(signature, args):
            try:
                return cls(*args)
            except Exception as err:  # noqa: BLE001 - the user's constructor: said with the class's name
                call = f"{cls.__name__}({'rng' if args else ''})"
                raise AgentClassError(f"{call} failed: {type(err).__name__}: {err}") from err
    wanted = "(rng) or ()" if rng is not None else "()"
    raise AgentClassError(f"{cls.__name__}{signature} cannot be constructed as {cls.__name__}{wanted}: "
                          f"an {'agent' if rng is not None else 'goal source'} class takes "
                          + ("one argument, its np.random.Generator, or none" if rng is not None else
                             "no argument (its rng comes with each reset)"))


def _binds(signature: inspect.Signature, args: list) -> bool:
    try:
        signature.bind(*args)
    except TypeError:
        return False
    return True
