"""Offscreen rendering on real frames of a small room built with MjSpec.

The room, seen from a camera at the origin 0.88 m up:
  +x (yaw 0):      a wall whose face is at x = 2.0, a clock on it (face x = 1.9, y 0.5..1.0, z +0.2..+0.6)
  +y (yaw pi/2):   a collision-only (group 3) box at 1 m, then a wall at 2.5 m
  -x (yaw pi):     chair 0 at 1.4 m (centre), tv 3 on the right, chair 1 on the left
  -y (yaw -pi/2):  a pillar 0.28 m away (too near), then a wall 6 m away (too far)
"""

from __future__ import annotations

import ctypes.util
import math
import os
import subprocess
import sys
import textwrap

import mujoco
import numpy as np
import pytest

from mjmultion import catalog
from mjmultion.sim.gl import GLBackendError
from mjmultion.sim.render import CameraPose, Frame, Renderer, intrinsics, vertical_fov_deg

H160 = (160, 120)
EAST, NORTH, WEST, SOUTH = 0.0, math.pi / 2, math.pi, -math.pi / 2


def _box(body, name, center, half, group=0, rgba=(0.7, 0.7, 0.7, 1.0)):
    body.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_BOX, pos=list(center), size=list(half),
                  group=group, rgba=list(rgba))


def room_model() -> mujoco.MjModel:
    spec = mujoco.MjSpec()
    spec.visual.quality.shadowsize = 0
    w = spec.worldbody
    light = w.add_light(pos=[0, 0, 3], dir=[0, 0, -1])
    light.castshadow = False
    _box(w, "struct/wall_east", (2.05, 0, 0.88), (0.05, 4, 3))
    _box(w, "obj/clock/0/face", (1.905, 0.75, 1.28), (0.005, 0.25, 0.2), rgba=(1, 1, 0, 1))  # thin
    _box(w, "obj/bed/0/collision", (0, 1.0, 0.88), (0.3, 0.05, 0.3), group=3)
    _box(w, "struct/wall_north", (0, 2.55, 0.88), (4, 0.05, 3))
    _box(w, "obj/chair/0/seat", (-1.5, 0, 0.88), (0.1, 0.2, 0.2), group=1, rgba=(1, 0, 0, 1))
    _box(w, "obj/chair/0/back", (-1.6, 0, 1.3), (0.05, 0.2, 0.2), group=1, rgba=(1, 0, 0, 1))
    _box(w, "obj/tv/3/screen", (-1.5, 0.8, 0.88), (0.05, 0.3, 0.2), group=1, rgba=(0, 0, 1, 1))
    _box(w, "obj/chair/1/seat", (-1.5, -0.8, 0.88), (0.1, 0.2, 0.2), group=1, rgba=(1, 0, 0, 1))
    _box(w, "struct/pillar", (0, -0.3, 0.88), (0.05, 0.02, 0.05))
    _box(w, "struct/wall_south", (0, -6.05, 0.88), (8, 0.05, 3))
    robot = w.add_body(name="robot", pos=[0, 0, 0.88])
    # Looks along +x (a MuJoCo camera looks along its -z); its own fovy differs from the renderer's.
    robot.add_camera(name="robot/rgbd", xyaxes=[0, -1, 0, 0, 0, 1], fovy=45)
    return spec.compile()


@pytest.fixture(scope="module")
def room():
    model = room_model()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data


@pytest.fixture(scope="module")
def renderer(room):
    with Renderer(room[0]) as r:
        yield r


def look(yaw: float) -> CameraPose:
    return CameraPose(0.0, 0.0, 0.88, yaw=yaw)


ALL = ("rgb", "depth", "labels", "instances")


