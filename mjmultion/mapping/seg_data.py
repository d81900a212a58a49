"""Frames for the segmenter: RGB, depth and ground-truth labels rendered in apartments, one shard per home.

Two kinds of view per home, both at the robot's camera (`camera.DEFAULT_CAMERA`):

- random: a navigable cell drawn uniformly and a uniform heading (free camera, no robot drawn);
- explorer: what the robot's camera sees along frontier-explorer episodes (every ``stride``-th step
  of ``episodes`` episodes of at most ``max_steps``): doorways, walls close up, objects at 0.5-5 m.

Where the frames may come from is fixed by the purpose (`HOMES`): training frames only from the train
split and procedural apartments of the training seed range (`TRAIN_SEEDS`, as the learners train);
validation frames (the threshold, the best epoch) from `VALIDATION_SEEDS`; evaluation frames from the
test split and `EVALUATION_SEEDS`. The three ranges are disjoint from each other and from what ships
(`tools/generate_scenes.py`, 1000-1099 and 5000-5099), the fuzz (7000000-7000099) and the tests.

A shard ``DIR/<home>.npz`` holds ``rgb`` (N, H, W, 3) uint8, ``depth`` (N, H, W) float16 metres
(0 = no reading), ``labels`` (N, H, W) uint8, ``kind`` (N,) uint8 (0 random, 1 explorer),
``instances`` (N, H, W) int16 (the renderer's instance ids; -1 in explorer frames, which come from
the robot's observations) with ``instance_assets`` (the mesh of each instance id, "" for none), and
``assets`` (the catalogue meshes the home holds); ``DIR/frames.json`` the options.

Held-out meshes (``hold_out``, `HELD_OUT_MESHES`): frames for a segmenter that must never see one
mesh of each goal class, to measure whether it learned the classes or the meshes. Its procedural
homes are generated without those meshes (`generate_scene(exclude_assets=...)`, written under
``DIR/homes/``) and the train homes that hold one are left out. A shard is written
atomically when its home is done, so a stopped run resumes with the homes still missing.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from mjmultion.camera import DEFAULT_CAMERA

TRAIN_SEEDS = (100_000, 1_000_000)  # the learners' training range (agents.decision.DecisionEnv.fresh_seeds)
VALIDATION_SEEDS = (7_100_000, 7_100_020)  # choosing the threshold and the epoch: neither trained nor tested on
EVALUATION_SEEDS = (7_200_000, 7_200_020)  # the IoU tables' fresh apartments
PURPOSES = ("train", "validation", "evaluation")
# one mesh of each goal class with two or more (the last variant), never seen by the held-out segmenter
HELD_OUT_MESHES = ("chair_2", "couch_1", "potted_plant_2", "bed_1", "toilet_1", "tv_1")
KINDS = ("random", "explorer")
FRAMES_FILE = "frames.json"


@dataclass(frozen=True)
class FrameConfig:
    """How many frames of which kind per home, and from which homes (see the module docstring)."""

    purpose: str = "train"
    procedural: int = 150  # procedural apartments (train: drawn from TRAIN_SEEDS; else the first of the range)
    shipped: bool = True  # the split's shipped homes too (train: the 25 train homes; evaluation: the 5 test homes)
    views: int = 200  # random views per home
    episodes: int = 2  # explorer episodes per home
    stride: int = 4  # an explorer frame every stride steps
    max_steps: int = 300  # of an explorer episode
    seed: int = 0
    hold_out: tuple[str, ...] = ()  # meshes no home of these frames holds (train only; HELD_OUT_MESHES)

    def __post_init__(self) -> None:
        if self.purpose not in PURPOSES:
            raise ValueError(f"unknown purpose {self.purpose!r}; purposes are {', '.join(PURPOSES)}")
        for name in ("procedural", "views", "episodes", "seed"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 0:
                raise ValueError(f"{name} must be a non-negative integer, got {v!r}")
        for name in ("stride", "max_steps"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise ValueError(f"{name} must be a positive integer, got {v!r}")
        if self.purpose == "validation" and self.shipped:
            raise ValueError("validation frames come from fresh procedural apartments only (shipped=False)")
        limit = {"train": TRAIN_SEEDS, "validation": VALIDATION_SEEDS, "evaluation": EVALUATION_SEEDS}[self.purpose]
        if self.purpose != "train" and self.procedural > limit[1] - limit[0]:
            raise ValueError(f"{self.purpose} frames have {limit[1] - limit[0]} procedural apartments "
                             f"({limit[0]}-{limit[1] - 1}); asked for {self.procedural}")
        if not (self.procedural or self.shipped):
            raise ValueError("no homes: ask for procedural apartments or the shipped ones")
        object.__setattr__(self, "hold_out", tuple(self.hold_out))
        if self.hold_out and self.purpose != "train":
            raise ValueError("held-out meshes shape training frames only (evaluation frames show every mesh)")


def homes(config: FrameConfig) -> list[str]:
    """The scene references a purpose's frames come from, in order (train seeds drawn from config.seed)."""
    from mjmultion.scene.scene import list_scenes

    out = []
    if config.shipped:
        out += [ref for ref in list_scenes("train" if config.purpose == "train" else "test")
                if not set(config.hold_out) & set(home_assets(ref))]
    if config.purpose == "train":
        rng = np.random.default_rng([config.seed, 7])
        seeds = rng.choice(TRAIN_SEEDS[1] - TRAIN_SEEDS[0], size=config.procedural, replace=False) + TRAIN_SEEDS[0]
    else:
        lo = VALIDATION_SEEDS[0] if config.purpose == "validation" else EVALUATION_SEEDS[0]
        seeds = np.arange(lo, lo + config.procedural)
    return out + [f"procedural:{int(s)}" for s in seeds]


