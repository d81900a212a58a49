"""The robot and its discrete actions, in real physics: small MjSpec worlds and a shipped apartment."""

from __future__ import annotations

import json
import math
from pathlib import Path

import mujoco
import numpy as np
import pytest

from mjmultion.benchmarks.robot import bench_actions
from mjmultion.geometry import wrap_angle
from mjmultion.robot import (
    CAMERA_HEIGHT,
    CAMERA_NAME,
    FORWARD_STEP,
    ROBOT_RADIUS,
    TURN_ANGLE,
    Action,
    ControllerGains,
    DiffDriveBase,
    attach_robot,
    floor_world,
    load_scene_with_robot,
)
from mjmultion.sim.render import Renderer

ROOT = Path(__file__).resolve().parents[1]
APARTMENT = ROOT / "scenes" / "test" / "Alderbrook.xml"
MAX_TILT = math.radians(5)
CM, DEG = 0.01, math.radians(1)

# The test world: a corridor along +x (inner faces at y = +-0.45) closed by an end wall whose
# face is at x = END, a furniture box south of it, and a table whose top hangs at 0.70-0.75 m.
END = 2.0
WALLS = [((END + 0.05, 0.0, 1.25), (0.05, 0.5, 1.25)),
         ((0.5, 0.5, 1.25), (1.6, 0.05, 1.25)),
         ((0.5, -0.5, 1.25), (1.6, 0.05, 1.25))]
BOX_FACE = -3.0  # the box's north face (y) ...
BOXES = [((0.0, BOX_FACE - 0.3, 0.3), (0.3, 0.3, 0.3)),
         ((5.0, 0.0, 0.725), (0.3, 0.5, 0.025))]  # ... and the table top: its west edge at x = 4.7
TABLE_EDGE = 4.7
LEGS = [((x, y, 0.35), (0.02, 0.02, 0.35)) for x in (4.72, 5.28) for y in (-0.48, 0.48)]


def make(gains: ControllerGains | None = None):
    spec = floor_world(walls=WALLS, boxes=BOXES + LEGS)
    attach_robot(spec)
    model = spec.compile()
    data = mujoco.MjData(model)
    return model, data, DiffDriveBase(model, data, gains)


@pytest.fixture(scope="module")
def world():
    return make()


def run(robot: DiffDriveBase, actions) -> list:
    results = []
    for a in actions:
        res = robot.execute(a)
        assert res.max_tilt < MAX_TILT, f"tilted {math.degrees(res.max_tilt):.1f} deg in {res}"
        assert robot.tilt() < MAX_TILT
        results.append(res)
    return results


def lateral(res, yaw0: float) -> float:
    dx, dy, _ = res.displacement
    return -dx * math.sin(yaw0) + dy * math.cos(yaw0)


# ----- the model -------------------------------------------------------------------------------
def test_names_masses_and_geometry(world):
    model, data, robot = world
    robot.place(-2.0, 0.0, 0.0)
    base = model.body("robot/base").id
    robot_bodies = [b for b in range(model.nbody) if robot._in_robot(b)]
    for b in robot_bodies:
        assert model.body(b).name.startswith("robot/")
    robot_geoms = [g for g in range(model.ngeom) if model.geom_bodyid[g] in robot_bodies]
    for g in robot_geoms:
        name = model.geom(g).name
        assert name.startswith("robot/") and not name.startswith(("obj/", "struct/"))
        assert model.geom_group[g] in (0, 2, 3)
        if model.geom_group[g] == 3:  # collision only: it must collide
            assert model.geom_contype[g] or model.geom_conaffinity[g]
    assert [model.actuator(i).name for i in range(model.nu)] == ["robot/left_wheel", "robot/right_wheel"]
    assert model.jnt_type[model.joint("robot/root").id] == mujoco.mjtJoint.mjJNT_FREE
    mass = model.body_subtreemass[base]
    assert 5.0 <= mass <= 6.0
    assert data.subtree_com[base][2] < 0.15  # a low centre of mass
    chassis = model.geom("robot/chassis")
    assert chassis.size[0] == pytest.approx(ROBOT_RADIUS)
    # The camera: 0.88 m up at the base centre, looking along the base's +x, 79 deg horizontal FOV.
    cam = model.camera(CAMERA_NAME)
    pos, mat = data.cam_xpos[cam.id], data.cam_xmat[cam.id].reshape(3, 3)
    assert pos[2] == pytest.approx(CAMERA_HEIGHT, abs=2e-3)
    # At rest the base leans 0.6 deg back onto its rear caster (lifted 1.5 mm): 9 mm at 0.88 m.
    assert robot.tilt() < math.radians(1)
    assert np.hypot(*(pos[:2] - robot.pose()[:2])) < 0.015
    assert -mat[:, 2] @ np.array([1.0, 0.0, 0.0]) > 0.999  # MuJoCo cameras look along their -z
    assert mat[2, 1] > 0.999  # image up is world up
    vfov = 2 * math.degrees(math.atan(math.tan(math.radians(39.5)) * 3 / 4))
    assert cam.fovy[0] == pytest.approx(vfov, abs=0.05)