@pytest.mark.parametrize("size", [H160, (640, 480)])
def test_shapes_dtypes_and_intrinsics(room, size):
    model, data = room
    w, h = size
    with Renderer(model, width=w, height=h) as r:
        frame = r.render(data, look(EAST), passes=ALL)
        assert frame.rgb.shape == (h, w, 3) and frame.rgb.dtype == np.uint8
        assert frame.depth.shape == (h, w) and frame.depth.dtype == np.float32
        assert frame.labels.shape == (h, w) and frame.labels.dtype == np.uint8
        assert frame.instances.shape == (h, w) and frame.instances.dtype == np.int32
        fx, fy, cx, cy = r.intrinsics
        f = (w / 2) / math.tan(math.radians(79.0) / 2)
        assert (fx, fy, cx, cy) == pytest.approx((f, f, w / 2, h / 2))
        assert model.vis.global_.fovy == pytest.approx(vertical_fov_deg(w, h, 79.0))
        assert frame.rgb.std() > 0  # something was drawn


def test_defaults_follow_semexp(renderer):
    assert (renderer.width, renderer.height) == H160
    assert renderer.hfov_deg == 79.0 and renderer.depth_range == (0.5, 5.0)
    assert CameraPose(1.0, 2.0).z == 0.88


def test_depth_is_planar_distance_to_a_facing_wall(renderer, room):
    depth = renderer.render(room[1], look(EAST), passes=("depth",)).depth
    assert depth[60, 80] == pytest.approx(2.0, abs=0.02)
    # Off-centre pixels on the flat wall read the same planar depth (a ray length would be 2.3+).
    for row, col in ((100, 150), (110, 5), (5, 155), (60, 0)):
        assert depth[row, col] == pytest.approx(2.0, abs=0.02), (row, col)


def test_geometry_matches_the_intrinsics(renderer, room):
    """The clock's projected edges sit where the pinhole model puts them (within a pixel)."""
    frame = renderer.render(room[1], look(EAST), passes=("labels",))
    fx, fy, cx, cy = renderer.intrinsics
    clock = frame.labels == catalog.class_id("clock")
    # +y is to the left when looking along +x; the clock spans y 0.5..1.0, z +0.2..+0.6 at x = 1.9.
    u_left, u_right = cx - fx * 1.0 / 1.9, cx - fx * 0.5 / 1.9
    v_top, v_bottom = cy - fy * 0.6 / 1.9, cy - fy * 0.2 / 1.9
    cols = np.flatnonzero(clock[int((v_top + v_bottom) / 2)])
    rows = np.flatnonzero(clock[:, int((u_left + u_right) / 2)])
    assert abs(cols.min() + 0.5 - u_left) <= 1.0 and abs(cols.max() + 0.5 - u_right) <= 1.0
    assert abs(rows.min() + 0.5 - v_top) <= 1.0 and abs(rows.max() + 0.5 - v_bottom) <= 1.0


def test_depth_outside_the_valid_range_reads_zero(renderer, room):
    frame = renderer.render(room[1], look(SOUTH), passes=("depth", "labels"))
    assert frame.depth[60, 80] == 0.0  # the pillar at 0.28 m: nearer than 0.5 m
    assert frame.depth[60, 120] == 0.0  # the wall at 6 m: farther than 5 m
    assert frame.depth[0, 80] == 0.0  # nothing at all
    valid = frame.depth[frame.depth > 0]
    assert valid.size == 0 or (valid.min() >= 0.5 and valid.max() <= 5.0)


def test_labels_and_instances_come_from_names(renderer, room):
    assert renderer.instance_table == {1: ("clock", 0), 2: ("bed", 0), 3: ("chair", 0), 4: ("tv", 3),
                                       5: ("chair", 1)}
    frame = renderer.render(room[1], look(WEST), passes=ALL)
    table = renderer.instance_table
    fx, _, cx, _ = renderer.intrinsics
    for col, cls, inst in ((80, "chair", 0), (round(cx + fx * 0.8 / 1.45), "tv", 3),
                           (round(cx - fx * 0.8 / 1.45), "chair", 1)):
        assert frame.labels[60, col] == catalog.class_id(cls)
        assert table[int(frame.instances[60, col])] == (cls, inst)
    assert frame.labels[5, 5] == 0 and frame.instances[5, 5] == 0  # background
    # Every labelled pixel's instance has that class, and vice versa.
    for iid, (cls, _) in table.items():
        assert (frame.labels[frame.instances == iid] == catalog.class_id(cls)).all()
    assert ((frame.labels == 0) == (frame.instances == 0)).all()
    # Walls (struct/...) are drawn but labelled 0.
    east = renderer.render(room[1], look(EAST), passes=("depth", "labels"))
    assert east.depth[110, 150] > 0 and east.labels[110, 150] == 0


