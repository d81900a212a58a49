"""Rendered frames of the shipped apartments agree with the scenes' JSON."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from mjmultion import catalog
from mjmultion.geometry import footprint_corners
from mjmultion.scene import navgrid
from mjmultion.scene.scene import list_scenes, load_scene
from mjmultion.sim.render import CameraPose, Renderer

TEST_SCENES = list_scenes("test")
# Classes that stand against a wall: the clearance rule keeps 0.45 m in front of them free.
WALL_CLASSES = ("bed", "couch", "toilet", "tv", "refrigerator", "oven", "sink")


@pytest.fixture(scope="module", params=TEST_SCENES[:3])
def rendered(request):
    scene = load_scene(request.param, "test")
    model = scene.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    nav = navgrid.compute_navgrid(model, data, scene.bounds, scene.meta["rooms"])
    with Renderer(model, 160, 120) as renderer:
        yield scene, data, nav, renderer


def _points(renderer, pose: CameraPose, depth: np.ndarray) -> np.ndarray:
    """World (x, y, z) of every pixel with a depth reading; NaN elsewhere."""
    fx, fy, cx, cy = renderer.intrinsics
    h, w = depth.shape
    u, v = np.meshgrid(np.arange(w) + 0.5, np.arange(h) + 0.5)
    right, up = (u - cx) / fx * depth, (cy - v) / fy * depth
    fwd = pose.forward()
    rvec = np.array([np.sin(pose.yaw), -np.cos(pose.yaw), 0.0])
    uvec = np.cross(rvec, fwd)
    pts = (np.array([pose.x, pose.y, pose.z]) + depth[..., None] * fwd
           + right[..., None] * rvec + up[..., None] * uvec)
    pts[depth <= 0] = np.nan
    return pts


def test_camera_in_front_of_an_instance_sees_it(rendered):
    scene, data, nav, renderer = rendered
    table = {v: k for k, v in renderer.instance_table.items()}
    checked = 0
    for obj in scene.objects:
        if obj["class"] not in WALL_CLASSES:
            continue
        # 0.4 m in front of the object's front face (inside the free clearance), looking at its middle
        d = obj["size"][0] / 2 + 0.4
        fx, fy = np.cos(obj["yaw"]), np.sin(obj["yaw"])
        x, y = obj["position"][0] + d * fx, obj["position"][1] + d * fy
        pitch = float(np.arctan2(obj["size"][2] / 2 - 0.88, d))
        frame = renderer.render(data, CameraPose(x, y, 0.88, obj["yaw"] + np.pi, pitch),
                                passes=("labels", "instances"))
        centre = frame.instances[50:70, 70:90]
        want = table[(obj["class"], obj["instance"])]
        assert (centre == want).mean() > 0.5, obj["body"]
        assert (frame.labels[frame.instances == want] == catalog.class_id(obj["class"])).all()
        checked += 1
    assert checked >= 3


def _doorless_walls(scene):
    """(room, x of the inner face of its east wall) for rooms whose east wall has no door."""
    out = []
    for room in scene.meta["rooms"]:
        (x0, y0), (x1, y1) = room["polygon"][0], room["polygon"][2]
        doors = [d for d in scene.meta["doors"] if abs(d["center"][0] - x1) < 1e-6 and y0 < d["center"][1] < y1]
        if not doors and x1 - x0 > 2.6:
            out.append((room, x1 - 0.05))  # the wall's inner face: half the 0.1 m wall off the centre line
    return out


def _tall_clutter_between(scene, x0: float, x1: float, y: float, half_width: float = 0.6) -> bool:
    """Furniture outside the catalogue (labelled 0, like walls) taller than 1.4 m in the strip ahead."""
    for obj in scene.meta["clutter"]:
        xs, ys = footprint_corners(obj["position"], obj["size"], obj["yaw"]).T
        if obj["size"][2] > 1.4 and xs.max() > x0 and xs.min() < x1 and ys.max() > y - half_width \
                and ys.min() < y + half_width:
            return True
    return False


def test_wall_depth_at_known_distance(rendered):
    scene, data, nav, renderer = rendered
    checked = 0
    for room, inner_east in _doorless_walls(scene):
        y0, y1 = room["polygon"][0][1], room["polygon"][2][1]
        for dist in (1.5, 2.25):
            for y in np.linspace(y0 + 0.5, y1 - 0.5, 7):
                x = inner_east - dist
                row, col = nav.grid.to_cell(x, y)
                if not nav.navigable[row, col] or _tall_clutter_between(scene, x, inner_east, y):
                    continue
                frame = renderer.render(data, CameraPose(x, float(y), 0.88, 0.0, 0.0))
                # the top rows see the wall 1.5-1.9 m high, above nearly all furniture
                top = frame.depth[:8, 70:90][frame.labels[:8, 70:90] == 0]
                if top.size < 100:
                    continue
                assert np.abs(np.median(top) - dist) < 0.02, (scene.name, room["name"], dist, np.median(top))
                checked += 1
                break
    assert checked >= 1


def test_labels_agree_with_scene_json(rendered):
    """Every object seen from room centres is where the JSON says and has the JSON's class."""
    scene, data, nav, renderer = rendered
    names = {(o["class"], o["instance"]): o for o in scene.objects}
    seen = set()
    for room in scene.meta["rooms"]:
        cells = np.argwhere(navgrid.rooms_mask(nav.grid, [room]) & nav.navigable)
        centre = np.mean(room["polygon"], axis=0)
        xs, ys = nav.grid.to_world(cells[:, 0], cells[:, 1])
        k = int(np.argmin((xs - centre[0]) ** 2 + (ys - centre[1]) ** 2))
        for yaw in np.arange(0, 2 * np.pi, np.pi / 3):
            pose = CameraPose(float(xs[k]), float(ys[k]), 0.88, float(yaw), -0.2)
            frame = renderer.render(data, pose, passes=("depth", "labels", "instances"))
            pts = _points(renderer, pose, frame.depth)
            for iid in np.unique(frame.instances):
                if iid == 0:
                    continue
                cls, inst = renderer.instance_table[int(iid)]
                obj = names[(cls, inst)]
                mask = frame.instances == iid
                assert (frame.labels[mask] == catalog.class_id(cls)).all()
                p = pts[mask & (frame.depth > 0)]
                if len(p) == 0:
                    continue
                # points land inside the object's box from the JSON (rotated by its yaw), 5 cm slack
                c, s = np.cos(obj["yaw"]), np.sin(obj["yaw"])
                rel = p[:, :2] - obj["position"][:2]
                local = np.stack([c * rel[:, 0] + s * rel[:, 1], -s * rel[:, 0] + c * rel[:, 1]], axis=1)
                half = np.array(obj["size"][:2]) / 2 + 0.05
                inside = (np.abs(local) <= half).all(axis=1)
                z0 = obj["position"][2]
                inside &= (p[:, 2] >= z0 - 0.05) & (p[:, 2] <= z0 + obj["size"][2] + 0.05)
                assert inside.mean() > 0.97, (obj["body"], inside.mean())
                seen.add((cls, inst))
    assert len(seen) >= 5