def allowed_for_training(ref: str) -> bool:
    """Whether frames of a home may train a segmenter: a train-split home or a training-range seed."""
    from mjmultion.scene.scene import list_scenes

    if ref.startswith("procedural:"):
        seed = int(ref.split(":", 1)[1])
        return TRAIN_SEEDS[0] <= seed < TRAIN_SEEDS[1]
    return ref in list_scenes("train")


def shard_path(out: Path, ref: str) -> Path:
    return Path(out) / (ref.replace(":", "_") + ".npz")


def loadable(ref: str, config: FrameConfig, out: Path) -> str:
    """The scene to render for a home: the ref itself, or, with held-out meshes, the path of the
    procedural apartment generated without them (under OUT/homes/, made once)."""
    if not (config.hold_out and ref.startswith("procedural:")):
        return ref
    from mjmultion.scene.generate import generate_scene, write_scene
    from mjmultion.scene.scene import PROCEDURAL_SEED_OFFSET

    seed = int(ref.split(":", 1)[1])
    name = f"proc_{seed:06d}_without"
    xml = Path(out) / "homes" / name / f"{name}.xml"
    if not (xml.is_file() and xml.with_suffix(".json").is_file()):
        write_scene(generate_scene(PROCEDURAL_SEED_OFFSET + seed, name=name, exclude_assets=config.hold_out),
                    xml.parent)
    return str(xml)


def random_views(ref: str, n: int, rng: np.random.Generator) -> dict:
    """n frames of free cameras on uniformly drawn navigable cells with uniform headings."""
    import mujoco

    from mjmultion.scene.scene import load_scene
    from mjmultion.sim.render import CameraPose, Renderer
    from mjmultion.task.geodesics import scene_geodesics

    scene = load_scene(ref)
    geo = scene_geodesics(scene)
    cells = np.argwhere(geo.navigable)
    pick = cells[rng.integers(len(cells), size=n)]
    yaws = rng.uniform(-math.pi, math.pi, size=n)
    model = scene.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    cam = DEFAULT_CAMERA
    frames = []
    with Renderer(model, cam.width, cam.height) as renderer:
        for (r, c), yaw in zip(pick, yaws):
            x, y = (float(v) for v in geo.grid.to_world(int(r), int(c)))
            frames.append(renderer.render(data, CameraPose(x, y, cam.camera_height, float(yaw)),
                                          ("rgb", "depth", "labels", "instances")))
        table = renderer.instance_table
    mesh = {(o["class"], int(o["instance"])): o["asset"] for o in scene.objects}
    names = [""] * (max(table, default=0) + 1)
    for i, key in table.items():
        names[i] = mesh.get(key, "")
    out = _stack([(f.rgb, f.depth, f.labels) for f in frames], 0)
    out["instances"] = np.array([f.instances for f in frames], dtype=np.int16).reshape(out["labels"].shape)
    out["instance_assets"] = np.array(names)
    return out


def _split(ref: str) -> str:
    """The split a shipped home's episodes are looked up in ("test" for a procedural one: any split)."""
    from mjmultion.scene.scene import load_scene

    return load_scene(ref, check=False).split or "test"


