"""What an evaluation runs, checked before anything runs: agents, scenes, episodes, seeds and jobs.

The lowest layer of the evaluation (below `worker`, `rollout`, `report`, `evaluate`): agents by name
(`build_agent`: the registry's, a learned agent's policy file, a class of one's own), the scene
references a request names (`resolve_scenes`, `check_request`), the first n episodes of a scene
(`scene_episodes`), each episode's agent seed (`episode_seed`), the jobs of a request (`plan_jobs`)
and the segmenter a semantics option asks for (`check_segmenter`).
"""

from __future__ import annotations

import hashlib
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

from mjmultion import catalog
from mjmultion.evaluation.store import EvaluationError
from mjmultion.scene.scene import (
    PROCEDURAL_PREFIX,
    SPLITS,
    Scene,
    SceneError,
    apartment_files,
    is_shipped_ref,
    list_scenes,
    load_scene,
    parse_procedural,
    scene_name,
)
from mjmultion.task.episodes import (
    Episode,
    EpisodeError,
    check_starts,
    episodes_path,
    present_goal_classes,
    split_episodes,
    stream_episodes,
)

PAIR_SEP = "@"
DEFAULT_DRAWN_EPISODES = 20  # episodes per scene without episode files, unless episodes_per_scene says
USER_ERRORS = (EvaluationError, SceneError, EpisodeError, catalog.UnknownClassError)


# ---- settings, seeds, agents ----------------------------------------------------------------------------
def episode_seed(seed: int, agent: str, k: int, scene: str, episode: int) -> int:
    """The agent seed of one episode: a stable hash of (seed, agent, k, scene name, episode).

    scene may be any reference; its name is hashed (an apartment's path: its stem), so a moved
    directory of apartments gives the same seeds.
    """
    key = f"{int(seed)}|{agent}|{int(k)}|{scene_name(scene)}|{int(episode)}".encode()
    return int.from_bytes(hashlib.sha256(key).digest()[:4], "little") & 0x7FFFFFFF


def pair_name(a: str, b: str) -> str:
    return f"{b}{PAIR_SEP}{a}"


def known_agents(factories: Mapping | None = None) -> tuple[str, ...]:
    from mjmultion.agents import AGENTS

    return tuple(AGENTS) + tuple(n for n in (factories or {}) if n not in AGENTS)


def agent_env_options(name: str, factories: Mapping | None = None) -> dict:
    """The environment options an agent needs (`agents.env_options`, or a factory's ``env_options``)."""
    if factories and name in factories:
        return dict(getattr(factories[name], "env_options", None) or {})
    from mjmultion.agents import env_options

    return dict(env_options(name))


def build_agent(name: str, seed: int, factories: Mapping | None = None):
    """An agent by name: a test/extension factory ``factories[name](seed)`` or `agents.make_agent`."""
    if factories and name in factories:
        return factories[name](seed)
    from mjmultion.agents import make_agent

    return make_agent(name, seed)


class PolicyAgent:
    """A learned agent with a given policy file (picklable, for the workers): ``factory(seed)``."""

    def __init__(self, name: str, path: str):
        from mjmultion.agents import env_options

        self.name, self.path, self.env_options = name, path, env_options(name)

    def __call__(self, seed: int):
        from mjmultion.agents import make_agent

        return make_agent(self.name, seed, policy=self.path)


