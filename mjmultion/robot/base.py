"""The differential-drive base and the task's four discrete actions, executed in physics.

Each action is a closed-loop manoeuvre on the measured (ground-truth) base pose, run at the
physics rate (250 Hz): a speed profile that brakes in time (``min(v_max, sqrt(2 b e), kp e)``
of the remaining error e), a ramp (the commanded speed changes by at most ``accel * dt``
per step), a velocity term that adds ``kv * (command - measured speed)``, heading hold
while driving and position hold while turning, then a settle phase with the wheels braked.
The wheel speeds go to the two velocity servos; the wheels touch the floor and can slip.

An action ends when it is reached, when the base stalls (it was told to move but has not
progressed over the last `stall_s` seconds: a wall or a piece of furniture), or at a
time-out. The mast and camera are not colliders (a tall lever would tip the base): instead,
before a forward step the 0.18 m disk is swept along the path against the collision geoms
that hang above the chassis (table tops), and the step is cut short before it touches them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from mjmultion.actions import FORWARD_STEP, TURN_ANGLE, Action, check_action  # noqa: F401 - re-exported
from mjmultion.camera import DEFAULT_CAMERA
from mjmultion.geometry import wrap_angle
from mjmultion.robot.model import CAMERA, PREFIX

ROBOT_RADIUS = 0.18  # m, LoCoBot footprint (SemExp's agent radius)
CAMERA_HEIGHT = DEFAULT_CAMERA.camera_height  # m above the floor, at the base centre, looking along +x
CAMERA_NAME = PREFIX + CAMERA
CHASSIS_TOP = 0.105  # m: the chassis collides from 0.015 m up to here
BODY_TOP = 0.92  # m: the mast and camera head reach this high (not colliders)


@dataclass(frozen=True)
class ActionResult:
    action: int
    status: str  # "reached" | "blocked" | "timeout" | "stopped"
    displacement: tuple[float, float, float]  # (dx, dy, dyaw) in the world frame, dyaw wrapped
    distance: float  # signed distance along the heading at the action's start
    physics_steps: int
    max_tilt: float = 0.0  # radians, the largest tilt seen during the action


@dataclass(frozen=True)
class ControllerGains:
    """Speeds, gains and thresholds of the action controller (SI units, radians)."""

    max_speed: float = 0.5  # m/s (LoCoBot's base: 0.7)
    accel: float = 2.0  # m/s^2, ramp of the commanded speed
    brake: float = 1.5  # m/s^2, the deceleration the approach profile plans for
    kp: float = 25.0  # 1/s, position gain near the goal
    kv: float = 0.5  # velocity term
    max_turn_rate: float = 2.5  # rad/s
    turn_accel: float = 12.0  # rad/s^2
    turn_brake: float = 9.0  # rad/s^2
    kp_turn: float = 25.0  # 1/s
    kv_turn: float = 0.5
    k_heading: float = 10.0  # 1/s, heading hold while driving
    k_hold: float = 5.0  # 1/s, position hold while turning
    pos_tol: float = 0.001  # m: goal reached ...
    speed_tol: float = 0.01  # m/s ... and slow enough to settle
    yaw_tol: float = math.radians(0.1)
    rate_tol: float = math.radians(1.0)
    settle_s: float = 0.04  # wheels braked after the goal (or a stall) before the action ends
    stall_s: float = 0.2  # no progress over this long while told to move: blocked
    stall_dist: float = 0.004  # m of progress per stall window below which the base is stalled
    stall_angle: float = math.radians(1.5)
    stall_min_error: float = 0.006  # m; and math.radians(2) for turns: closer than this is not a stall
    timeout_s: float = 4.0  # simulated seconds
    substeps: int = 2  # physics steps per control update (125 Hz at 4 ms): halves the Python cost per action


def _name_id(model, kind, name: str) -> int:
    i = mujoco.mj_name2id(model, kind, name)
    if i < 0:
        raise ValueError(f"the model has no {kind.name[6:].lower()} named {name!r}: "
                         "attach the robot with mjmultion.robot.attach_robot before compiling")
    return i


class DiffDriveBase:
    """The robot in a compiled scene: teleport, read its pose and odometry, run actions."""

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData, gains: ControllerGains | None = None):
        self.model, self.data = model, data
        self.gains = gains or ControllerGains()
        obj = mujoco.mjtObj
        root = model.joint(_name_id(model, obj.mjOBJ_JOINT, PREFIX + "root"))
        self._qadr, self._vadr = int(root.qposadr[0]), int(root.dofadr[0])
        self._base = _name_id(model, obj.mjOBJ_BODY, PREFIX + "base")
        wl = model.joint(_name_id(model, obj.mjOBJ_JOINT, PREFIX + "left_wheel"))
        wr = model.joint(_name_id(model, obj.mjOBJ_JOINT, PREFIX + "right_wheel"))
        self._wl, self._wr = int(wl.qposadr[0]), int(wr.qposadr[0])
        self._wl_dof, self._wr_dof = int(wl.dofadr[0]), int(wr.dofadr[0])
        self._al = _name_id(model, obj.mjOBJ_ACTUATOR, PREFIX + "left_wheel")
        self._ar = _name_id(model, obj.mjOBJ_ACTUATOR, PREFIX + "right_wheel")
        self.camera_id = _name_id(model, obj.mjOBJ_CAMERA, CAMERA_NAME)
        # Wheel geometry from the model, so the odometry matches whatever the MJCF says.
        lbody = model.body(_name_id(model, obj.mjOBJ_BODY, PREFIX + "left_wheel"))
        rbody = model.body(_name_id(model, obj.mjOBJ_BODY, PREFIX + "right_wheel"))
        self.wheel_radius = float(model.geom_size[_name_id(model, obj.mjOBJ_GEOM, PREFIX + "left_wheel"), 0])
        self.wheel_track = float(lbody.pos[1] - rbody.pos[1])
        self.dt = float(model.opt.timestep)
        self._robot_dofs = np.arange(self._vadr, self._vadr + 6).tolist() + [self._wl_dof, self._wr_dof]
        self._odom = np.zeros(3)
        self._overhead = self._overhead_footprints()

    # ----- state -----------------------------------------------------------------------------
    def place(self, x: float, y: float, yaw: float) -> None:
        """Teleport the base, at rest, settle it on its wheels and reset the odometry there."""
        vals = (x, y, yaw)
        if not all(isinstance(v, (int, float, np.integer, np.floating)) and math.isfinite(v) for v in vals):
            raise ValueError(f"place() needs finite numbers x, y, yaw; got {vals!r}")
        m, d, q = self.model, self.data, self._qadr
        d.qpos[q:q + 7] = [float(x), float(y), 0.0, math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)]
        d.qpos[self._wl] = d.qpos[self._wr] = 0.0
        d.qvel[self._robot_dofs] = 0.0
        d.qacc_warmstart[self._robot_dofs] = 0.0  # the same start gives the same trajectory
        d.qfrc_applied[self._robot_dofs] = 0.0
        d.ctrl[[self._al, self._ar]] = 0.0
        mujoco.mj_forward(m, d)
        for _ in range(int(round(0.2 / self.dt))):  # onto its wheels and the back caster
            mujoco.mj_step(m, d)
        mujoco.mj_forward(m, d)  # positions, cameras and contacts of the state it ends in
        self._odom[:] = self.pose()
        self._wheels = (float(d.qpos[self._wl]), float(d.qpos[self._wr]))

    def pose(self) -> np.ndarray:
        """[x, y, yaw] of the base centre (ground truth), yaw wrapped to (-pi, pi]."""
        x, y, yaw = self._pose()
        return np.array([x, y, yaw], dtype=np.float64)

    def odometry(self) -> np.ndarray:
        """[x, y, yaw] dead-reckoned from the wheel encoders since place()."""
        return self._odom.copy()

    def tilt(self) -> float:
        """Radians between the base's up axis and the world's up."""
        q = self.data.qpos
        a = self._qadr + 3
        return math.acos(max(-1.0, min(1.0, 1.0 - 2.0 * (q[a + 1] ** 2 + q[a + 2] ** 2))))

    def _pose(self) -> tuple[float, float, float]:
        q, a = self.data.qpos, self._qadr
        w, qx, qy, qz = q[a + 3], q[a + 4], q[a + 5], q[a + 6]
        yaw = math.atan2(2.0 * (w * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz))
        return float(q[a]), float(q[a + 1]), wrap_angle(yaw)

    # ----- actions ---------------------------------------------------------------------------
    def execute(self, action) -> ActionResult:
        """Run one discrete action in physics until it is reached, blocked or timed out."""
        act = check_action(action)
        x0, y0, h0 = self._pose()
        if act == Action.STOP:
            return ActionResult(int(act), "stopped", (0.0, 0.0, 0.0), 0.0, 0, self.tilt())
        if act == Action.MOVE_FORWARD:
            free = self.free_distance(x0, y0, h0, FORWARD_STEP)
            status, steps, max_tilt = self._run(True, free)
            if status == "reached" and free < FORWARD_STEP - 1e-9:
                status = "blocked"
        else:
            sign = 1.0 if act == Action.TURN_LEFT else -1.0
            status, steps, max_tilt = self._run(False, sign * TURN_ANGLE)
        x, y, h = self._pose()
        dx, dy = x - x0, y - y0
        return ActionResult(int(act), status, (dx, dy, wrap_angle(h - h0)),
                            dx * math.cos(h0) + dy * math.sin(h0), steps, max_tilt)

    def _run(self, forward: bool, goal: float) -> tuple[str, int, float]:
        """The control loop of one manoeuvre: drive `goal` metres or turn `goal` radians."""
        g, m, d = self.gains, self.model, self.data
        q, qv, ctrl = d.qpos, d.qvel, d.ctrl
        a, v, al, ar, wl, wr = self._qadr, self._vadr, self._al, self._ar, self._wl, self._wr
        k = max(1, int(g.substeps))
        dt, r, half = self.dt * k, self.wheel_radius, self.wheel_track / 2
        x0, y0, h0 = self._pose()
        c0, s0 = math.cos(h0), math.sin(h0)
        if forward:
            vmax, acc, brake, kp, kv, tol, rtol = g.max_speed, g.accel, g.brake, g.kp, g.kv, g.pos_tol, g.speed_tol
            stall_min, stall_move = g.stall_min_error, g.stall_dist
        else:
            vmax, acc, brake, kp, kv = g.max_turn_rate, g.turn_accel, g.turn_brake, g.kp_turn, g.kv_turn
            tol, rtol, stall_min, stall_move = g.yaw_tol, g.rate_tol, math.radians(2.0), g.stall_angle
        sgn = 1.0 if goal >= 0 else -1.0
        window = max(1, int(round(g.stall_s / dt)))
        settle = max(1, int(round(g.settle_s / dt)))
        limit = int(round(g.timeout_s / dt))
        history: list[float] = []
        cmd, status, i, n, left, max_tilt = 0.0, "", 0, 0, -1, 0.0
        ox, oy, oh = self._odom
        pl, pr = self._wheels
        while True:
            x, y = q[a], q[a + 1]
            w, qx, qy, qz = q[a + 3], q[a + 4], q[a + 5], q[a + 6]
            yaw = math.atan2(2.0 * (w * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz))
            cy, sy = math.cos(yaw), math.sin(yaw)
            if forward:
                progress = (x - x0) * c0 + (y - y0) * s0
                rate = qv[v] * cy + qv[v + 1] * sy
            else:
                progress = math.remainder(yaw - h0, 2 * math.pi)
                rate = qv[v + 5]
            err = goal - progress
            history.append(progress)
            if left < 0:
                if abs(err) < tol and abs(rate) < rtol:
                    status, left = "reached", settle
                elif (i >= window and abs(err) > stall_min
                      and (progress - history[i - window]) * sgn < stall_move):
                    status, left = "blocked", settle
                elif i >= limit:
                    status, left = "timeout", settle
            if left >= 0:
                if left == 0:
                    break
                left -= 1
                ctrl[al] = ctrl[ar] = 0.0
            else:
                e = abs(err)
                ref = min(vmax, math.sqrt(2.0 * brake * e), kp * e) * (1.0 if err >= 0 else -1.0)
                cmd = min(max(ref, cmd - acc * dt), cmd + acc * dt)
                out = cmd + kv * (cmd - rate)
                if forward:  # hold the start heading
                    lin, ang = out, g.k_heading * math.remainder(h0 - yaw, 2 * math.pi)
                else:  # hold the start position
                    lin, ang = g.k_hold * ((x0 - x) * cy + (y0 - y) * sy), out
                ctrl[al] = (lin - ang * half) / r
                ctrl[ar] = (lin + ang * half) / r
            mujoco.mj_step(m, d, k)
            n += k
            i += 1
            # Encoders: integrate the wheel arcs at the control rate (midpoint heading).
            ql, qr = q[wl], q[wr]
            dl, dr = (ql - pl) * r, (qr - pr) * r
            pl, pr = ql, qr
            ds, dh = (dl + dr) / 2, (dr - dl) / (2 * half)
            mid = oh + dh / 2
            ox += ds * math.cos(mid)
            oy += ds * math.sin(mid)
            oh += dh
            upz = 1.0 - 2.0 * (q[a + 4] ** 2 + q[a + 5] ** 2)
            if upz < 1.0:
                max_tilt = max(max_tilt, math.acos(max(-1.0, upz)))
        mujoco.mj_forward(m, d)  # positions, cameras and contacts of the state it ends in
        self._odom[:] = (ox, oy, wrap_angle(oh))
        self._wheels = (float(pl), float(pr))
        return status, n, max_tilt

    # ----- furniture above the chassis -------------------------------------------------------
    def _overhead_footprints(self) -> np.ndarray:
        """Static collision geoms entirely above the chassis but below the robot's top, as
        rounded rectangles (cx, cy, cos, sin, hx, hy, rounding) on the floor plane."""
        m, d = self.model, self.data
        mujoco.mj_kinematics(m, d)
        gt = mujoco.mjtGeom
        out = []
        for gid in range(m.ngeom):
            body = int(m.geom_bodyid[gid])
            if self._in_robot(body) or m.body_weldid[body] != 0 or m.geom_type[gid] == gt.mjGEOM_PLANE:
                continue
            if not (m.geom_contype[gid] or m.geom_conaffinity[gid]):
                continue
            center, half = m.geom_aabb[gid, :3], m.geom_aabb[gid, 3:]
            rot = d.geom_xmat[gid].reshape(3, 3)
            corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * half
            world = (corners + center) @ rot.T + d.geom_xpos[gid]
            zmin = world[:, 2].min()
            if not (zmin >= CHASSIS_TOP - 1e-6 and zmin < BODY_TOP):
                continue
            upright = abs(rot[2, 2]) > 1 - 1e-6
            if upright and int(m.geom_type[gid]) in (gt.mjGEOM_CYLINDER, gt.mjGEOM_CAPSULE, gt.mjGEOM_SPHERE):
                c = d.geom_xpos[gid]  # a disk
                out.append((c[0], c[1], 1.0, 0.0, 0.0, 0.0, m.geom_size[gid, 0]))
            elif upright:  # an oriented rectangle
                c = d.geom_xpos[gid] + rot @ center
                out.append((c[0], c[1], rot[0, 0], rot[1, 0], half[0], half[1], 0.0))
            else:  # tilted: its world-aligned bounding rectangle
                lo, hi = world[:, :2].min(axis=0), world[:, :2].max(axis=0)
                c, h = (lo + hi) / 2, (hi - lo) / 2
                out.append((c[0], c[1], 1.0, 0.0, h[0], h[1], 0.0))
        return np.array(out, dtype=np.float64).reshape(-1, 7)

    def _in_robot(self, body: int) -> bool:
        while body > 0:
            if body == self._base:
                return True
            body = int(self.model.body_parentid[body])
        return False

    def free_distance(self, x: float, y: float, yaw: float, reach: float, step: float = 0.0025) -> float:
        """How far the 0.18 m disk can drive straight ahead (up to `reach`) before it would
        touch a collision geom that hangs above the chassis (0 if one is right in front)."""
        rects = self._overhead
        if len(rects) == 0:
            return reach
        s = np.append(np.arange(0.0, reach, step), reach)
        px, py = x + s * math.cos(yaw), y + s * math.sin(yaw)
        ddx, ddy = px[:, None] - rects[:, 0], py[:, None] - rects[:, 1]
        lx = np.abs(ddx * rects[:, 2] + ddy * rects[:, 3]) - rects[:, 4]
        ly = np.abs(-ddx * rects[:, 3] + ddy * rects[:, 2]) - rects[:, 5]
        dist = np.maximum(np.hypot(np.maximum(lx, 0.0), np.maximum(ly, 0.0)) - rects[:, 6], 0.0)
        # Blocked where the disk overlaps a rectangle and is getting closer to it.
        closing = np.vstack([np.zeros((1, len(rects)), bool), dist[1:] < dist[:-1] - 1e-12])
        hit = ((dist < ROBOT_RADIUS) & closing).any(axis=1)
        if not hit.any():
            return reach
        k = int(np.argmax(hit))
        return float(s[k - 1]) if k > 0 else 0.0
