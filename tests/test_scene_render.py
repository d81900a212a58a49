"""Rendered frames of the shipped apartments agree with the scenes' JSON."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from mjmultion import catalog
from mjmultion.scene import navgrid
from mjmultion.scene.scene import list_scenes, load_scene
from mjmultion.sim.render import CameraPose, Renderer

TEST_SCENES = list_scenes("test")
BIG = ("bed", "couch", "toilet", "tv", "refrigerator", "dining_table")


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
        if obj["class"] not in BIG or obj["on"] is not None:
            continue
        # 0.9 m in front of the object's front face, looking back at its middle
        d = obj["size"][0] / 2 + 0.9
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


def test_wall_depth_at_known_distance(rendered):
    scene, data, nav, renderer = rendered
    room = max(scene.meta["rooms"], key=lambda r: r["polygon"][2][0] - r["polygon"][0][0])
    (x0, y0), (x1, y1) = room["polygon"][0], room["polygon"][2]
    inner_east = x1 - 0.05  # the wall's inner face: half the 0.1 m wall off the centre line
    for dist in (1.5, 2.25):
        pose = CameraPose(inner_east - dist, (y0 + y1) / 2, 0.88, 0.0, 0.0)
        frame = renderer.render(data, pose)
        top = frame.depth[:8, 60:100][frame.labels[:8, 60:100] == 0]
        # the top rows see the wall above any furniture (1.5-1.9 m high), unless a door is there
        assert top.size > 0
        assert np.abs(np.median(top) - dist) < 0.02, (scene.name, dist, np.median(top))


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
                inside &= (p[:, 2] >= obj["position"][2] - 0.05) & (p[:, 2] <= obj["position"][2] + obj["size"][2] + 0.05)
                assert inside.mean() > 0.97, (obj["body"], inside.mean())
                seen.add((cls, inst))
    assert len(seen) >= 5