@dataclass(frozen=True)
class ClassAgent:
    """An agent class of one's own for the workers, picklable (it carries the spec, not the class):
    ``factory(seed)`` imports the class in the process it runs in (a file by its path) and builds it
    as `agents.make_agent` builds a class (a goal source inside the modular navigator). A file that
    changed since the evaluation began (``sha256``) is refused rather than mixed in."""

    name: str  # the rows' agent name
    spec: str  # '/abs/path/file.py:Class' or 'package.module:Class'
    kind: str  # 'agent' or 'goal source'
    sha256: str  # of the class's file when the evaluation began (`agents.class_sha`)
    env_options: tuple = ()  # no environment options: the task as every built-in agent but PSM sees it

    def __call__(self, seed: int):
        from mjmultion.agents import build_class, class_file, class_sha, load_class

        if class_sha(self.spec) != self.sha256:
            raise EvaluationError(f"{class_file(self.spec)} changed since the evaluation began (sha256 "
                                  f"{self.sha256}, now {class_sha(self.spec)})")
        return build_class(load_class(self.spec, self.kind), seed, name=self.name)

    def record(self) -> dict:
        """config.json's record of the class: what its rows ran."""
        from mjmultion.agents import class_file, split_spec

        return {"kind": self.kind, "class": split_spec(self.spec)[1], "path": recorded_path(class_file(self.spec)),
                "sha256": self.sha256}

    @classmethod
    def from_record(cls, name: str, record: Mapping) -> ClassAgent:
        """The factory of a config.json record (a relative path is the repository's, as `recorded_path` wrote it)."""
        from mjmultion import paths

        path = Path(record["path"])
        path = path if path.is_absolute() else paths.DATA_ROOT / path
        return cls(name, f"{path}:{record['class']}", record["kind"], record["sha256"])


def class_agents(agent_classes: Sequence[str] = (), goal_sources: Sequence[str] = (),
                 taken: Iterable[str] = ()) -> dict[str, ClassAgent]:
    """Factories of the agent classes and goal-source classes given, by row name: each item is
    ``[NAME=]FILE.py:CLASS`` or ``[NAME=]package.module:CLASS`` (NAME: default the class's name).
    Each class is imported, checked against its protocol and built once before any episode runs."""
    from mjmultion.agents import AGENTS, AgentClassError, build_class, class_sha, load_class, split_spec

    out: dict[str, ClassAgent] = {}
    taken = set(taken)
    for kind, items in (("agent", agent_classes), ("goal source", goal_sources)):
        flag = "--agent-class" if kind == "agent" else "--goal-source"
        for item in items:
            item = str(item).strip()
            name, sep, spec = item.partition("=")
            if not sep or any(c in name for c in "/:\\"):
                name, spec = "", item
            try:
                where, cls_name = split_spec(spec)
                if where.endswith(".py") or "/" in where:
                    spec = f"{Path(where).expanduser().resolve()}:{cls_name}"  # workers import it by its path
                cls = load_class(spec, kind)
                name = name.strip() or cls.__name__
                build_class(cls, 0, name=name)  # its constructor works, before any episode runs
                factory = ClassAgent(name, spec, kind, class_sha(spec))
            except AgentClassError as err:
                raise EvaluationError(f"{flag} {err}") from None
            bad = next((c for c in f"{PAIR_SEP},:= " if c in name), None)
            if bad:
                raise EvaluationError(f"{flag} {item}: an agent's name may not contain {bad!r} ({name!r}); "
                                      "name it with NAME=FILE.py:CLASS")
            if name in AGENTS or name in taken or name in out:
                raise EvaluationError(f"{flag} {item}: the name {name} is taken (by "
                                      f"{'a built-in agent' if name in AGENTS else 'another agent'}); name it "
                                      f"with OTHER={spec.rpartition(':')[0]}:{cls_name}")
            out[name] = factory
    return out


def _check_file(name: str, path: Path | None) -> Path:
    """The file an agent acts from (None: the shipped one), loaded once to check it (EvaluationError)."""
    if name == "prior":
        from mjmultion.prior.net import SHIPPED_PRIOR, PriorError, load_prior

        path = SHIPPED_PRIOR if path is None else path
        try:
            load_prior(path)
        except PriorError as err:
            raise EvaluationError(str(err)) from None
        return path
    from mjmultion.agents.learned import PolicyError, default_policy_path, load_policy

    path = default_policy_path(name) if path is None else path
    try:
        load_policy(path, name)
    except PolicyError as err:
        raise EvaluationError(str(err)) from None
    return path


