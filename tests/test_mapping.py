"""SemExp-style semantic mapping on real rendered frames of a shipped test apartment (Alderbrook).

The survey (`benchmarks.mapping.survey_poses`): five navigable spots spread by farthest-point sampling,
a 12 x 30 deg scan on each and a walk along the geodesic between consecutive spots in 0.25 m steps,
rendered with free cameras at 0.88 m (160 x 120, 79 deg HFOV).
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest
from scipy import ndimage

from mjmultion import catalog
from mjmultion.benchmarks.mapping import bench_mapper, survey_poses
from mjmultion.mapping import (
    CURRENT,
    EXPLORED,
    FIRST_CATEGORY,
    NUM_CHANNELS,
    OBSTACLES,
    PAST,
    MapConfig,
    SemanticMap,
    category_channel,
)
from mjmultion.scene import navgrid
from mjmultion.scene.scene import load_scene
from mjmultion.sim.render import CameraPose, Renderer, intrinsics

SCENE = "Alderbrook"
NEIGHBOURS = np.ones((3, 3), dtype=bool)  # "within 1 cell" (8-neighbourhood)


@pytest.fixture(scope="module")
def survey():
    scene = load_scene(SCENE, "test")
    poses = survey_poses(scene, spots=5)
    model = scene.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    with Renderer(model, 160, 120) as renderer:
        frames = [renderer.render(data, CameraPose(p[0], p[1], 0.88, p[2]), ("rgb", "depth", "labels", "instances"))
                  for p in poses]
        table = renderer.instance_table
    smap = SemanticMap()
    smap.reset(poses[0])
    for f, p in zip(frames, poses):
        smap.update(f.rgb, f.depth, f.labels, p)
    return {"scene": scene, "model": model, "data": data, "poses": poses, "frames": frames,
            "instances": table, "map": smap}


def _points(frame, pose):
    """World (x, y, z) of the frame's depth readings within the sensing limits (written independently
    of the mapper: camera-frame points rotated by the yaw), and the mask of the pixels kept."""
    config = MapConfig()
    h, w = frame.depth.shape
    fx, fy, cx, cy = intrinsics(w, h, config.hfov_deg)
    v, u = np.mgrid[0:h, 0:w]
    d = frame.depth.astype(np.float64)
    right, down = d * (u + 0.5 - cx) / fx, d * (v + 0.5 - cy) / fy
    ok = (d >= config.depth_range[0]) & (d <= config.vision_range) & (np.abs(right) <= config.vision_range / 2)
    x, y, yaw = pose
    fwd = np.array([math.cos(yaw), math.sin(yaw)])
    rgt = np.array([math.sin(yaw), -math.cos(yaw)])
    xy = np.array([x, y]) + d[ok, None] * fwd + right[ok, None] * rgt
    return xy[:, 0], xy[:, 1], config.camera_height - down[ok], ok


def test_obstacles_match_ground_truth_of_the_seen_area(survey):
    """(a) Obstacle channel vs ground truth: precision >= 0.9, recall >= 0.8.

    Ground truth: cells covered by the scene's collision geometry whose height range meets the
    obstacle band 0.25-0.89 m (`navgrid.obstacle_mask` on the map's grid).
    Precision: the fraction of mapped obstacle cells within 1 cell of a GT obstacle cell.
    Seen GT obstacles: GT obstacle cells within 1 cell of a cell where some depth ray of the survey
    hit the floor (z < 5 cm, within depth and vision range), i.e. obstacle faces whose foot the
    camera saw; the floor sightings are computed here from the frames, not by the mapper (its
    explored channel also holds points above the band, e.g. tops of tall cabinets, which are no
    evidence of a visible face in the band).
    Recall: the fraction of seen GT obstacle cells with a mapped obstacle cell within 1 cell.
    """
    smap = survey["map"]
    grid = smap.grid
    gt = navgrid.obstacle_mask(survey["model"], survey["data"], grid, band=(0.25, 0.89))
    floor = np.zeros(grid.shape, dtype=bool)
    for frame, pose in zip(survey["frames"], survey["poses"]):
        x, y, z, _ = _points(frame, pose)
        r, c = grid.to_cell(x[z < 0.05], y[z < 0.05])
        floor[r, c] = True
    mapped = smap.obstacles()
    precision = (mapped & ndimage.binary_dilation(gt, NEIGHBOURS)).sum() / mapped.sum()
    seen = gt & ndimage.binary_dilation(floor, NEIGHBOURS)
    recall = (seen & ndimage.binary_dilation(mapped, NEIGHBOURS)).sum() / seen.sum()
    assert seen.sum() > 1000  # the survey saw most of the apartment's walls and furniture
    assert precision >= 0.9, f"precision {precision:.3f}"
    assert recall >= 0.8, f"recall {recall:.3f}"


def test_seen_goal_objects_land_on_their_footprints(survey):
    """(b) Every goal class that appeared in some frame's labels is mapped within 0.3 m of its footprints:
    every mapped cell of the class lies within 0.3 m of some instance's footprint, and every instance
    seen well enough to be mapped (20 pixels in the obstacle band and the vision range in one frame) has
    mapped cells within 0.3 m of its own footprint."""
    smap, scene = survey["map"], survey["scene"]
    grid = smap.grid
    frames, poses = survey["frames"], survey["poses"]
    labelled = set(np.unique(np.concatenate([f.labels.ravel() for f in frames])).tolist())
    pixels: dict[tuple[str, int], int] = {}
    for f, p in zip(frames, poses):
        _, _, z, ok = _points(f, p)
        inst = f.instances[ok][(z >= 0.25) & (z <= 0.89)]
        ids, counts = np.unique(inst[inst > 0], return_counts=True)
        for i, n in zip(ids.tolist(), counts.tolist()):
            key = survey["instances"][i]
            pixels[key] = max(pixels.get(key, 0), n)
    checked = 0
    for name in catalog.GOAL_CLASSES:
        cid = catalog.class_id(name)
        objs = [o for o in scene.objects if o["class"] == name]
        if cid not in labelled:
            continue
        assert objs, f"{name} appeared in the labels but the scene has none"
        feet = [navgrid.footprint_mask(grid, o) for o in objs]
        near = [ndimage.distance_transform_edt(~f) * grid.res <= 0.3 + 1e-9 for f in feet]
        mapped = smap.category(cid)
        assert mapped.any(), f"{name} was seen but never mapped"
        stray = mapped & ~np.any(near, axis=0)
        assert not stray.any(), f"{int(stray.sum())} cells of {name} lie farther than 0.3 m from every {name}"
        for obj, zone in zip(objs, near):
            if pixels.get((name, int(obj["instance"])), 0) >= 20:
                assert (mapped & zone).any(), f"{name} {obj['instance']} was seen but not mapped near its footprint"
                checked += 1
    assert checked >= 8  # Alderbrook: a bed, 2 tvs, a toilet, a couch, 3 chairs, 3 plants


def test_shapes_channels_and_grid(survey):
    smap = survey["map"]
    assert NUM_CHANNELS == 20 and FIRST_CATEGORY == 4
    assert (OBSTACLES, EXPLORED, CURRENT, PAST) == (0, 1, 2, 3)
    assert category_channel(1) == 4 and category_channel(16) == 19
    assert smap.map.shape == (20, 680, 680) and smap.map.dtype == np.float32
    assert set(np.unique(smap.map).tolist()) <= {0.0, 1.0}
    start = survey["poses"][0]
    assert tuple(int(v) for v in smap.grid.to_cell(start[0], start[1])) == (340, 340)  # the centre cell
    assert smap.grid.res == 0.05 and smap.grid.shape == (680, 680)
    # The map's cells coincide with the navigable grid's (both on the 5 cm world lattice).
    assert abs(smap.grid.x0 / 0.05 - round(smap.grid.x0 / 0.05)) < 1e-6
    assert smap.obstacles().dtype == bool and smap.explored().shape == (680, 680)
    assert np.array_equal(smap.category(2), smap.map[category_channel(2)] > 0)
    assert all(smap.map[k].any() for k in range(FIRST_CATEGORY))  # obstacles, explored, current, past

    pose = survey["poses"][5]  # a pose of the first scan: its window lies inside the map
    local, lgrid = smap.local(pose), smap.local_grid(pose)
    assert local.shape == (20, 240, 240) and local.dtype == np.float32 and lgrid.shape == (240, 240)
    assert tuple(int(v) for v in lgrid.to_cell(pose[0], pose[1])) == (120, 120)
    r, c = (int(v) for v in smap.grid.to_cell(pose[0], pose[1]))
    assert np.array_equal(local, smap.map[:, r - 120:r + 120, c - 120:c + 120])
    local[:] = 7.0  # a copy
    assert smap.map.max() == 1.0
    # A goal picked in the window maps back to the same world point and map cell.
    x, y = lgrid.to_world(10, 200)
    assert tuple(int(v) for v in smap.grid.to_cell(x, y)) == (r - 120 + 10, c - 120 + 200)
    # Near the map's edge the window is zero-padded.
    edge = [smap.grid.x0 + 0.3, smap.grid.y0 + 0.3, 0.0]
    small = smap.local(edge, size=64)
    assert small.shape == (20, 64, 64) and not small[:, :26].any() and not small[:, :, :26].any()


def test_projection_orientation_on_a_synthetic_frame():
    """A wall at 2.02 m (constant depth) seen facing +y (north): its points fill the row of y = 2.02 over the
    frame's lateral reach, and the left half of the image lands west (-x) of the robot."""
    smap = SemanticMap()
    smap.reset([0.0, 0.0, 0.0])
    h, w = 120, 160
    depth = np.full((h, w), 2.02, dtype=np.float32)
    labels = np.zeros((h, w), dtype=np.uint8)
    labels[:, : w // 2] = catalog.class_id("tv")  # left half of the image
    rgb = np.zeros((h, w, 3), dtype=np.uint8)
    smap.update(rgb, depth, labels, [0.0, 0.0, math.pi / 2])
    rows, cols = np.nonzero(smap.obstacles())
    assert set(rows.tolist()) == {int(smap.grid.to_cell(0.0, 2.02)[0])}
    xs, _ = smap.grid.to_world(rows, cols)
    half = 2.02 * math.tan(math.radians(79.0 / 2))  # lateral reach of the frame
    assert xs.min() == pytest.approx(-half, abs=0.06) and xs.max() == pytest.approx(half, abs=0.06)
    tv_x, _ = smap.grid.to_world(*np.nonzero(smap.category(catalog.class_id("tv"))))
    assert tv_x.max() < 0.05  # facing +y (north), the left of the image is -x (west)
    # The frame shows no floor: what it explored is the wall's row, all of it in the obstacle band.
    assert np.array_equal(smap.explored(), smap.obstacles())


def test_vision_range_square():
    """Points beyond vision_range / 2 to the side are dropped (SemExp's 100 x 100 egocentric square)."""
    smap = SemanticMap()
    smap.reset([0.0, 0.0, 0.0])
    depth = np.full((120, 160), 4.9, dtype=np.float32)
    smap.update(np.zeros((120, 160, 3), np.uint8), depth, np.zeros((120, 160), np.uint8), [0.0, 0.0, 0.0])
    _, ys = smap.grid.to_world(*np.nonzero(smap.explored()))
    assert ys.max() <= 2.5 + 0.05 and ys.min() >= -2.5 - 0.05 and ys.max() > 2.4


def test_location_channels(survey):
    frames, poses = survey["frames"], survey["poses"]
    smap = SemanticMap()
    smap.reset(poses[0])
    a, b = poses[0], [poses[0][0] + 0.5, poses[0][1], 0.0]
    smap.update(frames[0].rgb, frames[0].depth, frames[0].labels, a)
    smap.update(frames[0].rgb, frames[0].depth, frames[0].labels, b)
    cur, past = np.argwhere(smap.map[CURRENT] > 0), smap.map[PAST] > 0
    rb, cb = (int(v) for v in smap.grid.to_cell(b[0], b[1]))
    ra, ca = (int(v) for v in smap.grid.to_cell(a[0], a[1]))
    assert len(cur) == 13 and np.abs(cur - [rb, cb]).max() == 2  # a disk of radius 2 cells at b only
    assert past[ra, ca] and past[rb, cb] and past.sum() == 26
    smap.reset(poses[0])
    assert not smap.map.any()


def test_max_fusion_and_determinism(survey):
    frames, poses = survey["frames"][:30], survey["poses"][:30]
    one, two = SemanticMap(), SemanticMap()
    one.reset(poses[0])
    two.reset(poses[0])
    before = one.map.copy()
    for f, p in zip(frames, poses):
        one.update(f.rgb, f.depth, f.labels, p)
        two.update(f.rgb, f.depth, f.labels, p)
        fused = np.delete(one.map, CURRENT, axis=0) >= np.delete(before, CURRENT, axis=0)
        assert fused.all()  # a later frame never lowers a value (the current location moves)
        before = one.map.copy()
    assert np.array_equal(one.map, two.map) and one.grid == two.grid
    # Seeing the same frame again changes nothing.
    f, p = frames[-1], poses[-1]
    one.update(f.rgb, f.depth, f.labels, p)
    assert np.array_equal(one.map, before)


def test_labels_pass_through_the_segmenter(survey):
    frames, poses = survey["frames"][:24], survey["poses"][:24]
    seen = []

    class Unsure:  # the ground truth, but never confident enough, then confident
        threshold = 0.9

        def __init__(self, confidence):
            self.confidence = confidence

        def __call__(self, rgb):
            seen.append(rgb.shape)
            return labels_of[id(rgb)], np.full(rgb.shape[:2], self.confidence, dtype=np.float32)

    labels_of = {id(f.rgb): f.labels for f in frames}
    below, at, truth = SemanticMap(segmenter=Unsure(0.89)), SemanticMap(segmenter=Unsure(0.9)), SemanticMap()
    for m in (below, at, truth):
        m.reset(poses[0])
        for f, p in zip(frames, poses):
            m.update(f.rgb, f.depth, f.labels if m is truth else None, p)
    assert len(seen) == 2 * len(frames) and seen[0] == (120, 160, 3)
    # below the threshold nothing is labelled; the geometry is the same
    assert not below.map[FIRST_CATEGORY:].any() and truth.map[FIRST_CATEGORY:].any()
    assert np.array_equal(below.map[:FIRST_CATEGORY], truth.map[:FIRST_CATEGORY])
    assert np.array_equal(at.map, truth.map)  # at the threshold: every class kept
    assert truth.segmenter is None and np.array_equal(at.labels, frames[-1].labels)
    with pytest.raises(ValueError, match="needs the renderer's labels"):
        truth.update(frames[0].rgb, frames[0].depth, None, poses[0])
    with pytest.raises(TypeError, match="segmenter must be None"):
        SemanticMap(segmenter=lambda rgb: rgb)


def test_bad_inputs(survey):
    f, p = survey["frames"][0], survey["poses"][0]
    smap = SemanticMap()
    with pytest.raises(RuntimeError, match="reset"):
        smap.update(f.rgb, f.depth, f.labels, p)
    smap.reset(p)
    with pytest.raises(ValueError, match=r"outside the map.*x -?\d+\.\d+\.\.\d+\.\d+ m"):
        smap.update(f.rgb, f.depth, f.labels, [p[0] + 30.0, p[1], 0.0])
    with pytest.raises(ValueError, match="outside the map"):
        smap.local([p[0], p[1] - 18.0, 0.0])
    with pytest.raises(ValueError, match="depth"):
        smap.update(f.rgb, f.depth[:, :100], f.labels, p)
    with pytest.raises(ValueError, match="depth"):
        smap.update(f.rgb, (f.depth * 1000).astype(np.uint16), f.labels, p)
    with pytest.raises(ValueError, match="rgb"):
        smap.update(f.rgb[..., 0], f.depth, f.labels, p)
    with pytest.raises(ValueError, match="rgb"):
        smap.update(f.rgb.astype(np.float32), f.depth, f.labels, p)
    with pytest.raises(ValueError, match="labels"):
        smap.update(f.rgb, f.depth, f.labels.astype(np.float32), p)
    with pytest.raises(ValueError, match="pose"):
        smap.update(f.rgb, f.depth, f.labels, [1.0, 2.0])
    with pytest.raises(ValueError, match="pose"):
        smap.update(f.rgb, f.depth, f.labels, [np.nan, 2.0, 0.0])
    class Bad:
        threshold = 0.5

        def __init__(self, ids, conf):
            self.out = (ids, conf)

        def __call__(self, rgb):
            return self.out

    ones = np.ones(f.labels.shape, dtype=np.float32)
    for ids, conf, match in ((np.full(f.labels.shape, 17, dtype=np.uint8), ones, "class ids"),
                             (f.labels, None, "must return"), (f.labels[:, :10], ones, "must return")):
        bad = SemanticMap(segmenter=Bad(ids, conf))
        bad.reset(p)
        with pytest.raises(ValueError, match=match):
            bad.update(f.rgb, f.depth, None, p)
    with pytest.raises(ValueError, match="class id 17"):
        smap.update(f.rgb, f.depth, np.full(f.labels.shape, 17, dtype=np.uint8), p)
    with pytest.raises(ValueError, match="positive integer"):
        MapConfig(size=0)
    with pytest.raises(ValueError, match="obstacle_band"):
        MapConfig(obstacle_band=(0.9, 0.2))


def test_environment_observations_feed_the_map():
    """The environment's observations go straight into the mapper (pose = [x, y, yaw] of the base)."""
    import mjmultion

    env = mjmultion.load(SCENE, k=2, seed=0)
    try:
        obs = env.reset().observation
        smap = SemanticMap()
        smap.reset(obs["pose"])
        for action in (2, 2, 2, 1):
            smap.update(obs["rgb"], obs["depth"], obs["labels"], obs["pose"])
            obs = env.step(action).observation
        smap.update(obs["rgb"], obs["depth"], obs["labels"], obs["pose"])
    finally:
        env.close()
    r, c = (int(v) for v in smap.grid.to_cell(obs["pose"][0], obs["pose"][1]))
    assert smap.map[CURRENT, r, c] == 1.0 and smap.explored().sum() > 500 and smap.obstacles().any()


def test_bench_mapper_reports_a_time():
    out = bench_mapper(quick=True)
    assert out["mapper_ms"] > 0.0 and out["mapper_frames"] > 10
