"""The `prior` goal source: PONI's rule over a learned map prior, no RL (Ramakrishnan et al. 2022).

At each request (every 25 steps, or when the last goal was reached) the prior network
(`mjmultion.prior.net`) predicts, from the navigator's map, for each goal class an object potential
(1 near an instance, falling to 0 at 10 m geodesic) and an area potential (the unexplored space
behind a frontier). The goal is the frontier cell of highest

    0.5 * max over the classes still to find of the object potential + 0.5 * area potential,

frontier cells within 1 m of the robot left out (PONI's rule; for several targets the best of them,
so the robot heads for the likeliest one). The frontier is `FrontierSource`'s (big blobs only,
cells the robot stood near without seeing past dropped); with none left, its fallback. The goal is
that one cell (the planner dilates it as it does every goal).
"""

from __future__ import annotations

import numpy as np

from mjmultion.agents.base import GoalRequest
from mjmultion.agents.baselines import FrontierSource

OBJECT_WEIGHT = 0.5  # PONI: 0.5 * object + 0.5 * area
EXCLUDE_RADIUS = 1.0  # m: frontier cells this near the robot are not goals (PONI)


class PriorSource(FrontierSource):
    """Long-term goals from a map prior (a callable: the navigator's map (C, M, M) -> potentials
    (len(OUTPUTS), M / factor, M / factor), with ``factor``); see the module docstring."""

    name = "prior"

    def __init__(self, prior):
        self.prior = prior
        self.last_potentials: np.ndarray | None = None  # the prior's outputs at the last request
        self.last_scores: np.ndarray | None = None  # the rule's value of every map cell then (the video's overlay)

    def scores(self, request: GoalRequest) -> np.ndarray:
        """The rule's value of every map cell (float32 (M, M), from the prior's coarse cells)."""
        from mjmultion.prior.features import OUTPUTS

        pot = np.asarray(self.prior(request.map.channels), dtype=np.float32)
        if pot.ndim != 3 or pot.shape[0] != len(OUTPUTS):
            raise ValueError(f"the prior returned shape {pot.shape}; expected ({len(OUTPUTS)}, S, S)")
        self.last_potentials = pot
        wanted = [OUTPUTS.index(c) for c in request.remaining if c in OUTPUTS]
        obj = pot[wanted].max(axis=0) if wanted else np.zeros(pot.shape[1:], np.float32)
        coarse = OBJECT_WEIGHT * obj + (1.0 - OBJECT_WEIGHT) * pot[OUTPUTS.index("area")]
        f = int(self.prior.factor)
        fine = np.repeat(np.repeat(coarse, f, axis=0), f, axis=1)
        m = request.map.channels.shape[1:]
        if fine.shape != m:
            raise ValueError(f"the prior's cells ({coarse.shape} x {f}) do not cover the map {m}")
        return fine

    def choose(self, request: GoalRequest) -> np.ndarray:
        comp, big, dist, free = self._blobs(request)
        candidates = np.isin(comp, np.flatnonzero(big)) & (dist >= EXCLUDE_RADIUS)
        if not candidates.any():
            return super().choose(request)  # no frontier beyond a metre: the explorer's choice
        score = self.last_scores = self.scores(request)
        cells = np.argwhere(candidates)
        values = score[cells[:, 0], cells[:, 1]]
        best = np.flatnonzero(values == values.max())
        k = best[np.argmin(dist[cells[best, 0], cells[best, 1]])]  # ties: the nearest
        goal = np.zeros(candidates.shape, dtype=bool)
        goal[tuple(cells[k])] = True
        return goal

