"""Pairs for the map prior: the navigator's map as it stands mid-episode, and where each goal class lies.

Per home, ``episodes`` episodes of the explorer (and SAM, ``agents``) with a long step limit so that
they cover the home: an episode ends when every target is found, so k is as large as it can be (every
goal class the home holds, at most ``k``; a shipped home: the largest k of its split's episode files). Two kinds of pair
per episode, both on the episode's own map grid (centred on its start):

- snapshot (PEANUT, Zhai and Wang 2023): the navigator's map every ``every`` steps (25, a decision);
- cut (PONI, Ramakrishnan et al. 2022): ``cuts`` partial maps cut from the episode's final map: the
  cells within a geodesic disk (through the final map's explored free cells) of radius uniform in
  `CUT_RADIUS` around a random explored navigable cell, widened by `CUT_MARGIN` so the walls and
  furniture that bound it stay; everything else unexplored and empty.

Targets and loss masks come from `targets` (the home's geodesics on the episode's map grid). Homes:
training pairs only from the train split and procedural apartments of the training seed range
(`seg_data.TRAIN_SEEDS`, drawn from ``seed``); validation pairs from procedural apartments of
`VALIDATION_SEEDS`, which nothing trains or tests on. A test home is refused.

A shard ``DIR/<home>.npz`` (written atomically when its home is done: a stopped run resumes with
the homes still missing) holds, for N pairs of E episodes on S x S coarse cells:
``inputs`` (N, len(INPUTS), S, ceil(S / 8)) uint8, bit-packed (np.packbits, last axis) prior inputs;
``episode`` (N,) int16, the episode of each pair; ``kind`` (N,) uint8 (0 snapshot, 1 cut); ``step``
(N,) int32 (of a snapshot; -1 for a cut); ``objects`` (E, 6, S, S) uint8, each episode's object
potentials x 255; ``area`` (N, S, S) uint8, area potentials x 255; ``object_mask`` and ``area_mask``
(N, S, ceil(S / 8)) bit-packed; ``agents`` (E,) the agent of each episode; ``size`` S.
``DIR/prior_data.json`` holds the options and the homes.
"""

from __future__ import annotations

import json
import os
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from mjmultion.mapping import seg_data
from mjmultion.prior.features import INPUTS, prior_input

VALIDATION_SEEDS = (7_300_000, 7_300_020)  # the prior's validation apartments: neither trained nor tested on
PURPOSES = ("train", "validation")
AGENT_NAMES = ("frontier", "sam")
DATA_FILE = "prior_data.json"
CUT_RADIUS = (2.0, 8.0)  # m: PONI-style partial maps
CUT_MARGIN = 0.3  # m: the cut keeps the walls and furniture this near its free cells
SNAPSHOT, CUT = 0, 1


