"""An agent of one's own: turn-and-go on the depth image, implementing `mjmultion.agents.base.Agent`.

    mjmultion evaluate --agent-class examples/my_agent.py:MyAgent --k 2 --scenes Alderbrook --out out/mine
    mjmultion rollout --agent-class examples/my_agent.py:MyAgent --scene Alderbrook --k 2

It walks forward while the way ahead is clear and, at an obstacle (seen in the depth image, or a
forward step that did not move it), turns toward the more open side by 60 to 180 degrees; now and
then it turns at random, so that it does not trace one loop for ever. It never stops: with the
paper's found rule a class counts as found as soon as the robot stands near an instance it sees.
The evaluation builds it as ``MyAgent(rng)``, with a generator seeded per episode.
"""

from __future__ import annotations

import numpy as np

from mjmultion.actions import Action


class MyAgent:
    name = "my_agent"  # the rows are named by the class (MyAgent) unless NAME=... says otherwise
    privileged = False  # it is never handed the episode's ground truth

    CLEAR = 0.8  # m: nearer depth than this straight ahead is an obstacle (a step is 0.25 m)
    BLOCKED = 0.05  # m: a forward step that moved less than this hit something
    WANDER = 0.03  # the chance of a random turn at a step with a clear way

    def __init__(self, rng: np.random.Generator):
        self.rng = rng

    def reset(self, info, timestep, truth=None) -> None:
        self.turns, self.turn, self.last = 0, Action.TURN_LEFT, None

    def act(self, timestep) -> int:
        obs = timestep.observation
        depth = obs["depth"]
        blocked = self.last == Action.MOVE_FORWARD and float(np.hypot(*obs["displacement"][:2])) < self.BLOCKED
        if self.turns == 0 and (blocked or self._near(depth)):
            self.turns, self.turn = int(self.rng.integers(2, 7)), self._open_side(depth)
        elif self.turns == 0 and self.rng.random() < self.WANDER:
            self.turns = int(self.rng.integers(1, 4))
            self.turn = Action.TURN_LEFT if self.rng.random() < 0.5 else Action.TURN_RIGHT
        if self.turns:
            self.turns -= 1
            self.last = self.turn
        else:
            self.last = Action.MOVE_FORWARD
        return int(self.last)

    def finish(self, timestep) -> None:
        pass

    def _near(self, depth: np.ndarray) -> bool:
        """Whether a fifth of the central window (the middle third of the columns, below the horizon)
        is nearer than CLEAR (0 is no reading: nearer than the camera's range or beyond it)."""
        h, w = depth.shape
        ahead = depth[h // 3: 5 * h // 6, w // 3: 2 * w // 3]
        return float(((ahead > 0) & (ahead < self.CLEAR)).mean()) > 0.2

    def _open_side(self, depth: np.ndarray) -> Action:
        """The turn toward the half of the image that sees farther (the image's left is the robot's)."""
        h, w = depth.shape
        rows = depth[h // 3: 5 * h // 6]
        left, right = rows[:, : w // 2], rows[:, w // 2:]
        return Action.TURN_LEFT if float(left.mean()) >= float(right.mean()) else Action.TURN_RIGHT
