"""The modular navigator: semantic map + long-term-goal source + FMM local policy (the paper's Fig. 2).

Every step the frame goes into the map. Every LTG_INTERVAL (25) steps, or as soon as the last
goal was reached, the goal source picks a long-term goal from a `GoalRequest`; as soon as an
instance of a remaining target class is on the map, the navigator heads to the nearest such
instance instead (the paper's "confirm" behaviour; for a pre-sequenced PSM episode only the
current class of the sequence counts) and asks for no goal until that class is found or the
instance turns out wrong. The steps of such a confirm stretch, and their reward, belong to the
decision that led there: the next request reports them. A confirm goal that was reached without
the class being found (a mislabelled or unreachable blob) is suppressed for the rest of the
episode. The local policy turns the goal into an action.

A goal the robot cannot reach is given up, and the same failed push is never made again (the
`escapes` of a row count the goals given up): a long-term goal when the planner stood as near to it
as it could and the push towards it stalled (`PlanResult.gave_up`; a confirm goal is kept then, the
target may be found while the robot looks around), and any goal when the robot is wedged
(STUCK_STALLS stalled forwards in a row: a gap the map calls wide enough that is not), in which case
the gap ahead is closed for the episode (`FMMPlanner.block_ahead`). A confirm goal given up is
suppressed; the next step asks the goal source for a new goal (a learner's next decision comes
early). Should that one be out of reach from the same place too, or lead back to a cell whose push
failed, the robot heads for the nearest reachable frontier cell it has not stood near instead, until
the next request is due; marks that seal it in (nothing a metre away reachable) are forgotten.
Wedged a second time within half a metre of where it was wedged before, the robot backs off by
sweeping the headings: a 30 deg turn left and a forward, until a forward moves (at most all 12
headings; then its marks are forgotten). There is no reverse action: turning on the spot is what a
round base can always do.

One step is `observe` (map the frame; a `GoalRequest` when a decision is due), `set_goal` and
`plan` (the action). `act` chains them with the goal source; `agents.decision.DecisionEnv`
calls the same three with a learner's decision in between, so that training and evaluation run
the same code.
"""

from __future__ import annotations

import dataclasses

import cv2
import numpy as np

from mjmultion import catalog
from mjmultion.actions import Action
from mjmultion.agents.base import LTG_INTERVAL, EpisodeInfo, GoalRequest, GoalSource, GroundTruth, MapSnapshot
from mjmultion.agents.baselines import round_kernel
from mjmultion.mapping import MapConfig, Segmenter, SemanticMap
from mjmultion.planning import FMMPlanner, PlannerConfig

SUPPRESS_RADIUS = 10  # cells grown around a confirm goal that turned out wrong
STUCK_STALLS = 8  # consecutive stalled forwards after which the gap ahead is closed and the goal given up
STALL_DISTANCE = 0.02  # m: a forward that moved less than this stalled
GIVE_UP_RADIUS = 0.5  # m: goals given up within this of each other (or of a failed push): explore instead
SWEEP_HEADINGS = 12  # wedged twice in one place: it tries every 30 deg heading, turning left, forward
FALLBACK_DISTANCE = 1.0  # m: the explored cell headed for instead lies farther than this (the goal's
#                          0.5 m dilation and 0.25 m stop distance must not count it reached at once)


def remaining_classes(timestep, info: EpisodeInfo) -> list[str]:
    """Targets not yet found, from the `targets` observation; for PSM only the current class."""
    left = [catalog.class_name(i + 1) for i in np.flatnonzero(timestep.observation["targets"] > 0.5)]
    if info.sequence:
        current = [c for c in info.sequence if c in left]
        return current[:1]
    return [c for c in info.targets if c in left]


