"""Episode datasets: start pose, k target classes and the exact shortest length g.

Rules (the paper's section IV and Habitat's episode rules, shared/reference/anchors.md):
the start is a navigable cell of a random room with a random heading; the k targets
are distinct goal classes present in the scene; at the start none is found and every
dtg is finite and at least MIN_START_DTG; most episodes whose nearest target is close
and in line of sight are rejected, as Habitat rejects easy episodes. g is the exact
shortest path that comes within d_s of one instance of every target class
(`shortest.shortest_visit_all`).

Files: ``scenes/episodes/{split}_{k}on.json.gz``, one JSON document
``{"version", "split", "k", "episodes": [...]}``.

Scenes that are not shipped (apartments on disk, ``procedural:SEED``) have no files: their
episodes are drawn by the same rules from one generator per (seed, k, scene seed)
(`stream_rng`), so episode i of such a scene is the same on every machine (`stream_episodes`).
"""

from __future__ import annotations

import gzip
import hashlib
import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from mjmultion import catalog, paths
from mjmultion.scene import navgrid
from mjmultion.scene.scene import Scene, list_scenes
from mjmultion.task.geodesics import Geodesics
from mjmultion.task.shortest import shortest_visit_all

EPISODES_DIR = paths.EPISODES_DIR  # scenes/episodes of the repository or of the installed package
FORMAT_VERSION = 1
MIN_START_DTG = 1.5  # metres: no target may be (almost) found at the start
EASY_DTG = 3.0  # a nearest target closer than this and in line of sight is "easy"
EASY_KEEP = 0.1  # the fraction of easy episodes kept
MAX_STEPS = {2: 600, 3: 1000, 4: 800}  # the paper's step limits (section IV; 800 for 4-ON)
MAX_STREAM_EPISODES = 10_000  # episode indices of a drawn stream: 0 .. MAX_STREAM_EPISODES - 1


class EpisodeError(ValueError):
    """A missing or corrupt episode file, or an impossible episode request."""


@dataclass(frozen=True)
class Episode:
    scene: str
    episode_id: int
    k: int
    start: tuple[float, float, float]  # x, y, yaw
    targets: tuple[str, ...]  # in drawn order (the default sequence for PSM)
    seed: int
    g: float
    g_order: tuple[str, ...]

    def to_json(self) -> dict:
        d = asdict(self)
        d["start"], d["targets"], d["g_order"] = list(self.start), list(self.targets), list(self.g_order)
        return d

    @classmethod
    def from_json(cls, d: dict) -> Episode:
        return cls(str(d["scene"]), int(d["episode_id"]), int(d["k"]), tuple(float(v) for v in d["start"]),
                   tuple(d["targets"]), int(d["seed"]), float(d["g"]), tuple(d["g_order"]))


def present_goal_classes(geo: Geodesics) -> list[str]:
    """Goal classes with at least one instance whose success region is non-empty, catalogue order."""
    have = set(geo.classes())
    return [c for c in catalog.GOAL_CLASSES if c in have and geo.class_region(c).any()]


def _line_of_sight(geo: Geodesics, a, b, ignore: np.ndarray) -> bool:
    """No obstacle cell (other than `ignore`'s) on the straight segment between two world points."""
    n = int(np.hypot(b[0] - a[0], b[1] - a[1]) / (geo.grid.res / 2)) + 2
    xs, ys = np.linspace(a[0], b[0], n), np.linspace(a[1], b[1], n)
    rows, cols = geo.grid.to_cell(xs, ys)
    ok = geo.grid.contains(rows, cols)
    rows, cols = rows[ok], cols[ok]
    return not (geo.obstacles[rows, cols] & ~ignore[rows, cols]).any()


