"""The task's four discrete actions (MultiON / Habitat order and sizes), defined once and imported."""

from __future__ import annotations

import enum
import math

import numpy as np

FORWARD_STEP = 0.25  # m (the paper, section IV)
TURN_ANGLE = math.radians(30)  # the paper, section IV


class Action(enum.IntEnum):
    STOP = 0
    MOVE_FORWARD = 1
    TURN_LEFT = 2
    TURN_RIGHT = 3


NUM_ACTIONS = len(Action)
ACTIONS_TEXT = ", ".join(f"{a.value} {a.name.lower()}" for a in Action)  # "0 stop, 1 move_forward, ..."


def check_action(action) -> Action:
    """The Action for an int (or numpy integer) in 0..3; a ValueError for anything else."""
    if isinstance(action, (bool, np.bool_)) or not isinstance(action, (int, np.integer)):
        raise ValueError(f"action must be an integer in 0..{NUM_ACTIONS - 1} ({ACTIONS_TEXT}), "
                         f"got {action!r} of type {type(action).__name__}")
    if not 0 <= int(action) < NUM_ACTIONS:
        raise ValueError(f"action must be in 0..{NUM_ACTIONS - 1} ({ACTIONS_TEXT}), got {int(action)}")
    return Action(int(action))