def test_wheels_carry_the_weight_and_no_self_contacts(world):
    model, data, robot = world
    robot.place(-2.0, 0.0, 0.7)
    names = [(model.geom(c.geom1).name, model.geom(c.geom2).name) for c in data.contact[:data.ncon]]
    assert all(not (a.startswith("robot/") and b.startswith("robot/")) for a, b in names)
    force = np.zeros(6)
    load = {}
    for i, (a, b) in enumerate(names):
        mujoco.mj_contactForce(model, data, i, force)
        load[b if a == "struct/floor/col" else a] = force[0]
    wheels = load.get("robot/left_wheel", 0) + load.get("robot/right_wheel", 0)
    assert wheels > 0.7 * sum(load.values())
    assert "robot/chassis" not in load  # the chassis clears the floor


def test_camera_sees_no_part_of_the_robot():
    spec = mujoco.MjSpec()  # nothing but the robot: every drawn pixel would be the robot
    spec.worldbody.add_geom(name="struct/floor/col", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[5, 5, 0.1],
                            group=3)
    attach_robot(spec)
    model = spec.compile()
    data = mujoco.MjData(model)
    DiffDriveBase(model, data).place(0.0, 0.0, 0.3)
    # Depth reads 0 where nothing is drawn; the depth range starts at 1 mm so that any part of
    # the robot in front of the lens would read > 0.
    with Renderer(model, 160, 120, depth_range=(0.001, 50.0)) as renderer:
        own = renderer.render(data, CAMERA_NAME, passes=("depth",)).depth
        seen = renderer.render(data, "robot/overview", passes=("depth",)).depth
    assert (own == 0).all(), f"{int((own > 0).sum())} pixels of the robot in its own camera"
    assert (seen > 0).sum() > 100  # the check can fail: from outside, the robot is drawn


# ----- actions ---------------------------------------------------------------------------------
@pytest.mark.parametrize("bad", [1.0, 2.5, float("nan"), True, False, 4, -1, "1", None, np.float32(1)])
def test_bad_actions_raise(world, bad):
    with pytest.raises(ValueError, match="action must be"):
        world[2].execute(bad)


def test_bad_place_raises(world):
    with pytest.raises(ValueError, match="finite"):
        world[2].place(float("nan"), 0.0, 0.0)


def test_stop_moves_nothing(world):
    _, _, robot = world
    robot.place(-2.0, 1.0, 0.4)
    before = robot.pose()
    res = robot.execute(np.int64(0))
    assert res.status == "stopped" and res.physics_steps == 0 and res.distance == 0.0
    assert np.array_equal(robot.pose(), before)


@pytest.mark.parametrize("yaw", [0.0, 1.1, -2.4, math.pi])
def test_forward_on_free_floor(world, yaw):
    _, _, robot = world
    robot.place(-2.0, 1.0, yaw)
    for res in run(robot, [Action.MOVE_FORWARD, np.int32(1)]):
        assert res.status == "reached"
        assert abs(res.distance - FORWARD_STEP) < CM
        assert abs(res.displacement[2]) < DEG
        assert abs(lateral(res, yaw)) < CM
    assert abs(wrap_angle(robot.pose()[2] - yaw)) < DEG


@pytest.mark.parametrize("action,sign", [(2, 1.0), (3, -1.0)])
def test_turns_on_free_floor(world, action, sign):
    _, _, robot = world
    robot.place(-2.0, 1.0, 2.9)
    for res in run(robot, [action] * 3):
        assert res.status == "reached"
        assert abs(res.displacement[2] - sign * TURN_ANGLE) < DEG
        assert math.hypot(*res.displacement[:2]) < CM


def test_twelve_turns_come_back(world):
    _, _, robot = world
    for action in (Action.TURN_LEFT, Action.TURN_RIGHT):
        robot.place(-2.0, 1.0, -0.5)
        start = robot.pose()
        run(robot, [action] * 12)
        end = robot.pose()
        assert abs(wrap_angle(end[2] - start[2])) < math.radians(2)
        assert np.hypot(*(end[:2] - start[:2])) < 2 * CM