def policy_records(names: Iterable[str], policies: Mapping | None, factories: dict) -> dict:
    """Check the file of each agent asked for that acts from one (a learned agent's policy, the
    prior agent's prior: ``policies[name]``, else the shipped one) before any episode runs; returns
    config.json's records {name: {path, sha256}} and adds a `PolicyAgent` factory for each given file."""
    from mjmultion.agents import FILE_AGENTS
    from mjmultion.paths import file_sha

    policies = dict(policies or {})
    for name in policies:
        if name not in FILE_AGENTS:
            raise EvaluationError(f"--policy {name}=...: {name} acts from no file (those that do: "
                                  f"{', '.join(FILE_AGENTS)})")
    records = {}
    for name in dict.fromkeys(names):
        if name not in FILE_AGENTS or (name in factories and name not in policies):
            continue
        path = _check_file(name, Path(policies[name]) if name in policies else None)
        records[name] = {"path": recorded_path(path), "sha256": file_sha(path)}
        if name in policies:
            factories[name] = PolicyAgent(name, str(path))
    return records


def check_agents(names: Iterable[str], factories: Mapping | None = None) -> list[str]:
    known = known_agents(factories)
    names = list(names)
    if not names:
        raise EvaluationError("no agents given")
    bad = [n for n in names if n not in known]
    if bad:
        raise EvaluationError(f"unknown agent(s) {', '.join(map(repr, bad))}; agents are {', '.join(known)}")
    return names


def parse_pair(text: str | Sequence | None, factories: Mapping | None = None) -> tuple[str, str] | None:
    """'A:B' -> (A, B): B is run pre-sequenced by the order A found the classes in."""
    if text is None:
        return None
    if isinstance(text, str):
        parts = text.split(":")
        if len(parts) != 2 or not all(p.strip() for p in parts):
            raise EvaluationError(f"invalid pair {text!r}: give it as A:B (e.g. frontier:random), "
                                  "B is run pre-sequenced by the order A found the classes in")
        parts = [p.strip() for p in parts]
    else:
        parts = list(text)
        if len(parts) != 2:
            raise EvaluationError(f"invalid pair {text!r}: need two agent names")
    check_agents(parts, factories)
    return parts[0], parts[1]


def resolve_scenes(split: str, tokens: Sequence[str] | None) -> list[str]:
    """Scene references (`Scene.ref`) for what the user gave, in order, without duplicates.

    A token is a shipped scene of the split, a NAME.xml path, a directory (its apartments),
    ``procedural:SEED`` or ``procedural:FIRST-LAST``; none: every scene of the split.
    """
    if split not in SPLITS:
        raise EvaluationError(f"unknown split {split!r}; splits are {', '.join(SPLITS)}")
    available = list_scenes(split)
    if not tokens:
        return available
    refs: list[str] = []
    for token in tokens:
        token = str(token)
        if token.startswith(PROCEDURAL_PREFIX):
            refs += [f"{PROCEDURAL_PREFIX}{s}" for s in parse_procedural(token, allow_range=True)]
        elif is_shipped_ref(token) and not Path(token).exists():
            if token not in available:
                elsewhere = [s for s in SPLITS if s != split and token in list_scenes(s)]
                hint = (f"it is a {elsewhere[0]} scene: evaluate it with --split {elsewhere[0]}" if elsewhere else
                        f"its scenes are {', '.join(available)} (or give apartments by path or procedural:SEED)")
                raise EvaluationError(f"scene {token} is not in the {split} split; {hint}")
            refs.append(token)
        elif Path(token).is_dir():
            refs += [_path_ref(p, split) for p in apartment_files(token)]
        else:
            refs.append(_path_ref(Path(token), split))
    return list(dict.fromkeys(refs))


def _path_ref(path: Path, split: str) -> str:
    sc = load_scene(path, check=False)
    if sc.shipped and sc.split != split:
        raise EvaluationError(f"{path} is the shipped {sc.split} scene {sc.name}: evaluate it with --split {sc.split}")
    return sc.ref


def check_request(split: str, ks: Iterable[int], scenes: Sequence[str] | None,
                  seed: int = 0) -> tuple[list[int], list[str]]:
    """Validate the split, the k values and the scenes; returns (ks, scene references)."""
    scenes = resolve_scenes(split, scenes)
    ks = list(ks)
    if not ks:
        raise EvaluationError("no k given")
    from mjmultion.task.geodesics import scene_geodesics

    for k in ks:
        if isinstance(k, bool) or not isinstance(k, int) or k < 1:
            raise EvaluationError(f"k must be a positive integer, not {k!r}")
    for s in scenes:
        sc = load_scene(s, split)  # cross-checks the JSON against the XML
        geo = scene_geodesics(sc)
        present = present_goal_classes(geo)
        for k in ks:
            if k > len(present):
                raise EvaluationError(f"k={k} but scene {s} holds only {len(present)} goal classes "
                                      f"({', '.join(present)})")
            if sc.shipped:  # EpisodeError when there are none, or a start is off the navigable floor
                check_starts(split_episodes(split, k, [s]), geo, sc, f"episode file {episodes_path(split, k)}")
            else:
                stream_episodes(sc, geo, k, 1, seed)  # raises EpisodeError when none can be drawn
    return ks, scenes


