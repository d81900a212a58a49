"""The renderer's speed against plain mujoco, and the stand-in apartment (`mjmultion bench`'s render group).

- `standin_apartment_spec`: an apartment-like MjSpec built here (8 m x 6 m, ~20 walls, 30 labelled
  objects of 2 visual boxes plus a hidden collision box each), for a benchmark without scene files;
- `apartment_poses`: fixed camera poses at the robot's camera height inside any apartment model;
- `bench_render`: per-frame times of mjmultion's `Renderer` and of a plain ``mujoco.Renderer``
  doing the same three passes (the floor) on the same model, at 160x120 and 640x480.
"""

from __future__ import annotations

import math
import statistics
import time

import mujoco
import numpy as np

from mjmultion.camera import DEFAULT_CAMERA
from mjmultion.sim.render import CameraPose, Renderer

CAMERA_HEIGHT = DEFAULT_CAMERA.camera_height  # the robot's camera height (m)

# ---- the stand-in apartment ----------------------------------------------------------------
STANDIN_CLASSES = ("chair", "couch", "potted_plant", "bed", "toilet", "tv", "dining_table", "oven",
                   "sink", "refrigerator", "book", "clock", "vase", "cup", "bottle", "counter")


def standin_apartment_spec(seed: int = 0, n_objects: int = 30) -> mujoco.MjSpec:
    """An apartment-like MjSpec: 8 x 6 m floor, ceiling, ~20 wall boxes 2.5 m high, labelled objects.

    Objects are bodies ``obj/<class>/<i>`` with two visual boxes (group 1) and one collision box
    (group 3), placed on a coarse grid away from the walls so the camera poses of
    `apartment_poses` are free.
    """
    rng = np.random.default_rng(seed)
    spec = mujoco.MjSpec()
    spec.modelname = "standin_apartment"
    spec.visual.quality.shadowsize = 0
    world = spec.worldbody
    for i, (pos, direction) in enumerate((([2.0, 1.5, 2.4], [0.3, 0.2, -1.0]),
                                           ([6.0, 4.5, 2.4], [-0.3, -0.2, -1.0]))):
        light = world.add_light(name=f"struct/light{i}", pos=pos, dir=direction)
        light.castshadow = False
        light.diffuse = [0.6, 0.6, 0.6]
    size_x, size_y, height, thick = 8.0, 6.0, 2.5, 0.05

    def box(name, center, half, rgba, group=0):
        world.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_BOX, pos=list(center), size=list(half),
                       rgba=list(rgba), group=group, contype=0, conaffinity=0)

    box("struct/floor", (size_x / 2, size_y / 2, -0.01), (size_x / 2, size_y / 2, 0.01), (0.8, 0.75, 0.7, 1))
    box("struct/ceiling", (size_x / 2, size_y / 2, height + 0.01), (size_x / 2, size_y / 2, 0.01),
        (0.95, 0.95, 0.95, 1))
    wall_rgba = (0.9, 0.88, 0.85, 1)
    walls = []
    # Exterior walls, each split in two pieces (as a generator splits them at room corners).
    for x0, x1 in ((0, 4), (4, 8)):
        walls += [((x0, 0), (x1, 0)), ((x0, size_y), (x1, size_y))]
    for y0, y1 in ((0, 3), (3, 6)):
        walls += [((0, y0), (0, y1)), ((size_x, y0), (size_x, y1))]
    # Interior walls with door gaps: x = 4 (gap 2.2..3.0), y = 3 (gaps 1.4..2.2 and 5.6..6.4).
    walls += [((4, 0), (4, 1.2)), ((4, 1.9), (4, 2.2)), ((4, 3.0), (4, 4.2)), ((4, 4.9), (4, 6))]
    walls += [((0, 3), (0.6, 3)), ((0.9, 3), (1.4, 3)), ((2.2, 3), (4, 3)), ((4, 3), (5.6, 3)),
              ((6.4, 3), (7.2, 3)), ((7.5, 3), (8, 3))]
    walls += [((2.0, 4.5), (2.0, 6.0)), ((6.0, 0.0), (6.0, 1.0))]
    for i, ((x0, y0), (x1, y1)) in enumerate(walls):
        half = (abs(x1 - x0) / 2 + thick, abs(y1 - y0) / 2 + thick, height / 2)
        box(f"struct/wall{i}", ((x0 + x1) / 2, (y0 + y1) / 2, height / 2), half, wall_rgba)
    # Objects on a jittered grid of slots, clear of walls and of the camera poses.
    slots = [(x, y) for x in np.arange(0.6, size_x, 0.95) for y in np.arange(0.55, size_y, 1.0)
             if min(abs(x - 4), abs(y - 3)) > 0.45 and min(abs(x - 2), abs(y - 4.5)) > 0.3]
    rng.shuffle(slots)
    counts: dict[str, int] = {}
    for k in range(min(n_objects, len(slots))):
        cls = STANDIN_CLASSES[k % len(STANDIN_CLASSES)]
        inst = counts.get(cls, 0)
        counts[cls] = inst + 1
        x, y = slots[k]
        x, y = x + rng.uniform(-0.1, 0.1), y + rng.uniform(-0.1, 0.1)
        sx, sy, sz = rng.uniform(0.15, 0.35), rng.uniform(0.15, 0.35), rng.uniform(0.2, 0.5)
        prefix = f"obj/{cls}/{inst}/"
        body = world.add_body(name=prefix + "body", pos=[x, y, 0], euler=[0, 0, rng.uniform(0, 180)])
        rgba = [*rng.uniform(0.2, 0.9, size=3), 1.0]
        body.add_geom(name=prefix + "visual0", type=mujoco.mjtGeom.mjGEOM_BOX, pos=[0, 0, sz],
                      size=[sx, sy, sz], rgba=rgba, group=1, contype=0, conaffinity=0)
        body.add_geom(name=prefix + "visual1", type=mujoco.mjtGeom.mjGEOM_BOX,
                      pos=[0, 0, 2 * sz + 0.1], size=[sx * 0.6, sy * 0.6, 0.1], rgba=rgba[::-1][1:] + [1.0],
                      group=1, contype=0, conaffinity=0)
        body.add_geom(name=prefix + "collision", type=mujoco.mjtGeom.mjGEOM_BOX, pos=[0, 0, sz + 0.1],
                      size=[sx, sy, sz + 0.1], group=3)
    return spec