@dataclass(frozen=True)
class PriorDataConfig:
    """Which homes, how many episodes and pairs of which kind (see the module docstring)."""

    purpose: str = "train"
    procedural: int = 400  # procedural apartments (train: drawn from TRAIN_SEEDS; validation: the range's first)
    shipped: bool = True  # the train split's 25 homes too (train only)
    episodes: int = 2  # per home
    max_steps: int = 1000  # of an episode
    every: int = 25  # steps between snapshots
    cuts: int = 20  # partial maps per episode
    agents: tuple[str, ...] = ("frontier",)  # the episodes' agents, in turn
    k: int = 6  # targets per episode at most (the home's goal classes; a shipped home: its split's largest k)
    seed: int = 0

    def __post_init__(self) -> None:
        object.__setattr__(self, "agents", tuple(self.agents))
        if self.purpose not in PURPOSES:
            raise ValueError(f"unknown purpose {self.purpose!r}; purposes are {', '.join(PURPOSES)}")
        for name in ("procedural", "episodes", "cuts", "seed"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 0:
                raise ValueError(f"{name} must be a non-negative integer, got {v!r}")
        for name in ("max_steps", "every", "k"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise ValueError(f"{name} must be a positive integer, got {v!r}")
        bad = [a for a in self.agents if a not in AGENT_NAMES]
        if bad or not self.agents:
            raise ValueError(f"the episodes' agents are some of {', '.join(AGENT_NAMES)}, got {list(self.agents)}")
        if self.purpose == "validation":
            if self.shipped:
                raise ValueError("validation pairs come from fresh procedural apartments only (shipped=False)")
            n = VALIDATION_SEEDS[1] - VALIDATION_SEEDS[0]
            if self.procedural > n:
                raise ValueError(f"validation pairs have {n} procedural apartments ({VALIDATION_SEEDS[0]}-"
                                 f"{VALIDATION_SEEDS[1] - 1}); asked for {self.procedural}")
        if not (self.procedural or self.shipped):
            raise ValueError("no homes: ask for procedural apartments or the shipped train homes")
        if not self.episodes:
            raise ValueError("no pairs: ask for at least one episode per home")


def homes(config: PriorDataConfig) -> list[str]:
    """The scene references of a purpose's pairs, in order (train seeds drawn from config.seed)."""
    from mjmultion.scene.scene import list_scenes

    out = list_scenes("train") if config.shipped else []
    if config.purpose == "train":
        lo, hi = seg_data.TRAIN_SEEDS
        rng = np.random.default_rng([config.seed, 13])
        seeds = rng.choice(hi - lo, size=config.procedural, replace=False) + lo
    else:
        seeds = np.arange(VALIDATION_SEEDS[0], VALIDATION_SEEDS[0] + config.procedural)
    return list(out) + [f"procedural:{int(s)}" for s in seeds]


def check_home(ref: str, purpose: str) -> None:
    """Refuse a home whose pairs may not serve the purpose (ValueError naming it)."""
    if purpose == "train" and not seg_data.allowed_for_training(ref):
        raise ValueError(f"{ref} is not a training home: the prior trains only on the train split and "
                         f"procedural:{seg_data.TRAIN_SEEDS[0]}-{seg_data.TRAIN_SEEDS[1] - 1}")
    if purpose == "validation":
        seed = int(ref.split(":", 1)[1]) if ref.startswith("procedural:") else None
        if seed is None or not VALIDATION_SEEDS[0] <= seed < VALIDATION_SEEDS[1]:
            raise ValueError(f"{ref} is not a validation home: validation pairs come from "
                             f"procedural:{VALIDATION_SEEDS[0]}-{VALIDATION_SEEDS[1] - 1}")


def home_rng(config: PriorDataConfig, index: int) -> np.random.Generator:
    """The generator of the index-th home: the same pairs whichever worker makes it, in any order."""
    return np.random.default_rng([config.seed, index, 17])


class _Pairs:
    """The pairs of one home, built episode by episode."""

    def __init__(self):
        self.inputs, self.episode, self.kind, self.step = [], [], [], []
        self.area, self.object_mask, self.area_mask, self.objects, self.agents = [], [], [], [], []

    def add(self, channels: np.ndarray, truth, episode: int, kind: int, step: int) -> None:
        from mjmultion.prior.targets import area_potential, loss_masks

        x = prior_input(channels)
        om, am = loss_masks(x, truth.navigable)
        self.inputs.append(np.packbits(x.astype(bool), axis=-1))
        self.area.append(np.round(255 * area_potential(x, truth.navigable, truth.grid.res)).astype(np.uint8))
        self.object_mask.append(np.packbits(om, axis=-1))
        self.area_mask.append(np.packbits(am, axis=-1))
        self.episode.append(episode)
        self.kind.append(kind)
        self.step.append(step)

    def arrays(self) -> dict:
        s = self.area[0].shape[-1]
        return {"inputs": np.stack(self.inputs), "episode": np.array(self.episode, np.int16),
                "kind": np.array(self.kind, np.uint8), "step": np.array(self.step, np.int32),
                "objects": np.stack(self.objects), "area": np.stack(self.area),
                "object_mask": np.stack(self.object_mask), "area_mask": np.stack(self.area_mask),
                "agents": np.array(self.agents), "size": np.array(s, np.int32)}


def cut(final: np.ndarray, truth, rng: np.random.Generator) -> np.ndarray | None:
    """A PONI-style partial map of a final map (NUM_CHANNELS, M, M) uint8: the cells within a geodesic
    disk of random radius around a random explored navigable cell (module docstring); None when no
    explored cell is navigable."""
    import cv2

    from mjmultion.mapping.semantic_map import EXPLORED, OBSTACLES
    from mjmultion.scene.navgrid import geodesic

    explored, obstacles = final[EXPLORED] > 0, final[OBSTACLES] > 0
    centres = np.argwhere(explored & truth.navigable)
    if not len(centres):
        return None
    r0, c0 = (int(v) for v in centres[rng.integers(len(centres))])
    radius = float(rng.uniform(*CUT_RADIUS))
    res = truth.grid.res
    w = int(np.ceil((radius + CUT_MARGIN) / res)) + 2
    m = final.shape[1]
    ra, rb, ca, cb = max(r0 - w, 0), min(r0 + w + 1, m), max(c0 - w, 0), min(c0 + w + 1, m)
    source = np.zeros((rb - ra, cb - ca), bool)
    source[r0 - ra, c0 - ca] = True
    free = explored[ra:rb, ca:cb] & ~obstacles[ra:rb, ca:cb]
    near = geodesic(source, free, res) <= radius
    margin = int(round(CUT_MARGIN / res))
    kernel = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * margin + 1, 2 * margin + 1))
    keep = np.zeros(explored.shape, bool)
    keep[ra:rb, ca:cb] = cv2.dilate(near.astype(np.uint8), kernel).astype(bool)
    return np.where(keep[None], final, 0).astype(np.uint8)


