"""The LoCoBot-like differential-drive base: its MJCF, how it joins a scene, its actions."""

from mjmultion.robot.base import (
    CAMERA_HEIGHT,
    CAMERA_NAME,
    FORWARD_STEP,
    ROBOT_RADIUS,
    TURN_ANGLE,
    Action,
    ActionResult,
    ControllerGains,
    DiffDriveBase,
    check_action,
)
from mjmultion.robot.model import PREFIX, ROBOT_XML, attach_robot, floor_world, load_scene_with_robot

__all__ = [
    "CAMERA_HEIGHT", "CAMERA_NAME", "FORWARD_STEP", "PREFIX", "ROBOT_RADIUS", "ROBOT_XML", "TURN_ANGLE",
    "Action", "ActionResult", "ControllerGains", "DiffDriveBase", "attach_robot",
    "check_action", "floor_world", "load_scene_with_robot",
]