def apartment_poses(model: mujoco.MjModel, n: int = 16, n_spots: int = 4) -> list[CameraPose]:
    """A fixed set of camera poses at 0.88 m inside the apartment looking in several directions.

    Spots are free floor points (see `_free_spots`) spread out by farthest-point selection from
    the one nearest the floor's centre; yaws sweep the circle by the golden angle; every other
    sweep pitches 15 deg down. Deterministic for a given model.
    """
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    lo, hi = _struct_bounds(model, data)
    spots = _free_spots(model, data, lo, hi)
    if not spots:
        raise RuntimeError("no free floor spot found for the benchmark's camera poses")
    centre = (lo[:2] + hi[:2]) / 2
    chosen = [min(spots, key=lambda p: float(np.hypot(*(np.array(p) - centre))))]
    while len(chosen) < min(n_spots, len(spots)):
        chosen.append(max(spots, key=lambda p: min(math.dist(p, c) for c in chosen)))
    poses = []
    for i in range(n):
        x, y = chosen[i % len(chosen)]
        yaw = -math.pi + (i * 2.399963) % (2 * math.pi)  # golden-angle sweep of directions
        pitch = (0.0, -0.26)[(i // len(chosen)) % 2]
        poses.append(CameraPose(x=float(x), y=float(y), z=CAMERA_HEIGHT, yaw=float(yaw), pitch=pitch))
    return poses


def _free_spots(model, data, lo, hi, step: float = 0.25, clearance: float = 0.5) -> list[tuple[float, float]]:
    """Grid points whose downward ray from camera height meets a ``struct/`` geom (the floor) first
    and around which nothing drawn stands within ``clearance`` at 0.3 m and at camera height."""
    groups = np.array([1, 1, 1, 0, 0, 0], dtype=np.uint8)  # what is drawn (collision group 3 is not)
    geomid = np.zeros(1, dtype=np.int32)
    dirs = [np.array([math.cos(a), math.sin(a), 0.0])
            for a in np.linspace(0, 2 * math.pi, 16, endpoint=False)]
    spots = []
    for x in np.arange(lo[0] + step / 2, hi[0], step):
        for y in np.arange(lo[1] + step / 2, hi[1], step):
            down = mujoco.mj_ray(model, data, np.array([x, y, CAMERA_HEIGHT]), np.array([0.0, 0.0, -1.0]),
                                 groups, 1, -1, geomid)
            if down < 0 or not model.geom(int(geomid[0])).name.startswith("struct/"):
                continue
            clear = all(not 0 <= mujoco.mj_ray(model, data, np.array([x, y, z]), d, groups, 1, -1, geomid)
                        < clearance for z in (0.3, CAMERA_HEIGHT) for d in dirs)
            if clear:
                spots.append((float(x), float(y)))
    return spots


def _struct_bounds(model: mujoco.MjModel, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
    """World bounding box of the drawn floor geoms (else of all drawn ``struct/`` geoms)."""
    names = [model.geom(g).name for g in range(model.ngeom)]
    drawn = [g for g in range(model.ngeom)
             if model.geom_group[g] < 3 and model.geom_type[g] != mujoco.mjtGeom.mjGEOM_PLANE]
    chosen = [g for g in drawn if names[g].startswith("struct/") and "floor" in names[g]]
    chosen = chosen or [g for g in drawn if names[g].startswith("struct/")]
    if not chosen:
        raise RuntimeError("the scene has no drawn struct/ geoms to place the benchmark's cameras in")
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for g in chosen:
        rot = data.geom_xmat[g].reshape(3, 3)
        center = data.geom_xpos[g] + rot @ model.geom_aabb[g, :3]
        half = np.abs(rot) @ model.geom_aabb[g, 3:]
        lo, hi = np.minimum(lo, center - half), np.maximum(hi, center + half)
    return lo, hi


def median_ms(times: list[float]) -> float:
    return round(1e3 * statistics.median(times), 3)


def _set_free_camera(cam: mujoco.MjvCamera, pose: CameraPose) -> None:
    """The MjvCamera that puts mujoco's free camera at a CameraPose."""
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.lookat[:] = (pose.x, pose.y, pose.z)
    cam.distance = 0.0
    cam.azimuth = math.degrees(pose.yaw)
    cam.elevation = math.degrees(pose.pitch)


class Floor:
    """The floor: the same three passes through a plain mujoco.Renderer, nothing else done."""

    def __init__(self, model: mujoco.MjModel, width: int, height: int, offsamples: int | None):
        quality = model.vis.quality
        saved = int(quality.offsamples)
        if offsamples is not None:
            quality.offsamples = offsamples  # read once, when the renderer's MjrContext is made
        try:
            self.plain = mujoco.Renderer(model, height=height, width=width)
        finally:
            quality.offsamples = saved
        self.cam = mujoco.MjvCamera()

    def frame(self, data: mujoco.MjData, pose: CameraPose | str) -> tuple[float, float, float]:
        """Seconds of (rgb, depth, segmentation), the scene update counted with rgb.

        pose: a free camera pose, or the name of a camera in the model."""
        plain = self.plain
        if not isinstance(pose, str):
            _set_free_camera(self.cam, pose)
        t0 = time.perf_counter()
        plain.update_scene(data, pose if isinstance(pose, str) else self.cam)
        plain.disable_depth_rendering()
        plain.disable_segmentation_rendering()
        plain.render()
        t1 = time.perf_counter()
        plain.enable_depth_rendering()
        plain.render()
        t2 = time.perf_counter()
        plain.enable_segmentation_rendering()
        plain.render()
        t3 = time.perf_counter()
        return t1 - t0, t2 - t1, t3 - t2

    def close(self) -> None:
        self.plain.close()


def _time_frame(renderer: Renderer, data, pose, passes) -> float:
    t0 = time.perf_counter()
    renderer.render(data, pose, passes=passes)
    return time.perf_counter() - t0


def _compare(model, data, poses, width, height, sweeps, antialias: bool) -> dict[str, list[float]]:
    """Ours (all three passes) and the floor, alternating frame by frame so load drift hits both."""
    times: dict[str, list[float]] = {"ours": [], "floor": [], "floor_rgb": [], "floor_depth": [],
                                     "floor_seg": []}
    floor = Floor(model, width, height, offsamples=None if antialias else 0)
    try:
        with Renderer(model, width=width, height=height, antialias=antialias) as ours:
            for sweep in range(sweeps + 1):
                for pose in poses:
                    t_ours = _time_frame(ours, data, pose, ("rgb", "depth", "labels"))
                    t_rgb, t_depth, t_seg = floor.frame(data, pose)
                    if sweep:  # the first sweep warms up
                        times["ours"].append(t_ours)
                        times["floor"].append(t_rgb + t_depth + t_seg)
                        times["floor_rgb"].append(t_rgb)
                        times["floor_depth"].append(t_depth)
                        times["floor_seg"].append(t_seg)
    finally:
        floor.close()
    return times


PASS_SETS = {"rgb": ("rgb",), "depth": ("depth",), "labels": ("labels",), "depth_labels": ("depth", "labels"),
             "all4": ("rgb", "depth", "labels", "instances")}


def _pass_times(model, data, poses, width, height, sweeps) -> dict[str, list[float]]:
    """Frame times of each of `PASS_SETS` through one Renderer, the sets in turn at every pose."""
    times: dict[str, list[float]] = {name: [] for name in PASS_SETS}
    with Renderer(model, width=width, height=height) as renderer:
        for sweep in range(sweeps + 1):
            for pose in poses:
                for name, passes in PASS_SETS.items():
                    t = _time_frame(renderer, data, pose, passes)
                    if sweep:
                        times[name].append(t)
    return times


def bench_render(model: mujoco.MjModel, quick: bool = False, large: bool = False) -> dict:
    """Per-frame times of mjmultion's Renderer and of the plain-mujoco floor at 160x120 and 640x480.

    ``render_ms_*``: median frame (rgb + depth + labels) through `Renderer` (no antialiasing, its
    default); ``render_floor_ms_*``: the same three passes through a plain ``mujoco.Renderer`` on
    the same model with the same multisampling (none), so the ratio compares like with like.
    ``*_aa_*`` repeat both with the model's own multisampling (``offsamples``, 4 by default).
    """
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    poses = apartment_poses(model, n=4 if quick else 16)
    sweeps = 1 if quick else 8
    out: dict = {}
    t0 = time.perf_counter()
    probe = Renderer(model)  # also sets the model's fovy / clip planes, which the floor then uses
    out["render_init_ms"] = round(1e3 * (time.perf_counter() - t0), 1)
    with probe:
        probe.render(data, poses[0])
        out["render_ngeom"] = int(model.ngeom)
        out["render_ngeom_drawn"] = int(probe.scene.ngeom)
        out["render_offsamples_model"] = int(model.vis.quality.offsamples)
    for width, height in ((160, 120), (640, 480)):
        tag = str(width)
        for aa in (False,) if large else (False, True):
            times = _compare(model, data, poses, width, height, sweeps if not aa else max(1, sweeps // 2), aa)
            sfx = f"aa_ms_{tag}" if aa else f"ms_{tag}"
            out[f"render_{sfx}"] = median_ms(times["ours"])
            out[f"render_floor_{sfx}"] = median_ms(times["floor"])
            if not aa:
                for k in ("rgb", "depth", "seg"):
                    out[f"render_floor_{k}_ms_{tag}"] = median_ms(times[f"floor_{k}"])
            ratio = out[f"render_{sfx}"] / out[f"render_floor_{sfx}"]
            out[f"render_overhead_ratio{'_aa' if aa else ''}_{tag}"] = round(ratio, 3)
        if not large:
            for name, times in _pass_times(model, data, poses, width, height, max(1, sweeps // 2)).items():
                out[f"render_{name}_ms_{tag}"] = median_ms(times)
    return out

