"""SemExp's FMM local policy on hand-made maps with a kinematic robot, and once on a shipped apartment."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mjmultion.benchmarks.planning import full_map_grid, reveal
from mjmultion.geometry import GridSpec, wrap_angle
from mjmultion.planning import FMMPlanner, PlannerConfig, disk, march

RES = 0.05
FORWARD, TURN, RADIUS = 0.25, math.radians(30), 0.18


class KinematicRobot:
    """0.25 m forwards (none at all when the 0.18 m disk would touch an obstacle cell on the way), 30 deg turns."""

    def __init__(self, world: np.ndarray, grid: GridSpec, pose):
        self.world, self.grid = world, grid
        self.pose = np.array(pose, dtype=np.float64)
        self.stalls = 0
        self.trail = [self.pose.copy()]

    def blocked(self, x: float, y: float) -> bool:
        row, col = self.grid.to_cell(x, y)
        rr, cc = np.mgrid[int(row) - 5:int(row) + 6, int(col) - 5:int(col) + 6]
        inside = self.grid.contains(rr, cc)
        if not inside.all():
            return True
        cx, cy = self.grid.to_world(rr, cc)
        near = np.hypot(cx - x, cy - y) <= RADIUS
        return bool(self.world[rr[near], cc[near]].any())

    def step(self, action: int) -> np.ndarray:
        x, y, yaw = self.pose
        d = np.zeros(3)
        if action == 1:
            nx, ny = x + FORWARD * math.cos(yaw), y + FORWARD * math.sin(yaw)
            if any(self.blocked(x + f * (nx - x), y + f * (ny - y)) for f in np.linspace(0.1, 1.0, 10)):
                self.stalls += 1
            else:
                d[:2] = nx - x, ny - y
        elif action in (2, 3):
            d[2] = TURN if action == 2 else -TURN
        self.pose = np.array([x + d[0], y + d[1], wrap_angle(yaw + d[2])])
        self.trail.append(self.pose.copy())
        return d


def room(rows: int, cols: int) -> tuple[GridSpec, np.ndarray]:
    grid = GridSpec(0.0, 0.0, rows, cols, RES)
    world = np.zeros(grid.shape, dtype=bool)
    world[:2], world[-2:], world[:, :2], world[:, -2:] = True, True, True, True
    return grid, world


def cell_of(grid: GridSpec, x: float, y: float) -> tuple[int, int]:
    r, c = grid.to_cell(x, y)
    return int(r), int(c)


def drive(planner, robot, known, goal, max_steps=300, stop_at_goal=True, explored=None):
    """Run planner + robot until stop (or max_steps); the list of PlanResults."""
    results, last, disp = [], None, None
    for _ in range(max_steps):
        res = planner.act(known, robot.pose, goal, explored=explored, last_action=last,
                          last_displacement=disp, stop_at_goal=stop_at_goal)
        results.append(res)
        assert res.action != 0 or res.reached
        if res.action == 0:
            break
        disp, last = robot.step(res.action), res.action
    return results


def fresh(grid, **kw) -> FMMPlanner:
    p = FMMPlanner(PlannerConfig(**kw))
    p.reset(grid)
    return p


@pytest.mark.parametrize("bearing_deg, slack", [(0, 1), (30, 3), (-60, 3), (45, 12)])
def test_empty_room_goal_is_reached_in_close_to_the_optimal_number_of_steps(bearing_deg, slack):
    grid, world = room(140, 140)
    b = math.radians(bearing_deg)
    start = (3.5 - 2.5 * math.cos(b), 3.5 - 2.5 * math.sin(b), 0.0)
    goal = cell_of(grid, 3.5 + 2.0 * math.cos(b), 3.5 + 2.0 * math.sin(b))
    robot = KinematicRobot(world, grid, start)
    results = drive(fresh(grid), robot, world, goal)
    assert results[-1].action == 0 and results[-1].reached
    gx, gy = grid.to_world(*goal)
    # Reached: within stop_cells of the goal dilated by goal_dilation (0.75 m): the optimum is the
    # turns to face the goal and ceil((d - 0.75) / 0.25) forwards. A 45 deg bearing lies between two
    # 30 deg headings: SemExp's 15 deg threshold then zig-zags (a turn every 2-3 forwards); on the
    # others the ring's cells (about 11 deg apart) now and then call for a correcting turn.
    turns = math.ceil((abs(bearing_deg) - 15) / 30) if abs(bearing_deg) > 15 else 0
    optimum = turns + math.ceil((math.hypot(gx - start[0], gy - start[1]) - 0.75) / FORWARD)
    steps = len(results) - 1
    assert optimum - 1 <= steps <= optimum + slack, (steps, optimum)
    assert robot.stalls == 0
    assert math.hypot(robot.pose[0] - gx, robot.pose[1] - gy) < 0.8


def test_goes_around_a_wall_through_the_door():
    grid, world = room(120, 160)
    world[:, 79:81] = True
    world[90:106, 79:81] = False  # a 0.8 m door at y = 4.5 .. 5.3
    robot = KinematicRobot(world, grid, (1.0, 1.0, 0.0))
    goal = cell_of(grid, 7.0, 1.0)
    results = drive(fresh(grid), robot, world, goal)
    assert results[-1].action == 0
    trail = np.array(robot.trail)
    crossing = np.flatnonzero(np.diff(np.sign(trail[:, 0] - 4.0)) != 0)
    assert len(crossing) >= 1 and all(4.5 <= trail[i, 1] <= 5.3 for i in crossing)
    assert robot.stalls <= 2  # the 0.15 m dilation is optimistic for a 0.18 m robot in a 0.8 m door (SemExp's)
    assert results[0].distance > 8.0  # the planned path is the detour through the door, not the 6 m line


def test_an_obstacle_missing_from_the_map_is_passed_thanks_to_collision_marks():
    grid, world = room(120, 120)
    known = world.copy()
    world[30:90, 58:64] = True  # a 3 m x 0.3 m block straight between start and goal, not on the map
    robot = KinematicRobot(world, grid, (1.5, 3.0, 0.0))
    planner = fresh(grid)
    results = drive(planner, robot, known, cell_of(grid, 4.6, 3.0), max_steps=400)
    assert results[-1].action == 0, f"not reached after {len(results)} steps"
    assert robot.stalls >= 1 and planner.collisions.any()
    assert planner.collisions[24:96, 50:66].sum() == planner.collisions.sum()  # marks lie along the block


def test_collision_marks_follow_semexp_and_widen_with_repeated_stalls():
    grid, world = room(80, 80)
    planner = fresh(grid)
    pose, goal = (2.025, 2.025, 0.0), (40, 70)  # a cell centre
    planner.act(world, pose, goal)
    planner.act(world, pose, goal, last_action=1, last_displacement=[0.0, 0.0, 0.0])
    r, c = cell_of(grid, 2.025, 2.025)
    marks = np.argwhere(planner.collisions)
    assert sorted(set(marks[:, 1] - c)) == [4, 5]  # 2 cells deep from 4 cells ahead
    assert sorted(set(marks[:, 0] - r)) == [-1, 0, 1]  # 3 wide after a first stall
    planner.act(world, pose, goal, last_action=2, last_displacement=[0.0, 0.0, TURN])  # a turn changes nothing
    assert planner.collisions.sum() == len(marks)
    planner.act(world, pose, goal, last_action=1, last_displacement=[0.0, 0.0, 0.0])
    assert sorted(set(np.argwhere(planner.collisions)[:, 0] - r)) == [-2, -1, 0, 1, 2]  # then 5 wide
    planner.act(world, pose, goal, last_action=1, last_displacement=[0.0, 0.0, 0.0])
    assert sorted(set(np.argwhere(planner.collisions)[:, 1] - c)) == [3, 4, 5, 6]  # then 4 deep from 3 ahead
    # A forward that moved 0.25 m marks nothing; one that stopped short after 0.1 m marks a 1-cell strip.
    p2 = fresh(grid)
    p2.act(world, (2.275, 2.025, 0.0), goal, last_action=1, last_displacement=[0.25, 0.0, 0.0])
    assert not p2.collisions.any()
    p2.act(world, (2.375, 2.025, 0.0), goal, last_action=1, last_displacement=[0.10, 0.0, 0.0])
    assert len(np.argwhere(p2.collisions)) == 2
    p2.reset(grid)
    assert not p2.collisions.any()


def test_turns_towards_a_goal_behind_it():
    grid, world = room(100, 100)
    robot = KinematicRobot(world, grid, (3.0, 2.5, 0.0))
    planner = fresh(grid)
    goal = cell_of(grid, 0.8, 2.6)  # behind, slightly to the left
    results = drive(planner, robot, world, goal, max_steps=30)
    actions = [r.action for r in results]
    first_forward = actions.index(1)
    assert actions[0] == 2 and set(actions[:first_forward]) == {2}  # turns one way, left (CCW error)
    assert first_forward in (5, 6)  # 150-180 deg in 30 deg turns
    assert results[-1].action == 0


def test_a_heading_midway_between_two_turns_moves_forward_instead_of_swinging():
    """A goal just over 15 deg off both headings 30 deg apart: SemExp's rule would swing forever."""
    grid, world = room(100, 100)
    planner = fresh(grid)
    x, y = 2.525, 2.525  # a cell centre
    goal = cell_of(grid, x, y + 2.0)  # straight north (90 deg)
    yaw_right_of_it = math.radians(90 - 15.5)
    first = planner.act(world, (x, y, yaw_right_of_it), goal)
    assert first.action == 2  # 15.5 deg to the left: turn left
    back = planner.act(world, (x, y, yaw_right_of_it + math.radians(30)), goal, last_action=2,
                       last_displacement=[0.0, 0.0, math.radians(30)])
    assert back.action == 1  # 14.5 deg the other way is within 15: forward anyway
    swung = planner.act(world, (x, y, yaw_right_of_it + math.radians(31)), goal, last_action=2,
                        last_displacement=[0.0, 0.0, math.radians(31)])
    assert swung.action == 1  # 15.5 deg to the right after a left turn: forward, not back
    assert planner.act(world, (x, y, yaw_right_of_it + math.radians(31)), goal).action == 3  # no turn before


