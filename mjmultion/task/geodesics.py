"""Ground-truth geodesics of a scene: navigable grid, success regions and distance fields.

For every instance of a goal class: its success region (navigable cells within d_s = 1.0 m
geodesic of its footprint, `navgrid.success_region`) and a distance field (metres,
scikit-fmm over the navigable cells) from each cell to that region, 0 inside it.
dtg of a class = min over its instances. Computed once per scene and cached in
memory and on disk (``$MJMULTION_CACHE``, default `paths.DEFAULT_CACHE`), keyed by the
scene files' contents, so a changed scene never reads a stale cache.
"""

from __future__ import annotations

import hashlib
import os
from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np
from scipy import ndimage

from mjmultion import catalog, paths
from mjmultion.geometry import GridSpec
from mjmultion.scene import navgrid
from mjmultion.scene.scene import Scene
from mjmultion.task.shortest import GridGraph

CACHE_VERSION = 3  # 2: round collision geoms count as obstacles; 3: goal-class instances only
DEFAULT_CACHE = paths.DEFAULT_CACHE  # <repo>/.cache in a checkout, the user's cache folder when installed


def cache_dir() -> Path:
    return Path(os.environ.get("MJMULTION_CACHE") or DEFAULT_CACHE) / "geodesics"


@dataclass
class Geodesics:
    grid: GridSpec
    obstacles: np.ndarray  # bool (rows, cols)
    navigable: np.ndarray  # bool (rows, cols)
    keys: list[tuple[str, int]]  # (class, instance) per field, in the scene JSON's object order
    regions: np.ndarray  # bool (n, rows, cols)
    fields: np.ndarray  # float32 (n, rows, cols): metres to the region; inf where unreachable
    nearest: np.ndarray  # int32 (2, rows, cols): the nearest navigable cell of every cell
    _class_fields: dict = field(default_factory=dict, repr=False)
    _graph: GridGraph | None = field(default=None, repr=False)

    def graph(self) -> GridGraph:
        """The 16-connected graph of the navigable cells (for g and ordered path lengths), built once."""
        if self._graph is None:
            self._graph = GridGraph(self.navigable, self.grid.res)
        return self._graph

    def classes(self) -> list[str]:
        return sorted({c for c, _ in self.keys})

    def instances_of(self, cls: str) -> list[int]:
        idx = [i for i, (c, _) in enumerate(self.keys) if c == cls]
        if not idx:
            raise ValueError(f"no instance of {cls!r} in this scene; present: {', '.join(self.classes())}")
        return idx

    def class_field(self, cls: str) -> np.ndarray:
        """Distance (m) from every cell to the nearest success region of any instance of the class."""
        if cls not in self._class_fields:
            self._class_fields[cls] = self.fields[self.instances_of(cls)].min(axis=0)
        return self._class_fields[cls]

    def class_region(self, cls: str) -> np.ndarray:
        return self.regions[self.instances_of(cls)].any(axis=0)

    def cell(self, x: float, y: float) -> tuple[int, int]:
        """The navigable cell that stands for a world point (the nearest one if the point is off the grid)."""
        row, col = self.grid.to_cell(x, y)
        row = int(np.clip(row, 0, self.grid.rows - 1))
        col = int(np.clip(col, 0, self.grid.cols - 1))
        return int(self.nearest[0, row, col]), int(self.nearest[1, row, col])

    def dtg(self, cls: str, x: float, y: float) -> float:
        """Geodesic distance (m) from a world point to the success region of the nearest instance of cls.

        A point off the navigable grid (the base pressed against furniture) reads its nearest
        navigable cell plus the straight distance to it.
        """
        own = self.grid.to_cell(x, y)
        row, col = self.cell(x, y)
        value = float(self.class_field(cls)[row, col])
        if (int(own[0]), int(own[1])) != (row, col):
            cx, cy = self.grid.to_world(row, col)
            value += float(np.hypot(float(cx) - x, float(cy) - y))
        return value

    def within_reach(self, cls: str, x: float, y: float) -> bool:
        """True when the point is inside the success region of an instance of cls (found)."""
        row, col = self.cell(x, y)
        return bool(self.class_region(cls)[row, col])


def _fingerprint(scene: Scene) -> str:
    h = hashlib.sha1()
    h.update(f"v{CACHE_VERSION} r{navgrid.ROBOT_RADIUS} d{navgrid.SUCCESS_DISTANCE}".encode())
    h.update(Path(scene.xml_path).read_bytes())
    h.update(Path(scene.xml_path).with_suffix(".json").read_bytes())
    return h.hexdigest()[:16]


def compute(scene: Scene) -> Geodesics:
    model = scene.model  # compiled once per Scene (load_scene compiled it to check it)
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    nav = navgrid.compute_navgrid(model, data, scene.bounds, scene.meta["rooms"])
    keys, regions, fields = [], [], []
    for obj in scene.objects:
        if obj["class"] not in catalog.GOAL_CLASSES:  # only targets need a reach and a distance field
            continue
        region = navgrid.success_region(nav, obj)
        keys.append((obj["class"], int(obj["instance"])))
        regions.append(region)
        fields.append(navgrid.geodesic(region, nav.navigable, nav.grid.res))
    _, nearest = ndimage.distance_transform_edt(~nav.navigable, return_indices=True)
    return Geodesics(nav.grid, nav.obstacles, nav.navigable, keys, np.array(regions),
                     np.array(fields, dtype=np.float32), nearest.astype(np.int32))


_MEMORY: dict[str, Geodesics] = {}


def scene_geodesics(scene: Scene, use_disk: bool = True) -> Geodesics:
    """The scene's geodesics, from memory, from the disk cache, or computed (and then cached)."""
    key = f"{scene.name}-{_fingerprint(scene)}"
    if key in _MEMORY:
        return _MEMORY[key]
    path = cache_dir() / f"{key}.npz"
    geo = None
    if use_disk and path.is_file():
        try:
            with np.load(path, allow_pickle=False) as z:
                x0, y0, res = (float(v) for v in z["origin_res"])
                rows, cols = z["navigable"].shape
                geo = Geodesics(GridSpec(x0, y0, rows, cols, res), z["obstacles"], z["navigable"],
                                [(str(c), int(i)) for c, i in zip(z["key_class"], z["key_instance"])],
                                z["regions"], z["fields"], z["nearest"])
        except Exception:  # noqa: BLE001 - a damaged cache file is recomputed, never trusted
            geo = None
    if geo is None:
        geo = compute(scene)
        if use_disk:
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp = path.with_suffix(f".{os.getpid()}.tmp.npz")
            np.savez_compressed(tmp, origin_res=np.array([geo.grid.x0, geo.grid.y0, geo.grid.res]),
                                obstacles=geo.obstacles, navigable=geo.navigable,
                                key_class=np.array([c for c, _ in geo.keys]),
                                key_instance=np.array([i for _, i in geo.keys]),
                                regions=geo.regions, fields=geo.fields, nearest=geo.nearest)
            os.replace(tmp, path)
    _MEMORY[key] = geo
    return geo