def generate_scene_episodes(scene: Scene, geo: Geodesics, k: int, n: int, rng: np.random.Generator,
                            first_id: int = 0) -> list[Episode]:
    present = present_goal_classes(geo)
    if not 1 <= k <= len(catalog.GOAL_CLASSES):
        raise EpisodeError(f"k must be between 1 and {len(catalog.GOAL_CLASSES)}, not {k}")
    if k > len(present):
        raise EpisodeError(f"scene {scene.name} holds {len(present)} goal classes ({', '.join(present)}); "
                           f"a {k}-ON episode needs {k}")
    graph = geo.graph()
    rooms = [np.argwhere(navgrid.rooms_mask(geo.grid, [r]) & geo.navigable) for r in scene.meta["rooms"]]
    rooms = [cells for cells in rooms if len(cells)]
    regions = {c: geo.class_region(c) for c in present}
    fields = {c: geo.class_field(c) for c in present}
    episodes: list[Episode] = []
    tries = 0
    while len(episodes) < n:
        tries += 1
        if tries > 200 * n:
            raise EpisodeError(f"scene {scene.name}: only {len(episodes)} of {n} {k}-ON episodes after {tries} draws")
        cells = rooms[int(rng.integers(len(rooms)))]
        row, col = (int(v) for v in cells[int(rng.integers(len(cells)))])
        yaw = float(rng.uniform(-np.pi, np.pi))
        targets = tuple(str(c) for c in rng.choice(present, size=k, replace=False))
        seed = int(rng.integers(2**31 - 1))
        dtg = np.array([fields[c][row, col] for c in targets])
        if not np.all(np.isfinite(dtg)) or dtg.min() < MIN_START_DTG:
            continue
        x, y = (float(v) for v in geo.grid.to_world(row, col))
        nearest = targets[int(np.argmin(dtg))]
        if dtg.min() < EASY_DTG:
            objs = [o for o in scene.objects if o["class"] == nearest]
            visible = False
            for o in objs:
                foot = navgrid.footprint_mask(geo.grid, o)
                if o.get("support") is not None:  # a small object on a table: the table hides nothing
                    foot |= navgrid.footprint_mask(geo.grid, o["support"])
                visible |= _line_of_sight(geo, (x, y), o["position"], foot)
            if visible and rng.random() >= EASY_KEEP:
                continue
        g, order = shortest_visit_all(graph, (row, col), {c: regions[c] for c in targets})
        if not np.isfinite(g):
            continue
        episodes.append(Episode(scene.name, first_id + len(episodes), k, (round(x, 4), round(y, 4), round(yaw, 4)),
                                targets, seed, round(float(g), 4), tuple(order)))
    return episodes


def episodes_path(split: str, k: int, root: Path | None = None) -> Path:
    return (root or EPISODES_DIR) / f"{split}_{k}on.json.gz"