def test_collision_geoms_are_not_drawn(renderer, room):
    frame = renderer.render(room[1], look(NORTH), passes=("depth", "labels"))
    assert frame.depth[60, 80] == pytest.approx(2.5, abs=0.02)  # the wall, not the box at 1 m
    assert not (frame.labels == catalog.class_id("bed")).any()


def test_passes_select_outputs(renderer, room):
    data = room[1]
    frame = renderer.render(data, look(WEST), passes=("depth",))
    assert frame.rgb is None and frame.labels is None and frame.instances is None
    frame = renderer.render(data, look(WEST), passes=("rgb",))
    assert frame.rgb is not None and frame.depth is None
    assert renderer.render(data, look(WEST), passes="labels").labels is not None
    default = renderer.render(data, look(WEST))
    assert default.instances is None
    assert all(x is not None for x in (default.rgb, default.depth, default.labels))
    # Depth and labels do not depend on which other passes were asked for.
    full = renderer.render(data, look(WEST), passes=ALL)
    np.testing.assert_array_equal(full.depth, frame_depth := renderer.render(
        data, look(WEST), passes=("depth",)).depth)
    np.testing.assert_array_equal(full.depth, renderer.render(data, look(WEST), ("rgb", "depth")).depth)
    np.testing.assert_array_equal(full.labels, renderer.render(data, look(WEST), ("labels",)).labels)
    assert frame_depth.max() > 0
    with pytest.raises(ValueError, match="normals"):
        renderer.render(data, look(WEST), passes=("rgb", "normals"))


def test_deterministic_and_no_shared_memory(renderer, room):
    a = renderer.render(room[1], look(WEST), passes=ALL)
    b = renderer.render(room[1], look(WEST), passes=ALL)
    arrays_a = [a.rgb, a.depth, a.labels, a.instances]
    arrays_b = [b.rgb, b.depth, b.labels, b.instances]
    for x, y in zip(arrays_a, arrays_b, strict=True):
        np.testing.assert_array_equal(x, y)
    for x in arrays_a:
        for y in arrays_b:
            assert not np.shares_memory(x, y)
    for i, x in enumerate(arrays_a):
        for y in arrays_a[i + 1:]:
            assert not np.shares_memory(x, y)
    assert isinstance(a, Frame)


def test_named_camera_gets_the_renderers_projection(renderer, room):
    model, data = room
    named = renderer.render(data, "robot/rgbd", passes=("depth", "labels"))
    free = renderer.render(data, look(EAST), passes=("depth", "labels"))
    assert named.depth[60, 80] == pytest.approx(2.0, abs=0.02)
    np.testing.assert_allclose(named.depth, free.depth, atol=1e-3)
    assert (named.labels != free.labels).mean() < 0.005
    assert model.cam_fovy[0] == 45  # the model's camera itself is left alone


def test_bad_arguments_raise(renderer, room):
    model, data = room
    with pytest.raises(ValueError, match="no_such_camera"):
        renderer.render(data, "no_such_camera")
    with pytest.raises(TypeError):
        renderer.render(data, 3)
    with pytest.raises(ValueError, match="pitch"):
        renderer.render(data, CameraPose(0, 0, pitch=2.0))
    for size in ((0, 120), (160, 0), (-1, 120), (100_000, 120), (160, 100_000), (160.0, 120)):
        with pytest.raises(ValueError, match="width|height"):
            Renderer(model, width=size[0], height=size[1])
    with pytest.raises(ValueError, match="hfov"):
        Renderer(model, hfov_deg=180)
    with pytest.raises(ValueError, match="depth_range"):
        Renderer(model, depth_range=(5.0, 0.5))