def scene_records(scenes: Sequence[str], split: str) -> dict:
    """config.json's record of the scenes without episode files: what their rows were run on."""
    out = {}
    for ref in scenes:
        if not is_shipped_ref(ref):
            sc = load_scene(ref, split, check=False)
            out[ref] = {"name": sc.name, "fingerprint": sc.fingerprint(), "episodes": "drawn: stream_episodes"}
    return out


def scene_episodes(scene: Scene, k: int, n: int, split: str, seed: int) -> list[Episode]:
    """The first n k-ON episodes of a scene: its split's file, or its stream for the seed."""
    if scene.shipped:
        return split_episodes(split, k, [scene.name])[:n]
    from mjmultion.task.geodesics import scene_geodesics

    return stream_episodes(scene, scene_geodesics(scene), k, n, seed)


# ---- jobs ------------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Job:
    agent: str  # the row's agent name ('B@A' for paired runs)
    base: str  # the agent built (B for 'B@A')
    k: int
    scene: str
    episode: int  # index among the scene's k-ON episodes of the split
    sequence: tuple[str, ...] | None = None  # pre-sequenced order (paired runs)

    @property
    def key(self) -> tuple:
        return self.agent, self.k, self.scene, self.episode


def plan_jobs(agents: Sequence[str], ks: Sequence[int], scenes: Sequence[str], split: str,
              episodes_per_scene: int | None, notes: list[str] | None = None) -> list[Job]:
    """Every (agent, k, scene, episode) asked for; a request beyond a scene's episode file is cut to
    the file's episodes and said in ``notes``."""
    jobs = []
    for k in ks:
        for scene in scenes:
            if is_shipped_ref(scene):
                n = len(split_episodes(split, k, [scene]))
                if episodes_per_scene is not None and episodes_per_scene > n and notes is not None:
                    notes.append(f"{scene} has {n} {k}-ON {split} episodes, not {episodes_per_scene}: running {n}")
                n = n if episodes_per_scene is None else min(n, episodes_per_scene)
            else:
                n = DEFAULT_DRAWN_EPISODES if episodes_per_scene is None else episodes_per_scene
            for agent in agents:
                jobs.extend(Job(agent, agent, k, scene, i) for i in range(n))
    return jobs



def recorded_path(path: Path) -> str:
    """A policy file's path as config.json records it: relative to the repository (or, installed, to
    the package's data folder) when it lies inside it, so that a clone elsewhere names the same
    file (``assets/policies/sam.pt``), else as given."""
    from mjmultion.paths import data_relative

    return data_relative(path)


def check_segmenter(semantics: str, segmenter, size: tuple[int, int]) -> tuple[dict | None, str | None, str | None]:
    """The segmenter a semantics option asks for, checked before anything runs: (config.json's record
    {path, sha256}, the file's absolute path, its sha256), or Nones for ground truth."""
    from mjmultion.mapping.segmenter import SegmenterError, segmenter_for

    try:
        seg = segmenter_for(semantics, segmenter)
    except SegmenterError as err:
        raise EvaluationError(str(err)) from None
    if seg is None:
        return None, None, None
    width, height = size
    if tuple(seg.frame) != (height, width):
        raise EvaluationError(f"the segmenter {seg.path} takes {seg.frame[1]}x{seg.frame[0]} frames (WxH), not the "
                              f"{width}x{height} asked for: give --size {seg.frame[1]}x{seg.frame[0]}")
    path = Path(seg.path).resolve()
    return {"path": recorded_path(path), "sha256": seg.sha}, str(path), seg.sha