def test_stops_only_when_told_to_and_within_stop_cells():
    grid, world = room(100, 100)
    goal = cell_of(grid, 2.5, 2.5)
    near, far = (2.5 + 0.65, 2.5, math.pi), (4.5, 2.5, math.pi)
    p = fresh(grid)
    r = p.act(world, near, goal, stop_at_goal=True)
    assert r.reached and r.action == 0 and r.distance < 0.25
    r = p.act(world, near, goal, stop_at_goal=False)
    assert r.reached and r.action == 1  # drives on towards the goal cell
    r = p.act(world, far, goal, stop_at_goal=True)
    assert not r.reached and r.action == 1 and r.distance == pytest.approx(2.0 - 0.5 - 0.05, abs=0.1)
    # Without stopping the robot keeps moving onto the goal cell and around it, never stops.
    robot = KinematicRobot(world, grid, far)
    results = drive(fresh(grid), robot, world, goal, max_steps=30, stop_at_goal=False)
    assert all(r.action != 0 for r in results)
    assert min(math.hypot(p[0] - 2.5, p[1] - 2.5) for p in robot.trail) < 0.2


def test_an_unreachable_goal_gives_distance_inf_and_heads_to_the_nearest_reachable_cell():
    grid, world = room(120, 120)
    world[40:44, 40:80] = world[76:80, 40:80] = world[40:80, 40:44] = world[40:80, 76:80] = True  # a closed box
    robot = KinematicRobot(world, grid, (0.6, 0.6, 0.0))
    planner = fresh(grid)
    goal = np.zeros(grid.shape, dtype=bool)
    goal[58:62, 58:62] = True
    results = drive(planner, robot, world, goal, max_steps=60)
    assert all(math.isinf(r.distance) and not r.reached and r.action in (1, 2, 3) for r in results)
    assert results[0].mode == "nearest"
    # it got to the box's wall (its centre is 3 m away, its side 1 m); then, given up, it turns away
    assert min(math.hypot(p[0] - 3.0, p[1] - 3.0) for p in robot.trail) < 1.5
    # A goal in a region shut off by unexplored-is-obstacle planning, and free when unexplored is free.
    explored = np.zeros(grid.shape, dtype=bool)
    explored[:, :50] = True
    open_goal = cell_of(grid, 5.0, 1.0)
    assert math.isinf(fresh(grid, unexplored_traversible=False).act(world, (0.6, 0.6, 0.0), open_goal,
                                                                    explored=explored).distance)
    assert math.isfinite(fresh(grid).act(world, (0.6, 0.6, 0.0), open_goal, explored=explored).distance)