def test_scenes_with_many_geoms_keep_exact_ids():
    """Past 255 drawn geoms a segmentation colour uses more than its red byte."""
    spec = mujoco.MjSpec()
    w = spec.worldbody
    for i in range(600):  # small tiles on a far wall, drawn before the objects
        _box(w, f"struct/tile{i}", (4.0, -3 + (i % 30) * 0.2, (i // 30) * 0.15), (0.01, 0.09, 0.07))
    _box(w, "obj/vase/7/body", (1.5, 0, 0.88), (0.1, 0.1, 0.1))
    _box(w, "obj/book/2/cover", (1.5, 0.5, 0.88), (0.1, 0.1, 0.1))
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    with Renderer(model) as r:
        frame = r.render(data, look(EAST), passes=("labels", "instances"))
        assert r.scene.ngeom > 300
        assert frame.labels[60, 80] == catalog.class_id("vase")
        assert r.instance_table[int(frame.instances[60, 80])] == ("vase", 7)
        left = round(r.intrinsics[2] - r.intrinsics[0] * 0.5 / 1.4)
        assert r.instance_table[int(frame.instances[60, left])] == ("book", 2)
        assert set(np.unique(frame.labels)) == {0, catalog.class_id("vase"), catalog.class_id("book")}


def test_size_beyond_the_default_offscreen_buffer(room):
    model, data = room
    with Renderer(model, width=800, height=600) as r:
        assert model.vis.global_.offwidth >= 800 and model.vis.global_.offheight >= 600
        frame = r.render(data, look(EAST), passes=("depth",))
        assert frame.depth.shape == (600, 800)
        assert frame.depth[300, 400] == pytest.approx(2.0, abs=0.02)


def test_antialiased_rgb_keeps_exact_depth_and_labels(renderer, room):
    model, data = room
    plain = renderer.render(data, look(WEST), passes=ALL)
    with Renderer(model, antialias=True) as r:
        smooth = r.render(data, look(WEST), passes=ALL)
        rgb_depth = r.render(data, look(WEST), passes=("rgb", "depth"))
    np.testing.assert_array_equal(smooth.labels, plain.labels)
    np.testing.assert_allclose(smooth.depth, plain.depth, atol=1e-4)
    np.testing.assert_allclose(rgb_depth.depth, plain.depth, atol=1e-4)
    assert model.vis.quality.offsamples == 4  # the model keeps its own setting


def test_close_is_idempotent_and_final(room):
    model, data = room
    r = Renderer(model)
    r.close()
    r.close()
    with pytest.raises(RuntimeError, match="close"):
        r.render(data, look(EAST))


def test_intrinsics_helper():
    f = 320 / math.tan(math.radians(39.5))
    assert intrinsics(640, 480, 79.0) == pytest.approx((f, f, 320.0, 240.0))


@pytest.mark.skipif(ctypes.util.find_library("OSMesa") is not None,
                    reason="OSMesa is installed here, so MUJOCO_GL=osmesa would work")
def test_missing_backend_names_the_system_packages():
    # In a subprocess: the main process keeps its EGL context.
    code = textwrap.dedent("""
        import mjmultion, mujoco
        from mjmultion.sim.gl import GLBackendError
        from mjmultion.sim.render import Renderer
        spec = mujoco.MjSpec()
        spec.worldbody.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[1, 0, 0])
        try:
            Renderer(spec.compile())
        except GLBackendError as err:
            print("GLBackendError:", err)
        else:
            print("no error")
    """)
    env = {k: v for k, v in os.environ.items() if k != "PYOPENGL_PLATFORM"}
    env["MUJOCO_GL"] = "osmesa"
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert "GLBackendError:" in out.stdout and "libosmesa6" in out.stdout, out.stdout
    assert isinstance(GLBackendError("x"), RuntimeError)