def save_episodes(path: Path, split: str, k: int, episodes: list[Episode]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    doc = {"version": FORMAT_VERSION, "split": split, "k": k, "episodes": [e.to_json() for e in episodes]}
    # mtime=0: the same episodes give byte-identical files
    with open(path, "wb") as f, gzip.GzipFile(fileobj=f, mode="wb", mtime=0, filename="") as z:
        z.write((json.dumps(doc, indent=0) + "\n").encode())


EPISODE_KEYS = ("scene", "episode_id", "k", "start", "targets", "seed", "g", "g_order")


def _entry_problem(e, k: int | None, scenes: list[str] | None, split: str | None) -> str | None:
    """What is wrong with one entry of an episode file (None when it is sound)."""
    if not isinstance(e, dict):
        return f"is {type(e).__name__}, not an object"
    lacking = [key for key in EPISODE_KEYS if key not in e]
    if lacking:
        return f"lacks {', '.join(lacking)}"
    if scenes is not None and e["scene"] not in scenes:
        return f"scene {e['scene']!r} is not a {split} scene ({', '.join(scenes)})"
    start, targets, g = e["start"], e["targets"], e["g"]
    try:
        ok = len(start) == 3 and all(math.isfinite(float(v)) for v in start)
    except (TypeError, ValueError):
        ok = False
    if not ok:
        return f"start {start!r} is not 3 finite numbers [x, y, yaw]"
    if not isinstance(targets, list) or not all(isinstance(c, str) for c in targets):
        return f"targets {targets!r} is not a list of class names"
    unknown = [c for c in targets if c not in catalog.GOAL_CLASSES]
    if unknown:
        return f"targets {targets} name {unknown[0]!r}, not a goal class ({', '.join(catalog.GOAL_CLASSES)})"
    if len(set(targets)) != len(targets):
        return f"targets {targets} repeat a class"
    if k is not None and (len(targets) != k or e["k"] != k):
        return f"targets {targets} are {len(targets)} classes, not {k} (a {k}-ON file; the entry's k is {e['k']!r})"
    if isinstance(g, bool) or not isinstance(g, (int, float)) or not math.isfinite(g) or g < 0:
        return f"g {g!r} is not a finite number >= 0"
    if sorted(e["g_order"]) != sorted(targets):
        return f"g_order {e['g_order']} is not an order of the targets {targets}"
    return None


def load_episodes(path: Path, split: str | None = None, k: int | None = None) -> list[Episode]:
    """The episodes of a file, every entry checked: its fields, targets (k distinct goal classes), g, and
    (with split) that its scene is one of the split's. An EpisodeError names the file, the entry and the field."""
    path = Path(path)
    if not path.is_file():
        raise EpisodeError(f"episode file {path} does not exist (make it with tools/generate_episodes.py)")
    try:
        with gzip.open(path, "rt") as f:
            doc = json.load(f)
        if doc.get("version") != FORMAT_VERSION:
            raise EpisodeError(f"episode file {path} has format version {doc.get('version')!r}, "
                               f"expected {FORMAT_VERSION}")
        entries = doc["episodes"]
        if not isinstance(entries, list):
            raise EpisodeError(f"episode file {path}: episodes is not a list")
        if k is not None and doc.get("k") != k:
            raise EpisodeError(f"episode file {path} holds k = {doc.get('k')!r} episodes, not {k}")
        scenes = list_scenes(split) if split is not None else None
        for i, e in enumerate(entries):
            problem = _entry_problem(e, k, scenes, split)
            if problem:
                what = f"({e.get('scene')}, id {e.get('episode_id')})" if isinstance(e, dict) else ""
                raise EpisodeError(f"episode file {path}: episode {i} {what}: {problem}")
        return [Episode.from_json(e) for e in entries]
    except EpisodeError:
        raise
    except (OSError, EOFError, json.JSONDecodeError, UnicodeDecodeError, KeyError, TypeError, ValueError,
            AttributeError) as err:
        raise EpisodeError(f"episode file {path} is corrupt: {err}") from err


def check_starts(episodes: list[Episode], geo: Geodesics, scene: Scene, source: str) -> None:
    """Every start on a navigable cell of its scene (not outside it, not inside furniture or a wall)."""
    x = np.array([e.start[0] for e in episodes])
    y = np.array([e.start[1] for e in episodes])
    rows, cols = geo.grid.to_cell(x, y)
    inside = geo.grid.contains(rows, cols)
    ok = inside.copy()
    ok[inside] = geo.navigable[rows[inside], cols[inside]]
    if ok.all():
        return
    i = int(np.flatnonzero(~ok)[0])
    e = episodes[i]
    rooms = navgrid.rooms_mask(geo.grid, scene.meta["rooms"])
    if inside[i] and rooms[rows[i], cols[i]]:
        why = f"is not on a navigable cell of {scene.name} (inside furniture or a wall, or too close to one)"
    else:
        why = f"lies outside {scene.name}"
    raise EpisodeError(f"{source}: {scene.name} episode id {e.episode_id}: start {list(e.start)} {why}")


def split_episodes(split: str, k: int, scenes: list[str] | None = None, root: Path | None = None) -> list[Episode]:
    """The episodes of a split for k, optionally only those of some scenes (in file order)."""
    path = episodes_path(split, k, root)
    if not path.is_file():
        have = sorted(int(f.name[len(split) + 1:-len("on.json.gz")]) for f in path.parent.glob(f"{split}_*on.json.gz")
                      if f.name[len(split) + 1:-len("on.json.gz")].isdigit())
        raise EpisodeError(f"no {k}-ON {split} episodes: {path} does not exist; the {split} split has episode files "
                           f"for k = {', '.join(map(str, have)) or 'none'} (tools/generate_episodes.py writes the "
                           "shipped ones); for another k, give apartments by path or procedural:SEED, whose "
                           "episodes are drawn for any k")
    episodes = load_episodes(path, split, k)
    if scenes is None:
        return episodes
    known = sorted({e.scene for e in episodes})
    unknown = [s for s in scenes if s not in known]
    if unknown:
        raise EpisodeError(f"no {k}-ON {split} episodes for scene(s) {', '.join(unknown)}; "
                           f"scenes with episodes: {', '.join(known)}")
    return [e for e in episodes if e.scene in scenes]


# ---- episodes drawn on the fly (scenes without episode files) --------------------------------------------
def scene_stream_seed(scene: Scene) -> int:
    """The scene's part of its episode stream's seed: the apartment's generator seed (its JSON's
    ``seed``), or a stable hash of its name when the JSON holds no usable seed."""
    seed = scene.meta.get("seed")
    if isinstance(seed, int) and not isinstance(seed, bool) and seed >= 0:
        return seed
    return int.from_bytes(hashlib.sha256(scene.name.encode()).digest()[:4], "little")


def stream_rng(scene: Scene, k: int, seed: int | None) -> np.random.Generator:
    """The generator of a scene's k-ON episode stream for a user seed (None counts as 0)."""
    return np.random.default_rng([int(seed or 0), int(k), scene_stream_seed(scene)])


@dataclass
class _Stream:
    geo: Geodesics
    rng: np.random.Generator
    episodes: list[Episode]


_STREAMS: dict[tuple, _Stream] = {}


def stream_episodes(scene: Scene, geo: Geodesics, k: int, n: int, seed: int | None = 0) -> list[Episode]:
    """The first n k-ON episodes of the scene's deterministic stream for a seed (`stream_rng`).

    Episode i never depends on n: the stream is drawn in order and extended as needed (kept in memory).
    """
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or not 0 <= n <= MAX_STREAM_EPISODES:
        raise EpisodeError(f"scene {scene.name}: on-the-fly episodes are numbered 0..{MAX_STREAM_EPISODES - 1}; "
                           f"{n!r} of them cannot be drawn")
    key = (scene.ref, scene.name, id(geo), int(k), int(seed or 0))
    stream = _STREAMS.get(key)
    if stream is None or stream.geo is not geo:
        stream = _STREAMS[key] = _Stream(geo, stream_rng(scene, k, seed), [])
    if len(stream.episodes) < n:
        try:
            stream.episodes += generate_scene_episodes(scene, geo, k, n - len(stream.episodes), stream.rng,
                                                       first_id=len(stream.episodes))
        except EpisodeError:
            del _STREAMS[key]  # its generator has moved on: start again from the beginning next time
            raise
    return stream.episodes[:n]