def test_crops_give_the_same_action_as_planning_on_the_whole_map():
    rng = np.random.default_rng(3)
    grid, world = room(300, 300)
    for _ in range(40):  # furniture-sized boxes
        r, c = rng.integers(10, 280), rng.integers(10, 280)
        world[r:r + rng.integers(6, 20), c:c + rng.integers(6, 20)] = True
    ok = 0
    for _ in range(60):
        r0, c0 = rng.integers(20, 280, size=2)
        r1, c1 = np.clip([r0, c0] + rng.integers(-70, 71, size=2), 5, 294)
        if world[r0 - 5:r0 + 6, c0 - 5:c0 + 6].any() or world[r1, c1]:
            continue
        x, y = grid.to_world(r0, c0)
        pose = (float(x), float(y), float(rng.uniform(-math.pi, math.pi)))
        crop, whole = fresh(grid), fresh(grid, crop_margin=10_000)
        a = crop.act(world, pose, (int(r1), int(c1)))
        b = whole.act(world, pose, (int(r1), int(c1)))
        assert (a.action, a.short_term_goal, a.reached, a.mode) == (b.action, b.short_term_goal, b.reached, b.mode)
        assert a.distance == pytest.approx(b.distance, abs=1e-9)
        if a.mode == "crop":  # the crop spans at most 70 + 2 * (10 + 40) cells a side, the whole map 300
            box = crop._fields["crop"].box
            assert box[1] - box[0] <= 171 and box[3] - box[2] <= 171
            ok += 1
    assert ok >= 15


