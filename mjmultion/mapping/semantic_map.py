"""SemExp's semantic mapping (Chaplot et al. 2020), as the SAM paper uses it (section III-B).

Each RGB-D frame becomes a point cloud through the pinhole intrinsics (f = (W/2)/tan(hfov/2),
principal point at the image centre, pixel centres at u + 0.5, v + 0.5); with the pose, every
point goes straight to a world cell of the allocentric map (the same operation as SemExp's
egocentric projection followed by its rotation and translation into the full map). Per frame and
per cell, points are counted in height bands (floor at z = 0):

- obstacles (channel 0): points with z in ``obstacle_band`` (25 cm to camera height + 1 cm), 1 point;
- explored (channel 1): any valid point, floor included, 1 point;
- class c (channel 4 + c - 1): points in the obstacle band labelled c, ``category_threshold`` points (5).
  Unlike SemExp, which stores min(count / 5, 1) and detects a goal at any value above 0, a class
  cell here is binary: 1 once one frame puts 5 points in it (README, "Semantic map").

A cell of a frame is 1 where its count reaches the threshold, and frames are fused into the map
by channel-wise max, so a value never decreases. Points are kept within SemExp's egocentric
vision square: up to ``vision_range`` ahead and ``vision_range / 2`` to either side (100 x 100
cells). Channel 2 marks the robot's current cell (a disk of `LOCATION_RADIUS` cells, re-marked each
update), channel 3 every cell it has been on (the same disk, accumulated).

The map is ``size`` x ``size`` cells: 680 x 680 at 5 cm (34 m) by default, where SemExp's full map is
480 x 480 (24 m): our largest homes are 16 m across, and the map must hold the whole home from any
start, a corner included, as the start sits in the centre cell. `reset` puts the start
in its centre cell, with the cell lattice aligned to multiples of ``res`` in the world (so the map's
cells coincide with those of the navigable grid). Work per frame touches only the window of the map
the frame's points fall in.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mjmultion import catalog
from mjmultion.camera import DEFAULT_CAMERA, CameraSpec, intrinsics
from mjmultion.geometry import CELL, GridSpec
from mjmultion.mapping.segmenter import Segmenter

# SemExp's channel layout (Object-Goal-Navigation, model.py Semantic_Mapping).
OBSTACLES, EXPLORED, CURRENT, PAST = 0, 1, 2, 3
FIRST_CATEGORY = 4
NUM_CHANNELS = FIRST_CATEGORY + catalog.NUM_CLASSES
LOCATION_RADIUS = 2  # cells: the disk marked at the robot's cell in channels 2 and 3


def category_channel(class_id: int) -> int:
    """The map channel of a catalogue class id (4 + id - 1)."""
    return FIRST_CATEGORY + catalog.class_by_id(class_id).id - 1


OBSTACLE_MIN_HEIGHT = 0.25  # metres: SemExp's lowest obstacle point (its top is the camera height + 1 cm)


@dataclass(frozen=True)
class MapConfig:
    """Mapping constants; the defaults are SemExp's (shared/reference/anchors.md, "SemExp").

    ``camera`` is the camera that makes the frames (`mjmultion.camera`): the intrinsics, the
    camera height and the depth range come from it, never from constants of the mapper's own;
    build it from the task's camera (``MapConfig(camera=env.camera)``). ``obstacle_band``
    defaults to 25 cm .. camera height + 1 cm (SemExp's).
    """

    size: int = 680  # M: 34 m at 5 cm (SemExp's 480 = 24 m is too small for our homes, see the module doc)
    res: float = CELL  # metres per cell
    local_size: int = 240  # SemExp's local map, the window around the robot that policies see
    camera: CameraSpec = DEFAULT_CAMERA
    obstacle_band: tuple | None = None  # None: (OBSTACLE_MIN_HEIGHT, camera height + 1 cm)
    category_threshold: int = 5  # points per cell per frame
    vision_range: float = 5.0  # metres: SemExp's 100-cell egocentric square

    def __post_init__(self):
        if not isinstance(self.camera, CameraSpec):
            raise TypeError(f"MapConfig.camera must be a mjmultion.camera.CameraSpec, got {type(self.camera).__name__}")
        if self.obstacle_band is None:
            object.__setattr__(self, "obstacle_band", (OBSTACLE_MIN_HEIGHT, self.camera.camera_height + 0.01))
        for name in ("size", "local_size", "category_threshold"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
                raise ValueError(f"MapConfig.{name} must be a positive integer, got {value!r}")
        for name in ("res", "vision_range"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float, np.floating)) and math.isfinite(value) and value > 0):
                raise ValueError(f"MapConfig.{name} must be a positive number, got {value!r}")
        lo, hi = self.obstacle_band
        if not lo < hi:
            raise ValueError(f"MapConfig.obstacle_band must be (low, high) with low < high, got {self.obstacle_band!r}")

    # The camera's settings, read where the mapper needs them (one definition: self.camera).
    @property
    def camera_height(self) -> float:
        return self.camera.camera_height

    @property
    def hfov_deg(self) -> float:
        return self.camera.hfov_deg

    @property
    def depth_range(self) -> tuple[float, float]:
        return self.camera.depth_range


def _pose3(pose, what: str = "pose") -> tuple[float, float, float]:
    try:
        arr = np.asarray(pose, dtype=np.float64)
    except (TypeError, ValueError):
        arr = None
    if arr is None or arr.shape != (3,) or not np.isfinite(arr).all():
        raise ValueError(f"{what} must be [x, y, yaw] (3 finite numbers), got {pose!r}")
    return float(arr[0]), float(arr[1]), float(arr[2])


class SemanticMap:
    """The allocentric (4 + 16) x M x M semantic map of one episode; see the module docstring.

    ``map``: float32 (NUM_CHANNELS, M, M), values 0 or 1. ``grid``: its `GridSpec` (set by `reset`).
    ``segmenter``: None maps the frame's ground-truth labels; a `Segmenter` labels the RGB frame
    instead, a pixel's class kept where its confidence reaches ``segmenter.threshold``.
    ``labels``: the class ids of the last frame as they were mapped (for pictures).
    """

    def __init__(self, config: MapConfig = MapConfig(), segmenter: Segmenter | None = None):
        if not isinstance(config, MapConfig):
            raise TypeError(f"config must be a MapConfig, got {type(config).__name__}")
        if segmenter is not None and not isinstance(segmenter, Segmenter):
            raise TypeError(f"segmenter must be None (ground truth) or a mjmultion.mapping.Segmenter (a call "
                            f"rgb -> (ids, confidence) and a threshold), got {type(segmenter).__name__}")
        self.config = config
        self.segmenter = segmenter
        self.labels: np.ndarray | None = None
        # per class (index id - 1): how many updates added cells to its channel since the episode began
        # (a channel only grows, so an unchanged count means an unchanged channel: consumers cache on it)
        self.category_versions = np.zeros(catalog.NUM_CLASSES, dtype=np.int64)
        m = config.size
        self.map = np.zeros((NUM_CHANNELS, m, m), dtype=np.float32)
        self.grid: GridSpec | None = None
        self._rays: dict[tuple[int, int], tuple[np.ndarray, np.ndarray]] = {}
        r = LOCATION_RADIUS
        dr, dc = np.mgrid[-r:r + 1, -r:r + 1]
        keep = dr ** 2 + dc ** 2 <= r ** 2
        self._disk = (dr[keep], dc[keep])
        self._current: tuple[np.ndarray, np.ndarray] | None = None

    # ---- episode ------------------------------------------------------------------------------
    def reset(self, start_pose) -> None:
        """Clear the map and centre it on the start: its cell becomes (M // 2, M // 2)."""
        x, y, _ = _pose3(start_pose, "start_pose")
        m, res = self.config.size, self.config.res
        half = m // 2
        x0 = round((math.floor(x / res) - half) * res, 9)
        y0 = round((math.floor(y / res) - half) * res, 9)
        grid = GridSpec(x0, y0, m, m, res)
        row, col = grid.to_cell(x, y)  # floor() of a rounded origin can land one cell off
        grid = GridSpec(round(x0 + (int(col) - half) * res, 9), round(y0 + (int(row) - half) * res, 9), m, m, res)
        self.grid = grid
        self.map.fill(0.0)
        self.category_versions[:] = 0
        self._current = None

    def _cell(self, x: float, y: float, pose) -> tuple[int, int]:
        if self.grid is None:
            raise RuntimeError("the semantic map has no origin yet: call reset(start_pose) first")
        row, col = (int(v) for v in self.grid.to_cell(x, y))
        if not self.grid.contains(row, col):
            g = self.grid
            raise ValueError(f"pose {list(np.round(np.asarray(pose, dtype=float), 3))} lies outside the map, "
                             f"which covers x {g.x0:.2f}..{g.x0 + g.cols * g.res:.2f} m, "
                             f"y {g.y0:.2f}..{g.y0 + g.rows * g.res:.2f} m")
        return row, col

    # ---- one frame ------------------------------------------------------------------------------
    def _ray_slopes(self, height: int, width: int) -> tuple[np.ndarray, np.ndarray]:
        """Per pixel (flattened): right = (u + 0.5 - cx) / f and down = (v + 0.5 - cy) / f."""
        key = (height, width)
        if key not in self._rays:
            f, _, cx, cy = intrinsics(width, height, self.config.hfov_deg)
            right = (np.arange(width) + 0.5 - cx) / f
            down = (np.arange(height) + 0.5 - cy) / f
            self._rays[key] = (np.broadcast_to(right[None, :], key).astype(np.float32).ravel(),
                               np.broadcast_to(down[:, None], key).astype(np.float32).ravel())
        return self._rays[key]

    def _check_frame(self, rgb, depth, labels) -> tuple[int, int]:
        if not isinstance(depth, np.ndarray) or depth.ndim != 2 or not np.issubdtype(depth.dtype, np.floating):
            raise ValueError(f"depth must be an (H, W) float array of metres, got {_describe(depth)}")
        h, w = depth.shape
        if h < 1 or w < 1:
            raise ValueError(f"depth must not be empty, got shape {depth.shape}")
        if not isinstance(rgb, np.ndarray) or rgb.shape != (h, w, 3) or rgb.dtype != np.uint8:
            raise ValueError(f"rgb must be a ({h}, {w}, 3) uint8 array like depth, got {_describe(rgb)}")
        if labels is not None and (not isinstance(labels, np.ndarray) or labels.shape != (h, w)
                                   or not np.issubdtype(labels.dtype, np.integer)):
            raise ValueError(f"labels must be None or an ({h}, {w}) integer array of class ids, "
                             f"got {_describe(labels)}")
        return h, w

    def update(self, rgb: np.ndarray, depth: np.ndarray, labels: np.ndarray | None, pose) -> None:
        """Fuse one frame taken at pose [x, y, yaw] of the base (camera at its centre, camera_height up, pitch 0)."""
        h, w = self._check_frame(rgb, depth, labels)
        x, y, yaw = _pose3(pose)
        row, col = self._cell(x, y, pose)
        sem = self._labels(rgb, labels)
        self.labels = sem
        cfg, grid = self.config, self.grid
        right, down = self._ray_slopes(h, w)

        d = depth.reshape(-1)
        lo, hi = cfg.depth_range
        far = min(float(hi), cfg.vision_range)
        valid = (d >= lo) & (d <= far) & (np.abs(d * right) <= cfg.vision_range / 2.0)
        idx = np.flatnonzero(valid)
        if idx.size:
            d = d[idx].astype(np.float32, copy=False)
            a = right[idx]
            c, s = math.cos(yaw), math.sin(yaw)
            inv = 1.0 / grid.res
            # Cell coordinates: forward (c, s) times depth, plus right (s, -c) times depth * slope.
            gx = ((x - grid.x0) * inv + d * (np.float32(c * inv) + a * np.float32(s * inv)))
            gy = ((y - grid.y0) * inv + d * (np.float32(s * inv) - a * np.float32(c * inv)))
            cols = np.floor(gx).astype(np.intp)
            rows = np.floor(gy).astype(np.intp)
            z = np.float32(cfg.camera_height) - d * down[idx]
            band = (z >= cfg.obstacle_band[0]) & (z <= cfg.obstacle_band[1])
            inside = (rows >= 0) & (rows < grid.rows) & (cols >= 0) & (cols < grid.cols)
            if not inside.all():
                rows, cols, band, keep = rows[inside], cols[inside], band[inside], idx[inside]
            else:
                keep = idx
            if rows.size:
                self._fuse(rows, cols, band, sem.reshape(-1)[keep])
        self._mark_location(row, col)

    def _labels(self, rgb: np.ndarray, labels: np.ndarray | None) -> np.ndarray:
        """The frame's class ids to map: the ground truth, or the segmenter's at or above its threshold."""
        h, w = rgb.shape[:2]
        if self.segmenter is None:
            if labels is None:
                raise ValueError("mapping with ground-truth semantics needs the renderer's labels, got None; "
                                 "render the 'labels' pass or give SemanticMap a segmenter")
            if labels.size and int(labels.max()) > catalog.NUM_CLASSES:
                raise ValueError(f"the labels hold class id {int(labels.max())}; ids run from 0 (nothing) "
                                 f"to {catalog.NUM_CLASSES}")
            return labels
        out = self.segmenter(rgb)
        ids, conf = out if isinstance(out, tuple) and len(out) == 2 else (out, None)
        if (not isinstance(ids, np.ndarray) or ids.shape != (h, w) or not np.issubdtype(ids.dtype, np.integer)
                or not isinstance(conf, np.ndarray) or conf.shape != (h, w)):
            raise ValueError(f"the segmenter must return (ids, confidence): an ({h}, {w}) integer array of class "
                             f"ids and an ({h}, {w}) array of confidences, got {_describe(out)}")
        if ids.size and (int(ids.max()) > catalog.NUM_CLASSES or (ids.dtype.kind == "i" and int(ids.min()) < 0)):
            raise ValueError(f"the segmenter returned class ids {int(ids.min())}..{int(ids.max())}; "
                             f"ids run from 0 (nothing) to {catalog.NUM_CLASSES}")
        return np.where(conf >= self.segmenter.threshold, ids, 0).astype(np.uint8)

    def _fuse(self, rows, cols, band, classes) -> None:
        """Count points per cell of the window they touch, threshold, max into the map."""
        r0, c0 = int(rows.min()), int(cols.min())
        nr, nc = int(rows.max()) - r0 + 1, int(cols.max()) - c0 + 1
        n = nr * nc
        flat = (rows - r0) * nc + (cols - c0)
        window = (slice(r0, r0 + nr), slice(c0, c0 + nc))
        explored = np.bincount(flat, minlength=n).reshape(nr, nc) > 0
        view = self.map[EXPLORED][window]
        view[explored] = 1.0
        flat_band = flat[band]
        if flat_band.size:
            obstacle = np.bincount(flat_band, minlength=n).reshape(nr, nc) > 0
            self.map[OBSTACLES][window][obstacle] = 1.0
            cls = classes[band].astype(np.intp)
            labelled = cls > 0
            if labelled.any():
                key = (cls[labelled] - 1) * n + flat_band[labelled]
                uniq, counts = np.unique(key, return_counts=True)
                uniq = uniq[counts >= self.config.category_threshold]
                if uniq.size:
                    ch, cell = np.divmod(uniq, n)
                    where = (FIRST_CATEGORY + ch, r0 + cell // nc, c0 + cell % nc)
                    new = self.map[where] == 0.0
                    if new.any():
                        self.category_versions[np.unique(ch[new])] += 1
                        self.map[where] = 1.0

    def _mark_location(self, row: int, col: int) -> None:
        if self._current is not None:
            self.map[CURRENT][self._current] = 0.0
        rr, cc = self._disk[0] + row, self._disk[1] + col
        ok = self.grid.contains(rr, cc)
        self._current = (rr[ok], cc[ok])
        self.map[CURRENT][self._current] = 1.0
        self.map[PAST][self._current] = 1.0

    # ---- views ----------------------------------------------------------------------------------
    def _window(self, pose, size) -> tuple[int, int, int]:
        s = self.config.local_size if size is None else size
        if isinstance(s, bool) or not isinstance(s, (int, np.integer)) or s < 1:
            raise ValueError(f"local window size must be a positive integer, got {size!r}")
        x, y, _ = _pose3(pose)
        row, col = self._cell(x, y, pose)
        return int(s), row - int(s) // 2, col - int(s) // 2

    def local(self, pose, size: int | None = None) -> np.ndarray:
        """(NUM_CHANNELS, s, s) copy of the window centred on the robot's cell, zero beyond the map."""
        s, r0, c0 = self._window(pose, size)
        out = np.zeros((NUM_CHANNELS, s, s), dtype=np.float32)
        m = self.config.size
        ra, rb = max(r0, 0), min(r0 + s, m)
        ca, cb = max(c0, 0), min(c0 + s, m)
        if ra < rb and ca < cb:
            out[:, ra - r0:rb - r0, ca - c0:cb - c0] = self.map[:, ra:rb, ca:cb]
        return out

    def local_grid(self, pose, size: int | None = None) -> GridSpec:
        """The GridSpec of `local`'s window (same res): its cells map back to world points and map cells."""
        s, r0, c0 = self._window(pose, size)
        g = self.grid
        return GridSpec(round(g.x0 + c0 * g.res, 9), round(g.y0 + r0 * g.res, 9), s, s, g.res)

    def category(self, class_id: int) -> np.ndarray:
        """bool (M, M): cells mapped as the class."""
        return self.map[category_channel(class_id)] > 0.0

    def obstacles(self) -> np.ndarray:
        return self.map[OBSTACLES] > 0.0

    def explored(self) -> np.ndarray:
        return self.map[EXPLORED] > 0.0


def _describe(value) -> str:
    if isinstance(value, np.ndarray):
        return f"shape {value.shape} dtype {value.dtype}"
    if isinstance(value, tuple):
        return "a tuple of " + ", ".join(_describe(v) for v in value)
    return f"{type(value).__name__}"
