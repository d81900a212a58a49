"""The robot's MJCF and how it joins a scene: attach it into an MjSpec, compile once per scene."""

from __future__ import annotations

import math
from functools import lru_cache
from pathlib import Path

import mujoco

from mjmultion import paths
from mjmultion.camera import DEFAULT_CAMERA

ROBOT_XML = paths.ROBOT_DIR / "locobot.xml"
PREFIX = "robot/"  # every robot name starts with it: the renderer labels it background (0)
ROOT_BODY = "base"
CAMERA = "camera"  # the robot's RGB-D camera (attached as robot/camera)


@lru_cache(maxsize=1)
def _robot_spec() -> mujoco.MjSpec:
    if not ROBOT_XML.is_file():
        raise FileNotFoundError(f"robot model {ROBOT_XML} is missing; it ships with the package")
    spec = mujoco.MjSpec.from_file(str(ROBOT_XML))
    camera = spec.camera(CAMERA)
    want = DEFAULT_CAMERA.camera_height
    if camera is None or abs(float(camera.pos[2]) - want) > 1e-6:
        have = "no camera" if camera is None else f"its camera at z = {float(camera.pos[2])} m"
        raise ValueError(f"robot model {ROBOT_XML} has {have}, but mjmultion.camera.DEFAULT_CAMERA puts the "
                         f"camera named {CAMERA!r} {want} m above the floor: change both together")
    return spec


def attach_robot(spec: mujoco.MjSpec, pos=(0.0, 0.0, 0.0)) -> mujoco.MjsBody:
    """Attach the robot into a scene spec with the prefix ``robot/``; returns the attached base body.

    Attaching moves the child body out of its spec, so a copy of the cached robot spec is
    attached each time. The robot stands at `pos` (the origin by default) until
    `DiffDriveBase.place` puts it somewhere else.
    """
    if spec.body(PREFIX + ROOT_BODY) is not None:
        raise ValueError("this spec already holds a robot (a body named 'robot/base')")
    frame = spec.worldbody.add_frame(pos=[float(v) for v in pos])
    return frame.attach_body(_robot_spec().copy().body(ROOT_BODY), PREFIX, "")


def load_scene_with_robot(xml_path: str | Path) -> mujoco.MjModel:
    """Load a scene's MJCF, attach the robot and compile (about 20 ms for a shipped apartment)."""
    path = Path(xml_path)
    if not path.is_file():
        raise FileNotFoundError(f"scene file {path} does not exist")
    spec = mujoco.MjSpec.from_file(str(path))
    attach_robot(spec)
    return spec.compile()


def floor_world(walls=(), boxes=(), size: float = 10.0) -> mujoco.MjSpec:
    """A small test world as a spec (no robot yet): a floor plane, wall boxes and other boxes.

    walls and boxes: sequences of (center xyz, half sizes xyz[, yaw]); walls are named
    ``struct/wall/col<i>``, boxes ``obj/box/<i>/col``. Timestep and integrator as the scenes'.
    """
    spec = mujoco.MjSpec()
    spec.compiler.degree = False
    spec.option.timestep = 0.004
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    box = mujoco.mjtGeom.mjGEOM_BOX
    spec.worldbody.add_geom(name="struct/floor/col", type=mujoco.mjtGeom.mjGEOM_PLANE,
                            size=[size, size, 0.1], group=3)
    for prefix, items in (("struct/wall/col", walls), ("obj/box/", boxes)):
        for i, item in enumerate(items):
            center, half = item[0], item[1]
            yaw = float(item[2]) if len(item) > 2 else 0.0
            name = f"{prefix}{i}" if prefix.endswith("col") else f"{prefix}{i}/col"
            spec.worldbody.add_geom(name=name, type=box, pos=[float(v) for v in center],
                                    size=[float(v) for v in half], group=3,
                                    quat=[math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])
    return spec