def test_reused_fields_decide_exactly_as_marching_every_step_while_the_map_is_revealed():
    grid, world = room(160, 200)
    world[:, 99:101] = True
    world[110:130, 99:101] = False
    world[40:60, 40:55] = True
    world[60:80, 140:150] = True
    grid_known = np.zeros_like(world)
    robot = KinematicRobot(world, grid, (1.0, 1.0, 0.5))
    a, b = fresh(grid), fresh(grid, reuse_fields=False)
    goal = cell_of(grid, 8.5, 1.5)
    last, disp, reused, reused_changed = None, None, 0, 0
    for _ in range(150):
        before = grid_known.copy()
        reveal(grid_known, world, grid, robot.pose)
        ra = a.act(grid_known, robot.pose, goal, last_action=last, last_displacement=disp, stop_at_goal=True)
        rb = b.act(grid_known, robot.pose, goal, last_action=last, last_displacement=disp, stop_at_goal=True)
        assert (ra.action, ra.short_term_goal, ra.reached, ra.mode) == (rb.action, rb.short_term_goal, rb.reached,
                                                                         rb.mode)
        reused += not ra.replanned
        reused_changed += not ra.replanned and not np.array_equal(before, grid_known)
        if ra.action == 0:
            break
        disp, last = robot.step(ra.action), ra.action
    assert ra.action == 0
    assert reused >= 10 and reused_changed >= 3  # the cache did serve, also while the map changed
    # An unchanged map and goal: no new march at all.
    assert not a.act(grid_known, robot.pose, goal, stop_at_goal=True).replanned


def test_a_march_below_a_limit_gives_the_whole_march_values_there():
    rng = np.random.default_rng(5)
    grid, world = room(240, 260)
    for _ in range(50):
        r, c = rng.integers(5, 230), rng.integers(5, 250)
        world[r:r + rng.integers(3, 30), c:c + rng.integers(3, 30)] = True
    domain = ~world
    for limit in (7.5, 40.0, 120.0):
        src = np.zeros_like(world)
        r, c = rng.integers(60, 180, size=2)
        src[r:r + 4, c:c + 9] = True
        whole, band = march(src, domain), march(src, domain, limit)
        below = whole < limit
        assert below.sum() > 20 and np.isfinite(whole[~below]).any()
        assert np.array_equal(band[below], whole[below])  # the very same numbers
        assert np.isinf(band[~below]).all()