def test_corridor_steps(world):
    _, _, robot = world
    robot.place(-0.6, 0.0, 0.0)
    results = run(robot, [Action.MOVE_FORWARD] * 6)  # 1.5 m down a 0.9 m wide corridor
    for res in results:
        assert res.status == "reached" and abs(res.distance - FORWARD_STEP) < CM
    assert robot.pose()[0] == pytest.approx(-0.6 + 6 * FORWARD_STEP, abs=3 * CM)
    assert abs(robot.pose()[1]) < 2 * CM


@pytest.mark.parametrize("y,yaw", [(0.0, 0.0), (0.1, 0.35), (-0.15, -0.6)])
def test_wall_stops_the_base(world, y, yaw):
    _, _, robot = world
    robot.place(END - 0.9, y, yaw)
    results = run(robot, [Action.MOVE_FORWARD] * 10)  # far more than the way to the wall
    statuses = [r.status for r in results]
    assert "blocked" in statuses and statuses[-1] == "blocked"
    assert all(r.physics_steps < 0.4 / robot.dt for r in results[statuses.index("blocked") + 1:])
    x = robot.pose()[0]
    assert END - x >= ROBOT_RADIUS - CM  # no more than 1 cm into the wall
    assert x < END  # and never through it


def test_many_pushes_never_tunnel(world):
    _, _, robot = world
    robot.place(END - 0.3, 0.0, 0.0)
    for res in run(robot, [Action.MOVE_FORWARD] * 25):
        assert END - robot.pose()[0] >= ROBOT_RADIUS - CM
        assert res.status == "blocked"


def test_furniture_box_stops_the_base(world):
    _, _, robot = world
    robot.place(0.05, BOX_FACE + 0.8, -math.pi / 2)
    results = run(robot, [Action.MOVE_FORWARD] * 6)
    assert results[0].status == "reached" and results[-1].status == "blocked"
    assert robot.pose()[1] - BOX_FACE >= ROBOT_RADIUS - CM


def test_table_top_stops_the_disk_and_lets_it_turn_away(world):
    _, _, robot = world
    robot.place(TABLE_EDGE - 0.8, 0.0, 0.0)  # heading between the legs, under the top's edge
    results = run(robot, [Action.MOVE_FORWARD] * 5)
    assert results[-1].status == "blocked"
    x = robot.pose()[0]
    assert ROBOT_RADIUS - CM <= TABLE_EDGE - x <= ROBOT_RADIUS + 2 * CM
    run(robot, [Action.TURN_LEFT] * 3)  # now along the table's edge: free to go
    res = run(robot, [Action.MOVE_FORWARD])[0]
    assert res.status == "reached" and abs(res.distance - FORWARD_STEP) < CM
    assert robot.free_distance(x, 0.0, 0.0, FORWARD_STEP) < 0.02


def test_timeout():
    _, _, robot = make(ControllerGains(timeout_s=0.1))
    robot.place(0.0, 0.0, 0.0)
    res = robot.execute(Action.MOVE_FORWARD)
    assert res.status == "timeout" and res.physics_steps < 0.2 / robot.dt


def test_odometry_follows_ground_truth(world):
    _, _, robot = world
    robot.place(-3.0, 2.0, 0.2)
    assert np.allclose(robot.odometry(), robot.pose())
    run(robot, [1, 2, 1, 1, 3, 1, 2, 2, 1, 3, 1])
    gt, odo = robot.pose(), robot.odometry()
    assert np.hypot(*(gt[:2] - odo[:2])) < 2 * CM
    assert abs(wrap_angle(gt[2] - odo[2])) < math.radians(2)
    assert not np.array_equal(gt, odo)  # dead reckoning, not a copy of the truth


def test_deterministic():
    actions = [1, 2, 1, 3, 3, 1, 1, 2]
    model, data, robot = make()
    traces = []
    for _ in range(2):  # the same data twice, then a fresh one
        robot.place(END - 0.8, 0.1, 0.3)
        traces.append([robot.execute(a).physics_steps for a in actions] + robot.pose().tolist())
    _, _, fresh = make()
    fresh.place(END - 0.8, 0.1, 0.3)
    traces.append([fresh.execute(a).physics_steps for a in actions] + fresh.pose().tolist())
    assert traces[0] == traces[1] == traces[2]