class ModularNavigator:
    """An `Agent`: mapper + goal source + local policy. ``rng`` is handed to the source at each reset."""

    def __init__(self, source: GoalSource, name: str | None = None, map_config: MapConfig | None = None,
                 planner_config: PlannerConfig | None = None, ltg_interval: int = LTG_INTERVAL,
                 confirm: bool = True, rng: np.random.Generator | None = None, segmenter: Segmenter | None = None):
        self.source, self.name = source, name or source.name
        self.privileged = source.privileged
        self.segmenter = segmenter  # None: map the labels observation; else label the RGB frame with it
        self.semantic_map = SemanticMap(map_config or MapConfig(), segmenter)
        self.planner = FMMPlanner(planner_config or PlannerConfig())
        self.ltg_interval, self.confirm = ltg_interval, confirm
        self.rng = rng if rng is not None else np.random.default_rng(0)
        self.goal_mask: np.ndarray | None = None  # the current goal on the map (for pictures)
        self.goal_kind = ""

    # ---- episode ----------------------------------------------------------------------------
    def reset(self, info: EpisodeInfo, timestep, truth: GroundTruth | None = None) -> None:
        if self.privileged and truth is None:
            raise ValueError(f"the {self.name} agent needs the episode's ground truth (truth=task.ground_truth())")
        obs = timestep.observation
        self.info = info
        if self.semantic_map.config.camera != info.camera:  # map what this camera sees
            self.semantic_map = SemanticMap(dataclasses.replace(self.semantic_map.config, camera=info.camera),
                                            self.segmenter)
        self.semantic_map.reset(obs["pose"])
        self.planner.reset(self.semantic_map.grid)
        self.source.reset(info, self.rng, truth if self.privileged else None)
        self._suppressed = np.zeros(self.semantic_map.grid.shape, dtype=bool)
        self._suppressions = 0  # how many times _suppressed grew (the blob cache's key)
        self._blob_cache: dict = {}  # class -> (key, cells, labels of the cells, component map, masks by label)
        self.goal_mask, self.goal_kind, self._goal_step, self._confirm_class = None, "", 0, None
        self._step, self._reward, self._request_step, self._last_action, self._stalls = 0, 0.0, 0, None, 0
        self.escapes = 0  # goals given up on (unreachable, or a gap too narrow): rows record it
        self._gave_up_at = None  # where the last goal was given up
        self._pushed: list[tuple[int, int]] = []  # cells where a push at an unreachable goal failed
        self._wedged: list[np.ndarray] = []  # where it was wedged
        self._sweep = 0  # headings still to try, turning left, to get out of a place it was wedged twice
        self.semantic_map.update(obs["rgb"], obs["depth"], obs["labels"], obs["pose"])
        self._first = True  # the reset timestep is already mapped

    @property
    def goal_scores(self) -> np.ndarray | None:
        """The map-sized scores the goal source last chose a goal by, for pictures: the prior agent's
        rule (`agents.prior_source`); None for the other sources."""
        from mjmultion.agents.prior_source import PriorSource

        return self.source.last_scores if isinstance(self.source, PriorSource) else None

    def request(self, timestep, terminated: bool = False, truncated: bool = False) -> GoalRequest:
        """A frozen snapshot for the goal source; it carries (and clears) the reward since the last one."""
        req = self.snapshot(timestep, terminated, truncated)
        self._reward, self._request_step = 0.0, self._step
        return req

    def snapshot(self, timestep, terminated: bool = False, truncated: bool = False) -> GoalRequest:
        """The request a decision now would get, leaving the navigator as it is (`request` without
        clearing the reward and the steps since the last request)."""
        obs = timestep.observation
        remaining = remaining_classes(timestep, self.info)
        found = tuple(catalog.class_name(i + 1) for i in np.flatnonzero(obs["found"] > 0.5))
        snapshot = MapSnapshot(self.semantic_map.map.astype(np.uint8), self.semantic_map.grid)
        return GoalRequest(snapshot, np.array(obs["pose"], dtype=np.float64), tuple(remaining), found,
                           catalog.multi_hot(remaining), self._step, self._step - self._request_step,
                           self._reward, terminated, truncated)

    def _confirm_goal(self, remaining, pose) -> tuple[np.ndarray, str] | None:
        """The mapped instance (connected blob) of a remaining class nearest to the robot."""
        best = None
        row, col = (int(v) for v in self.semantic_map.grid.to_cell(pose[0], pose[1]))
        for cls in remaining:
            blobs = self._blobs(cls)
            if blobs is None:
                continue
            cells, labels, _, _ = blobs
            d = (cells[:, 0] - row) ** 2 + (cells[:, 1] - col) ** 2
            k = int(np.argmin(d))
            if best is None or d[k] < best[0]:
                best = (d[k], cls, int(labels[k]))
        if best is None:
            return None
        _, cls, label = best
        _, _, comp, masks = self._blob_cache[cls][1]
        if label not in masks:
            masks[label] = comp == label
        return masks[label], cls

    def _blobs(self, cls: str):
        """(cells, their blob labels, the component map, masks by label) of a class's unsuppressed mapped
        cells (None: none), labelled again only when its channel or the suppressed cells changed."""
        cid = catalog.class_id(cls)
        key = (int(self.semantic_map.category_versions[cid - 1]), self._suppressions)
        cached = self._blob_cache.get(cls)
        if cached is not None and cached[0] == key:
            return cached[1]
        mask = self.semantic_map.category(cid) & ~self._suppressed
        blobs = None
        if mask.any():
            _, comp = cv2.connectedComponents(mask.astype(np.uint8), connectivity=8)
            cells = np.argwhere(comp > 0)
            blobs = (cells, comp[cells[:, 0], cells[:, 1]], comp, {})
        self._blob_cache[cls] = (key, blobs)
        return blobs

    # ---- one step: observe, (set_goal), plan ---------------------------------------------------
    def observe(self, timestep) -> GoalRequest | None:
        """Map the frame; head for a mapped target if there is one; else a request when a goal is due."""
        obs = timestep.observation
        if self._first:
            self._first = False
        else:
            self._reward += float(timestep.reward or 0.0)
            self.semantic_map.update(obs["rgb"], obs["depth"], obs["labels"], obs["pose"])
        remaining = remaining_classes(timestep, self.info)
        if self.goal_kind == "confirm" and self._confirm_class not in remaining:
            self.goal_mask, self.goal_kind = None, ""  # that class was found
        confirm = self._confirm_goal(remaining, obs["pose"]) if self.confirm else None
        if confirm is not None:
            self.goal_mask, self._confirm_class = confirm
            self.goal_kind = "confirm"
            return None
        if self.goal_kind != "ltg" or self._step - self._goal_step >= self.ltg_interval:
            return self.request(timestep)
        return None

    def set_goal(self, mask: np.ndarray) -> None:
        """The long-term goal: a bool mask on the map grid."""
        mask = np.asarray(mask)
        if mask.shape != self.semantic_map.grid.shape or mask.dtype != bool:
            raise ValueError(f"a goal must be a bool mask of shape {self.semantic_map.grid.shape}, "
                             f"got {mask.dtype} {mask.shape}")
        self.goal_mask, self.goal_kind, self._goal_step = mask, "ltg", self._step

    def plan(self, timestep) -> int:
        """The local policy's action towards the current goal."""
        obs = timestep.observation
        pose = obs["pose"]
        forward = self._last_action == Action.MOVE_FORWARD
        if forward and np.hypot(*obs["displacement"][:2]) < STALL_DISTANCE:
            self._stalls += 1
        elif forward:
            self._stalls = 0
        if self._sweep:  # wedged twice in one place: try each heading in turn until a forward moves
            moved = forward and np.hypot(*obs["displacement"][:2]) >= self.planner.config.collision_threshold
            self._sweep = 0 if moved else self._sweep - (self._last_action == Action.TURN_LEFT)
            if self._sweep:
                self._stalls = 0
                return self._scripted(Action.MOVE_FORWARD if self._last_action == Action.TURN_LEFT
                                      else Action.TURN_LEFT)
            if not moved:  # no heading let it out: its marks are what holds it
                self.planner.forget("collisions")
                self.planner.forget("blocked")
        if self._stalls >= STUCK_STALLS:
            # wedged: its pushes keep failing where the map shows a way (a gap too narrow for it).
            # Close that gap for the episode, give the goal up and turn away.
            self.planner.block_ahead(pose)
            self._give_up()
            here = np.array(pose[:2], dtype=np.float64)
            if any(np.hypot(*(here - p)) < GIVE_UP_RADIUS for p in self._wedged):
                self._sweep = SWEEP_HEADINGS
            self._wedged.append(here)
            self._stalls = 0
            return self._scripted(Action.TURN_LEFT)
        stop = self.info.found_mode == "stop" and self.goal_kind == "confirm"
        known = self.source.planning_obstacles()  # a source with its own (ground-truth) map
        result = self._local(known, pose, stop, self._last_action, obs["displacement"])
        if result.mode == "nearest" and self.goal_kind == "ltg" and self._pushed_from(result.nearest):
            # out of reach, and the push from that cell failed before: not again, explore instead
            self._give_up()
            if self._fallback_goal(known, pose):
                result = self._local(known, pose, stop)  # this step's marks are made: no second update
        elif result.gave_up and self.goal_kind == "ltg":  # out of reach: it stood as near as it could and
            # the push towards it failed (a confirm goal is kept: the target may be found from here while
            # the robot looks around; only a wedge gives it up)
            again = self._gave_up_at is not None and np.hypot(*(pose[:2] - self._gave_up_at)) < GIVE_UP_RADIUS
            self._give_up()
            if again:  # the source's next goal could not be reached from here either: explore instead
                self._fallback_goal(known, pose)
            self._gave_up_at = np.array(pose[:2], dtype=np.float64)
            self._pushed.append(tuple(int(v) for v in self.semantic_map.grid.to_cell(pose[0], pose[1])))
        elif result.reached and not stop:
            if self.goal_kind == "confirm":  # reached it and the class is still not found: not it
                self._suppress(self.goal_mask)
            self.goal_kind = ""  # a new goal next step
        self._last_action = result.action
        self._step += 1
        return int(result.action)

    def _suppress(self, mask: np.ndarray) -> None:
        grown = cv2.dilate(mask.astype(np.uint8), np.ones((2 * SUPPRESS_RADIUS + 1,) * 2, np.uint8))
        self._suppressed |= grown.astype(bool)
        self._suppressions += 1

    def _scripted(self, action: int) -> int:
        """An action of the navigator's own (not the planner's)."""
        self._last_action = action
        self._step += 1
        return int(action)

    def _local(self, known, pose, stop: bool, last_action=None, displacement=None):
        """The planner's step towards the current goal (collision marks from the last action when given)."""
        m = self.semantic_map
        return self.planner.act(m.obstacles() if known is None else known, pose, self.goal_mask,
                                explored=m.explored() if known is None else None, last_action=last_action,
                                last_displacement=displacement, stop_at_goal=stop)

    def _pushed_from(self, cell) -> bool:
        """Whether a push at an unreachable goal failed within GIVE_UP_RADIUS of this cell before."""
        r = GIVE_UP_RADIUS / self.semantic_map.grid.res
        return cell is not None and any(max(abs(cell[0] - a), abs(cell[1] - b)) <= r for a, b in self._pushed)

    def _fallback_goal(self, known, pose) -> bool:
        """A goal it can reach: the nearest reachable frontier cell over FALLBACK_DISTANCE from everywhere
        it has been, else the reachable explored cell farthest from it (a long-term goal until the next
        request is due); False where nothing that far can be reached, even with its marks forgotten."""
        m = self.semantic_map
        explored = m.explored()
        unknown = cv2.dilate((~explored).view(np.uint8), np.ones((3, 3), np.uint8)).view(bool)
        row, col = (int(v) for v in m.grid.to_cell(pose[0], pose[1]))
        rr, cc = np.ogrid[:m.grid.rows, :m.grid.cols]
        dist = (rr - row) ** 2 + (cc - col) ** 2
        obstacles = m.obstacles() if known is None else known
        far = self.planner.reachable(obstacles, pose, None if known is not None else explored)
        far &= dist > (FALLBACK_DISTANCE / m.grid.res) ** 2
        for closed in ("collisions", "blocked"):  # sealed in by its own marks: forget them, the gaps given up on last
            if far.any():
                break
            self.planner.forget(closed)
            far = self.planner.reachable(obstacles, pose, None if known is not None else explored)
            far &= dist > (FALLBACK_DISTANCE / m.grid.res) ** 2
        seen = far & explored
        # frontier cells it has not yet stood near (within a metre of one, it cannot see it from the floor)
        been = cv2.dilate(self.planner.visited, round_kernel(round(FALLBACK_DISTANCE / m.grid.res))).view(bool)
        frontier = seen & unknown & ~been
        if frontier.any():
            target = np.unravel_index(int(np.argmin(np.where(frontier, dist, np.iinfo(np.int64).max))), dist.shape)
        elif seen.any():
            target = np.unravel_index(int(np.argmax(np.where(seen, dist, -1))), dist.shape)
        else:
            return False  # nowhere else to go: the next step asks the source again
        goal = np.zeros(m.grid.shape, dtype=bool)
        goal[target] = True
        self.set_goal(goal)  # a long-term goal: the source is asked again when the next request is due
        return True

    def _give_up(self) -> None:
        """Drop a goal that cannot be reached: a confirm goal is suppressed (as a wrong one), and the
        next step asks the goal source for a new goal (a learner's next decision comes early)."""
        if self.goal_kind == "confirm" and self.goal_mask is not None:
            self._suppress(self.goal_mask)
        self.goal_kind = ""
        self.escapes += 1

    def act(self, timestep) -> int:
        request = self.observe(timestep)
        if request is not None:
            self.set_goal(self.source.choose(request))
        return self.plan(timestep)

    def finish(self, timestep) -> GoalRequest:
        """The episode's last request (the reward of the last stretch, how it ended), handed to the source."""
        self._reward += float(timestep.reward or 0.0)
        terminated = timestep.last() and timestep.discount == 0.0
        request = self.request(timestep, terminated=terminated, truncated=timestep.last() and not terminated)
        self.source.finish(request)
        return request
