"""A long-term-goal source of one's own, implementing `mjmultion.agents.base.GoalSource`.

    mjmultion evaluate --goal-source examples/my_goal_source.py:MyGoalSource --k 2 --scenes Alderbrook --out out/mine

The modular navigator drives it: it keeps the semantic map, asks the source for a long-term goal
every 25 steps (or when the last one was reached), plans to that goal with the FMM local policy and
heads for a target class itself once the map shows one. This source picks a random cell of the
explored boundary (explored free cells next to unexplored space, as the frontier explorer sees
them), weighted toward near ones: a seeded, less greedy cousin of nearest-frontier exploration.
The evaluation builds it as ``MyGoalSource()``; its generator comes with each episode's reset.
"""

from __future__ import annotations

import numpy as np

from mjmultion.agents.base import GoalRequest, SourceBase
from mjmultion.agents.baselines import frontier_cells, robot_distance


class MyGoalSource(SourceBase):  # SourceBase: reset (keeps info and rng), finish, train, planning_obstacles
    name = "my_goal_source"
    privileged = False

    SCALE = 3.0  # m: a boundary cell this much farther than another is e (2.7) times less likely
    MIN_DISTANCE = 1.0  # m: cells nearer than this are not worth a decision

    def choose(self, request: GoalRequest) -> np.ndarray:
        """A bool mask of one goal cell on request.map.grid."""
        boundary, free = frontier_cells(request)
        dist = robot_distance(request)
        cells = np.argwhere(boundary & (dist >= self.MIN_DISTANCE))
        if not len(cells):  # nothing left to explore: any explored free cell (else anywhere)
            cells = np.argwhere(free) if free.any() else np.argwhere(np.ones_like(free))
        d = dist[cells[:, 0], cells[:, 1]]
        weights = np.exp(-(d - d.min()) / self.SCALE)
        pick = cells[self.rng.choice(len(cells), p=weights / weights.sum())]
        goal = np.zeros(request.map.grid.shape, dtype=bool)
        goal[tuple(pick)] = True
        return goal