def home_pairs(ref: str, config: PriorDataConfig, rng: np.random.Generator, scene: str | None = None) -> dict:
    """The pairs of one home (module docstring). scene: what to load, if not the ref itself (tests)."""
    import mjmultion
    from mjmultion.agents import make_agent
    from mjmultion.prior.targets import TruthOnGrid
    from mjmultion.runner import run_episode
    from mjmultion.scene.scene import load_scene
    from mjmultion.task.episodes import episodes_path, present_goal_classes
    from mjmultion.task.geodesics import scene_geodesics

    check_home(ref, config.purpose)
    sc = load_scene(scene or ref, check=False)
    geo = scene_geodesics(sc)
    k = min(config.k, len(present_goal_classes(geo)))
    split = sc.split or "test"
    if sc.shipped:  # a shipped home's episodes come from its split's files, which exist for some k only
        k = max((j for j in range(1, k + 1) if episodes_path(split, j).is_file()), default=k)
    pairs = _Pairs()
    for e in range(config.episodes):
        name = config.agents[e % len(config.agents)]
        seed = int(rng.integers(2 ** 31))
        env = mjmultion.load(scene or ref, k=k, split=split, seed=seed, max_steps=config.max_steps)
        agent = make_agent(name, seed)
        held: dict = {}

        def grab(ts, agent, traj, e=e, held=held):
            step = int(ts.observation["step"])
            if "truth" not in held:
                held["truth"] = TruthOnGrid(geo, agent.semantic_map.grid)
            if step % config.every == 0:
                pairs.add(agent.semantic_map.map.astype(np.uint8), held["truth"], e, SNAPSHOT, step)
            held["final"] = agent.semantic_map.map

        try:
            run_episode(env, agent, on_step=grab)
        finally:
            env.close()
        truth, final = held["truth"], held["final"].astype(np.uint8)
        pairs.objects.append(np.round(255 * truth.object_potentials()).astype(np.uint8))
        pairs.agents.append(name)
        for _ in range(config.cuts):
            partial = cut(final, truth, rng)
            if partial is not None:
                pairs.add(partial, truth, e, CUT, -1)
    return pairs.arrays()


def shard_path(out: Path, ref: str) -> Path:
    return seg_data.shard_path(out, ref)


def write_shard(out: Path, ref: str, pairs: dict) -> Path:
    path = shard_path(out, ref)
    tmp = path.with_name(path.name + ".tmp.npz")
    np.savez_compressed(tmp, **pairs)
    os.replace(tmp, path)
    return path


def write_config(out: Path, config: PriorDataConfig, refs: list[str]) -> None:
    """DIR/prior_data.json; a directory made with other options is refused (its shards would mix)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    path = out / DATA_FILE
    want = {"config": {**asdict(config), "agents": list(config.agents)}, "homes": refs, "inputs": list(INPUTS)}
    if path.is_file():
        have = json.loads(path.read_text())
        if have != want:
            raise ValueError(f"{out} holds prior pairs made with other options ({path}: {have['config']}); "
                             "give another --out or the same options to resume")
        return
    path.write_text(json.dumps(want, indent=1) + "\n")


def read_data(directory, purpose: str | None = None) -> tuple[dict, list[Path]]:
    """A pairs directory's options and its finished shards (ValueError naming what is wrong)."""
    directory = Path(directory)
    path = directory / DATA_FILE
    if not path.is_file():
        raise ValueError(f"{directory} is not a prior data directory (no {DATA_FILE}); make one with "
                         "mjmultion prior-data --out DIR")
    meta = json.loads(path.read_text())
    if purpose is not None and meta["config"]["purpose"] != purpose:
        raise ValueError(f"{directory} holds {meta['config']['purpose']} pairs, not {purpose} pairs")
    if meta.get("inputs") != list(INPUTS):
        raise ValueError(f"{directory} holds pairs of the inputs {meta.get('inputs')}, not {list(INPUTS)}")
    for ref in meta["homes"]:
        check_home(ref, meta["config"]["purpose"])
    shards = [shard_path(directory, ref) for ref in meta["homes"] if shard_path(directory, ref).is_file()]
    if not shards:
        raise ValueError(f"{directory} has no finished shard yet (of {len(meta['homes'])} homes)")
    return meta, shards