def test_frustum_culling_changes_no_pixel(rendered):
    """Geoms outside the view are left out of the scene: fewer drawn, the same frame to the bit."""
    scene, data, nav, renderer = rendered
    cells = np.argwhere(nav.navigable)
    rng = np.random.default_rng(3)
    drawn = []
    for i in rng.choice(len(cells), 6, replace=False):
        x, y = nav.grid.to_world(*cells[i])
        pose = CameraPose(float(x), float(y), 0.88, float(rng.uniform(-np.pi, np.pi)), float(rng.uniform(-0.3, 0.3)))
        frames = []
        for cull in (True, False):
            renderer.cull = cull
            frames.append(renderer.render(data, pose, passes=("rgb", "depth", "labels", "instances")))
            drawn.append(renderer.scene.ngeom)
        renderer.cull = True
        for name in ("rgb", "depth", "labels", "instances"):
            np.testing.assert_array_equal(getattr(frames[0], name), getattr(frames[1], name), err_msg=name)
    assert np.mean(drawn[0::2]) < 0.7 * np.mean(drawn[1::2])


def test_furniture_outside_the_catalogue_is_labelled_zero(rendered):
    """A wardrobe, bookshelf or bathtub seen up close: depth reads it, labels read 0 (as SemExp's)."""
    scene, data, nav, renderer = rendered
    checked = 0
    for obj in scene.meta["clutter"]:
        if obj["kind"] == "rug" or obj["on"] is not None or obj["size"][2] < 0.8:
            continue
        for gap in (1.0, 1.4, 0.7):  # stand in front of it (its +x side), looking back at it, at mid height
            yaw = obj["yaw"]
            front = np.array([np.cos(yaw), np.sin(yaw)])
            x, y = np.asarray(obj["position"][:2]) + front * (obj["size"][0] / 2 + gap)
            row, col = nav.grid.to_cell(x, y)
            if nav.grid.contains(row, col) and nav.navigable[row, col]:
                break
        else:
            continue
        frame = renderer.render(data, CameraPose(float(x), float(y), max(obj["size"][2] / 2, 0.55), yaw + np.pi, 0.0),
                                passes=("depth", "labels", "instances"))
        centre = (slice(57, 63), slice(77, 83))
        if not ((frame.depth[centre] > gap - 0.05) & (frame.depth[centre] < gap + obj["size"][0])).all():
            continue  # something stands in between
        assert (frame.labels[centre] == 0).all() and (frame.instances[centre] == 0).all(), obj["body"]
        checked += 1
    assert checked >= 1
    clutter_geoms = [i for i in range(renderer.model.ngeom) if renderer.model.geom(i).name.startswith("clutter/")]
    assert clutter_geoms and not renderer._geom_class[clutter_geoms].any()