def explorer_views(ref: str, config: FrameConfig, rng: np.random.Generator) -> dict:
    """Frames the robot's camera saw along frontier-explorer episodes (every config.stride-th step)."""
    import mjmultion
    from mjmultion.agents import make_agent
    from mjmultion.runner import run_episode

    split = _split(ref)
    grabbed = []

    def grab(ts, agent, traj):
        if int(ts.observation["step"]) % config.stride == 0:
            o = ts.observation
            grabbed.append((o["rgb"].copy(), o["depth"].copy(), o["labels"].copy()))

    for _ in range(config.episodes):
        seed = int(rng.integers(2 ** 31))
        env = mjmultion.load(ref, k=2, split=split, seed=seed, max_steps=config.max_steps)
        try:
            run_episode(env, make_agent("frontier", seed), on_step=grab)
        finally:
            env.close()
    out = _stack(grabbed, 1)
    out["instances"] = np.full(out["labels"].shape, -1, dtype=np.int16)
    return out


def _stack(frames: list, kind: int) -> dict:
    cam = DEFAULT_CAMERA
    h, w = cam.height, cam.width
    n = len(frames)
    return {"rgb": np.array([f[0] for f in frames], dtype=np.uint8).reshape(n, h, w, 3),
            "depth": np.array([f[1] for f in frames], dtype=np.float16).reshape(n, h, w),
            "labels": np.array([f[2] for f in frames], dtype=np.uint8).reshape(n, h, w),
            "kind": np.full(n, kind, dtype=np.uint8)}


def home_assets(ref: str) -> list[str]:
    """The catalogue meshes (asset names) a home's furniture uses."""
    from mjmultion.scene.scene import load_scene

    scene = load_scene(ref, check=False)
    return sorted({o["asset"] for o in scene.objects})


def render_home(ref: str, config: FrameConfig, rng: np.random.Generator, out: Path | None = None) -> dict:
    """The frames of one home (random views, then explorer views) and the meshes it holds
    (out: the frames directory, where homes generated without held-out meshes are written)."""
    scene = loadable(ref, config, out) if config.hold_out else ref
    parts = [random_views(scene, config.views, rng)] if config.views else []
    if config.episodes:
        parts.append(explorer_views(scene, config, rng))
    frames = {k: np.concatenate([p[k] for p in parts]) for k in ("rgb", "depth", "labels", "kind", "instances")}
    frames["instance_assets"] = parts[0].get("instance_assets", np.array([""])) if config.views else np.array([""])
    frames["assets"] = np.array(home_assets(scene))
    if set(config.hold_out) & set(frames["assets"].tolist()):
        raise RuntimeError(f"{ref} holds a held-out mesh: {sorted(set(config.hold_out) & set(frames['assets']))}")
    return frames


def write_shard(out: Path, ref: str, frames: dict) -> Path:
    path = shard_path(out, ref)
    tmp = path.with_name(path.name + ".tmp.npz")
    np.savez_compressed(tmp, **frames)
    os.replace(tmp, path)
    return path


def home_rng(config: FrameConfig, index: int) -> np.random.Generator:
    """The generator of the index-th home: the same frames whichever worker renders it, in any order."""
    return np.random.default_rng([config.seed, index, 11])


def write_config(out: Path, config: FrameConfig, refs: list[str]) -> None:
    """DIR/frames.json; a directory made with other options is refused (its shards would mix)."""
    out.mkdir(parents=True, exist_ok=True)
    path = out / FRAMES_FILE
    want = {"config": {**asdict(config), "hold_out": list(config.hold_out)}, "homes": refs}
    if path.is_file():
        have = json.loads(path.read_text())
        have["config"].setdefault("hold_out", [])  # written before held-out meshes existed
        if have != want:
            raise ValueError(f"{out} holds frames made with other options ({path}: {have['config']}); "
                             f"give another --out or the same options to resume")
        return
    path.write_text(json.dumps(want, indent=1) + "\n")


def read_frames(directory, purpose: str | None = None) -> tuple[dict, list[Path]]:
    """A frames directory's options and its finished shards (ValueError naming what is wrong)."""
    directory = Path(directory)
    path = directory / FRAMES_FILE
    if not path.is_file():
        raise ValueError(f"{directory} is not a frames directory (no {FRAMES_FILE}); make one with "
                         "mjmultion segmenter-frames --out DIR")
    meta = json.loads(path.read_text())
    if purpose is not None and meta["config"]["purpose"] != purpose:
        raise ValueError(f"{directory} holds {meta['config']['purpose']} frames, not {purpose} frames")
    shards = [shard_path(directory, ref) for ref in meta["homes"] if shard_path(directory, ref).is_file()]
    if not shards:
        raise ValueError(f"{directory} has no finished shard yet (of {len(meta['homes'])} homes)")
    if purpose == "train":
        bad = [ref for ref in meta["homes"] if not allowed_for_training(ref)]
        if bad:
            raise ValueError(f"{directory} holds frames of homes a segmenter may not train on: {', '.join(bad[:3])}")
    return meta, shards