def test_banded_fields_decide_exactly_as_whole_marches_also_round_a_long_detour():
    grid, world = room(160, 240)
    world[:, 119:121] = True
    world[130:156, 119:121] = False  # the only door, at the far end: twice the straight distance and more
    world[80:100, 60:75] = True
    known = np.zeros_like(world)
    robot = KinematicRobot(world, grid, (2.0, 2.0, 0.0))
    a, b = fresh(grid), fresh(grid)
    b._band = lambda sources, robot, last: math.inf  # every march over the whole field
    goal = cell_of(grid, 9.0, 2.0)
    last, disp, banded = None, None, 0
    for _ in range(400):
        reveal(known, world, grid, robot.pose)
        ra = a.act(known, robot.pose, goal, last_action=last, last_displacement=disp, stop_at_goal=True)
        rb = b.act(known, robot.pose, goal, last_action=last, last_displacement=disp, stop_at_goal=True)
        assert (ra.action, ra.short_term_goal, ra.reached, ra.mode, ra.distance) == \
            (rb.action, rb.short_term_goal, rb.reached, rb.mode, rb.distance)
        banded += any(math.isfinite(f.limit) for f in a._fields.values())
        if ra.action == 0:
            break
        disp, last = robot.step(ra.action), ra.action
    assert ra.action == 0 and banded > 50


def test_march_counts_cells_from_the_goal_cells_and_stops_at_walls():
    goal = np.zeros((5, 7), dtype=bool)
    goal[2, 1] = True
    domain = np.ones_like(goal)
    domain[:, 4] = False
    d = march(goal, domain)
    assert d[2, 1] == 0 and d[2, 2] == pytest.approx(1.0) and d[2, 3] == pytest.approx(2.0)
    assert np.isinf(d[:, 4:]).all()
    assert np.isinf(march(np.zeros_like(goal), domain)).all()


def test_bad_input_raises_clear_errors():
    grid, world = room(60, 60)
    p = FMMPlanner()
    with pytest.raises(ValueError, match="reset"):
        p.act(world, (1.0, 1.0, 0.0), (30, 30))
    p.reset(grid)
    with pytest.raises(ValueError, match="shape"):
        p.act(world[:, :-1], (1.0, 1.0, 0.0), (30, 30))
    with pytest.raises(ValueError, match="outside the grid"):
        p.act(world, (5.0, 1.0, 0.0), (30, 30))
    with pytest.raises(ValueError, match="pose"):
        p.act(world, (1.0, float("nan"), 0.0), (30, 30))
    with pytest.raises(ValueError, match="pose"):
        p.act(world, (1.0, 1.0), (30, 30))
    with pytest.raises(ValueError, match="empty"):
        p.act(world, (1.0, 1.0, 0.0), np.zeros(grid.shape, dtype=bool))
    with pytest.raises(ValueError, match="outside the grid"):
        p.act(world, (1.0, 1.0, 0.0), (30, 60))
    with pytest.raises(ValueError, match="goal"):
        p.act(world, (1.0, 1.0, 0.0), (30.5, 20))
    with pytest.raises(ValueError, match="shape"):
        p.act(world, (1.0, 1.0, 0.0), np.zeros((3, 3), dtype=bool))
    with pytest.raises(ValueError, match="explored"):
        p.act(world, (1.0, 1.0, 0.0), (30, 30), explored=np.ones((2, 2), dtype=bool))
    with pytest.raises(ValueError, match="last_action"):
        p.act(world, (1.0, 1.0, 0.0), (30, 30), last_action=7)
    with pytest.raises(ValueError, match="last_displacement"):
        p.act(world, (1.0, 1.0, 0.0), (30, 30), last_action=1, last_displacement=[0.0, float("inf"), 0.0])
    with pytest.raises(ValueError, match="GridSpec"):
        p.reset((60, 60))
    for bad in ({"step_cells": 0}, {"crop_margin": 3}, {"obstacle_dilation": -1}, {"goal_dilation": 2.5},
                {"collision_threshold": -0.1}):
        with pytest.raises(ValueError, match=next(iter(bad))):
            PlannerConfig(**bad)
    assert disk(3).sum() == 29  # skimage.morphology.disk(3)


def test_full_map_grid_embeds_a_scene_grid_cell_aligned():
    big, r_off, c_off = full_map_grid(GridSpec(-0.25, -0.25, 98, 230), cells=480)
    assert big.shape == (480, 480)
    x, y = big.to_world(r_off, c_off)
    assert (float(x), float(y)) == pytest.approx((-0.225, -0.225))