# ----- a shipped apartment ---------------------------------------------------------------------
def _free_spot(meta: dict, clearance: float) -> tuple[float, float]:
    """The point on a 10 cm lattice farthest from every object footprint and wall box."""
    rects = []
    for o in meta["objects"]:
        if o["position"][2] > 0.5:  # on a table: its table is a footprint already
            continue
        rects.append((o["position"][0], o["position"][1], o["yaw"], o["size"][0] / 2, o["size"][1] / 2))
    for poly in meta["walls"]:
        p = np.array(poly)
        lo, hi = p.min(axis=0), p.max(axis=0)
        rects.append(((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, 0.0, (hi[0] - lo[0]) / 2, (hi[1] - lo[1]) / 2))
    xmin, ymin, xmax, ymax = meta["bounds"]
    xs, ys = np.meshgrid(np.arange(xmin, xmax, 0.1), np.arange(ymin, ymax, 0.1))
    best = np.full(xs.shape, np.inf)
    for cx, cy, yaw, hx, hy in rects:
        dx, dy = xs - cx, ys - cy
        lx = np.abs(dx * math.cos(yaw) + dy * math.sin(yaw)) - hx
        ly = np.abs(-dx * math.sin(yaw) + dy * math.cos(yaw)) - hy
        best = np.minimum(best, np.hypot(np.maximum(lx, 0), np.maximum(ly, 0)))
    i = np.unravel_index(np.argmax(best), best.shape)
    assert best[i] >= clearance, f"no spot with {clearance} m of clearance"
    return float(xs[i]), float(ys[i])


def test_actions_in_a_shipped_apartment():
    model = load_scene_with_robot(APARTMENT)  # its compile time is measured by tools/bench.py
    data = mujoco.MjData(model)
    robot = DiffDriveBase(model, data)
    x, y = _free_spot(json.loads(APARTMENT.with_suffix(".json").read_text()), clearance=0.9)
    robot.place(x, y, 0.4)
    for res in run(robot, [1, 2, 1, 3, 3, 1, 2]):
        assert res.status == "reached"
        if res.action == Action.MOVE_FORWARD:
            assert abs(res.distance - FORWARD_STEP) < CM and abs(res.displacement[2]) < DEG
        else:
            assert abs(abs(res.displacement[2]) - TURN_ANGLE) < DEG
    gt, odo = robot.pose(), robot.odometry()
    assert np.hypot(*(gt[:2] - odo[:2])) < 2 * CM


def test_apartment_wall_blocks():
    model = load_scene_with_robot(APARTMENT)
    data = mujoco.MjData(model)
    robot = DiffDriveBase(model, data)
    meta = json.loads(APARTMENT.with_suffix(".json").read_text())
    x, y = _free_spot(meta, clearance=0.9)
    ymax = meta["bounds"][3]  # the outer wall at the top: its face is 0.05 m inside the bound
    robot.place(x, y, math.pi / 2)
    n = int((ymax - y) / FORWARD_STEP) + 4
    results = run(robot, [Action.MOVE_FORWARD] * n)
    assert results[-1].status == "blocked"
    assert (ymax - 0.05) - robot.pose()[1] >= ROBOT_RADIUS - CM


def test_bench_actions_reports_milliseconds():
    out = bench_actions(repeats=12)
    assert {"forward_action_ms", "turn_action_ms", "physics_step_us"} <= out.keys()
    assert 0 < out["forward_action_ms"] < 50 and 0 < out["turn_action_ms"] < 50  # loose: shared CPUs


def test_free_distance_sweeps_the_disk_against_hanging_geoms():
    spec = floor_world()
    for name, kind, pos, size in (("obj/lamp/0/col", mujoco.mjtGeom.mjGEOM_CYLINDER, (1.0, 0.0, 0.6), (0.2, 0.1, 0)),
                                  ("obj/shelf/0/col", mujoco.mjtGeom.mjGEOM_BOX, (0.0, 1.0, 0.5), (0.3, 0.1, 0.02)),
                                  ("obj/high/0/col", mujoco.mjtGeom.mjGEOM_BOX, (-1.0, 0.0, 1.5), (0.3, 0.3, 0.3))):
        spec.worldbody.add_geom(name=name, type=kind, pos=list(pos), size=list(size), group=3)
    attach_robot(spec)
    model = spec.compile()
    robot = DiffDriveBase(model, mujoco.MjData(model))
    assert robot.free_distance(0.0, 0.0, 0.0, 1.0) == pytest.approx(1.0 - 0.2 - ROBOT_RADIUS, abs=0.003)
    assert robot.free_distance(0.0, 0.0, math.pi / 2, 1.0) == pytest.approx(0.9 - ROBOT_RADIUS, abs=0.003)
    assert robot.free_distance(0.0, 0.0, math.pi, 1.0) == 1.0  # above the mast: the robot passes under
    assert robot.free_distance(0.0, 0.0, -math.pi / 2, 1.0) == 1.0