def test_drives_the_real_robot_to_a_target_class_on_the_ground_truth_map():
    import mjmultion
    from mjmultion.scene.scene import load_scene
    from mjmultion.task.geodesics import scene_geodesics

    env = mjmultion.load("Alderbrook", k=2, episode=0, width=32, height=24)
    try:
        geo = scene_geodesics(load_scene("Alderbrook", "test"))
        ts = env.reset()
        target = env.episode_stats()["targets"][0]
        planner = FMMPlanner()
        planner.reset(geo.grid)
        goal, last = geo.class_region(target), None
        for _ in range(150):
            if target in env.episode_stats()["found_steps"]:
                break
            obs = ts.observation
            res = planner.act(geo.obstacles, obs["pose"], goal, last_action=last,
                              last_displacement=obs["displacement"])
            ts, last = env.step(res.action), res.action
        stats = env.episode_stats()
        assert target in stats["found_steps"], stats
        assert stats["found_steps"][target] <= 60
    finally:
        env.close()


def test_a_push_that_stalls_at_the_nearest_cell_to_an_unreachable_goal_gives_it_up():
    grid, world = room(120, 120)
    world[40:44, 40:80] = world[76:80, 40:80] = world[40:80, 40:44] = world[40:80, 76:80] = True  # a closed box
    robot = KinematicRobot(world, grid, (0.6, 0.6, 0.0))
    goal = np.zeros(grid.shape, dtype=bool)
    goal[58:62, 58:62] = True
    results = drive(fresh(grid), robot, world, goal, max_steps=60)
    gave_up = [i for i, r in enumerate(results) if r.gave_up]
    assert gave_up, "the robot kept pushing at the box's wall"
    first = results[gave_up[0]]
    assert first.action == 2 and first.mode == "nearest" and math.isinf(first.distance)
    assert robot.stalls >= 1 and results[gave_up[0] - 1].action == 1  # it gave up right after a failed push
    assert not any(r.gave_up for r in results[:gave_up[0]])


def test_a_gap_the_dilation_closes_is_tried_before_the_goal_is_given_up():
    grid, world = room(100, 100)
    world[:, 49:51] = True  # a wall at x = 2.45 .. 2.55 with a 0.5 m opening at y = 2.25 .. 2.75
    world[45:55, 49:51] = False
    mapped = world.copy()
    mapped[45:47, 49:51] = mapped[53:55, 49:51] = True  # mapped 0.1 m fatter each side: 0.3 m, which
    #                                                       the 3-cell dilation closes and 1 cell does not
    robot = KinematicRobot(world, grid, (1.5, 1.5, 0.0))
    goal = np.zeros(grid.shape, dtype=bool)
    goal[48:52, 70:74] = True  # beyond the wall
    results = drive(fresh(grid), robot, mapped, goal, max_steps=120)
    assert any(r.mode == "nearest" for r in results)  # out of reach on the dilated map at first
    assert results[-1].reached and not any(r.gave_up for r in results)  # through the opening it fits


def test_a_gap_given_up_on_stays_closed_even_over_cells_driven_over():
    grid, world = room(100, 100)
    world[:, 49:51] = True  # a wall at x = 2.45 .. 2.55 with a 0.5 m gap at y = 2.25 .. 2.75
    world[45:55, 49:51] = False
    planner, pose = fresh(grid), (2.0, 2.5, 0.0)
    robot = KinematicRobot(world, grid, pose)
    for _ in range(4):  # drive through the gap and back: the cells driven over are traversible
        disp = robot.step(1)
        planner.act(world, robot.pose, cell_of(grid, 4.0, 2.5), last_action=1, last_displacement=disp)
    assert robot.pose[0] > 2.9
    far_side = np.zeros(grid.shape, dtype=bool)
    far_side[:, 60:] = True
    back = (2.0, 2.5, 0.0)
    assert (planner.reachable(world, back) & far_side).any()
    planner.block_ahead((2.0, 2.5, 0.0))  # facing the gap from the near side: closed for the episode
    assert not (planner.reachable(world, back) & far_side).any()
    assert math.isinf(planner.act(world, back, cell_of(grid, 4.0, 2.5)).distance)
    planner.forget("collisions")
    assert not (planner.reachable(world, back) & far_side).any()  # the gap stays closed
    planner.forget("blocked")
    assert (planner.reachable(world, back) & far_side).any()
    with pytest.raises(ValueError, match="marks is"):
        planner.forget("everything")
