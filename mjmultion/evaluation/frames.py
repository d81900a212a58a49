"""The video frames of a rollout: what the robot saw and mapped, one frame per step, all of one size.

    +--------------------------------------------------------------------------------------------+
    | agent | scene | k-ON episode | step n/limit | last action | goal    targets: found / left   |
    | RGB camera        | depth               | labels              | map (agent's or the truth)  |
    | (camera frame)    | (viridis, black =   | (class colours)     | whole apartment, north up:  |
    |                   |  no reading)        |                     | path, goal, robot, heading  |
    | map legend        | depth colour bar    | classes in the apartment (targets bold)            |
    +--------------------------------------------------------------------------------------------+

With predicted semantics (``truth_labels=True``) the labels panel shows the labels the agent was
given (the segmenter's) and a third column of camera panels the ground truth (the renderer's labels)
above where the two differ (grey: agree; red: a class where there is none; orange: another class;
blue: a class missed).

The map panel is the agent's semantic map when it has one (``agent.semantic_map``; SemExp's
colours: unexplored white, explored light grey, obstacles grey, classes in their colours), with the
current goal ``agent.goal_mask`` in lime with a black outline and a ring (and, for the prior agent,
``agent.goal_scores``, the value its rule gave each cell at the last decision, as a red overlay whose
strength is the value), else the apartment's
ground-truth picture. Either way it shows the whole apartment (its bounds plus a margin) at a fixed
scale, so the view never moves; the path is black, the robot a white disk with a heading arrow.
"""

from __future__ import annotations

import math

import cv2
import numpy as np

from mjmultion import catalog
from mjmultion.evaluation.plots import (
    ACTION_NAMES,
    EXPLORED_COLOR,
    GOAL_COLOR,
    OBSTACLE_COLOR,
    PATH_COLOR,
    ROBOT_COLOR,
    START_COLOR,
    UNEXPLORED_COLOR,
    LegendEntry,
    ScenePicture,
    apartment_entries,
    colour_depth,
    colour_labels,
    column_width,
    depth_colour_bar,
    draw_legend,
    draw_path,
    draw_robot,
    draw_start,
    fit_into,
    legend_size,
    put_text,
    screen_yaw,
    text_width,
)
from mjmultion.mapping.semantic_map import EXPLORED, FIRST_CATEGORY, OBSTACLES
from mjmultion.scene.scene import Scene

MAP_MARGIN = 0.5  # metres around the apartment's bounds in the map panel
# the differences panel (predicted labels against the ground truth)
AGREE_COLOR, AGREE_EMPTY_COLOR = (150, 150, 150), (235, 235, 235)
FALSE_COLOR, WRONG_COLOR, MISSED_COLOR = (220, 30, 30), (245, 150, 0), (40, 90, 230)
DIFF_ENTRIES = [LegendEntry("box", FALSE_COLOR, "false"), LegendEntry("box", WRONG_COLOR, "other class"),
                LegendEntry("box", MISSED_COLOR, "missed")]
GOAL_KINDS = {"ltg": "explore (long-term goal)", "confirm": "a seen target"}


SCORE_COLOR = (220, 30, 30)  # the prior agent's goal scores over the map


def semantic_map_rgb(m: np.ndarray) -> np.ndarray:
    """SemExp-style colouring of (4 + 16, rows, cols) map channels, rows = y (not flipped)."""
    img = np.empty(m.shape[1:] + (3,), dtype=np.uint8)
    img[:] = UNEXPLORED_COLOR
    img[m[EXPLORED] > 0] = EXPLORED_COLOR
    img[m[OBSTACLES] > 0] = OBSTACLE_COLOR
    for c in catalog.CLASSES:
        ch = FIRST_CATEGORY + c.id - 1
        if ch < m.shape[0]:
            img[m[ch] > 0] = c.color
    return img


def label_differences(predicted: np.ndarray, truth: np.ndarray) -> np.ndarray:
    """RGB of where predicted labels differ from the truth: grey where they agree (light: no object),
    red a class where the truth has none, orange another class, blue a truth class left unlabelled."""
    predicted, truth = np.asarray(predicted), np.asarray(truth)
    if predicted.shape != truth.shape:
        raise ValueError(f"predicted labels {predicted.shape} and ground truth {truth.shape} differ in shape")
    img = np.empty(truth.shape + (3,), dtype=np.uint8)
    img[:] = AGREE_EMPTY_COLOR
    img[(predicted == truth) & (truth > 0)] = AGREE_COLOR
    img[(predicted > 0) & (truth == 0)] = FALSE_COLOR
    img[(predicted > 0) & (truth > 0) & (predicted != truth)] = WRONG_COLOR
    img[(predicted == 0) & (truth > 0)] = MISSED_COLOR
    return img


class MapView:
    """A fixed window of a grid (the apartment's bounds plus a margin) drawn into a width x height panel."""

    def __init__(self, grid, bounds, width: int, height: int):
        xmin, ymin, xmax, ymax = bounds
        c0, c1 = (int(math.floor((v - grid.x0) / grid.res)) for v in (xmin - MAP_MARGIN, xmax + MAP_MARGIN))
        r0, r1 = (int(math.floor((v - grid.y0) / grid.res)) for v in (ymin - MAP_MARGIN, ymax + MAP_MARGIN))
        self.r0, self.r1 = max(0, r0), min(grid.rows, r1 + 1)
        self.c0, self.c1 = max(0, c0), min(grid.cols, c1 + 1)
        self.grid, self.width, self.height = grid, width, height
        self.scale = min(width / (self.c1 - self.c0), height / (self.r1 - self.r0))  # pixels per cell

    def crop(self, arr: np.ndarray) -> np.ndarray:
        """The window of a (..., rows, cols) array, rows flipped (north up)."""
        return arr[..., self.r0:self.r1, self.c0:self.c1][..., ::-1, :]

    def panel(self, rgb_window: np.ndarray, nearest: bool = False) -> tuple[np.ndarray, object]:
        return fit_into(rgb_window, self.width, self.height, nearest=nearest)

    def screen(self, fit, xy: np.ndarray) -> np.ndarray:
        """(N, 2) world points -> (N, 1, 2) int32 panel pixels."""
        cols = (xy[:, 0] - self.grid.x0) / self.grid.res - 0.5 - self.c0
        rows = (self.r1 - 1 - self.r0) - ((xy[:, 1] - self.grid.y0) / self.grid.res - 0.5 - self.r0)
        return np.array([fit.point(c, r) for c, r in zip(cols, rows)], dtype=np.int32).reshape(-1, 1, 2)


def _draw_goal(panel: np.ndarray, fit, view: MapView, goal: np.ndarray) -> None:
    """The goal cells filled lime, outlined in black, and ringed so that a goal of a few cells shows."""
    g = view.crop(goal).astype(np.uint8)
    if not g.any():
        return
    mask, _ = fit_into(g, view.width, view.height, background=0, nearest=True)
    mask = cv2.dilate(mask, np.ones((3, 3), np.uint8)) if fit.scale < 2 else mask
    panel[mask > 0] = GOAL_COLOR
    contours, _ = cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    cv2.drawContours(panel, contours, -1, (0, 0, 0), 1, cv2.LINE_AA)
    ys, xs = np.nonzero(mask)
    centre = (int(xs.mean()), int(ys.mean()))
    r = max(8, int(0.5 * max(np.ptp(xs), np.ptp(ys))) + 5)
    cv2.circle(panel, centre, r + 1, (0, 0, 0), 3, cv2.LINE_AA)
    cv2.circle(panel, centre, r, GOAL_COLOR, 2, cv2.LINE_AA)


def _draw_track(panel: np.ndarray, pts: np.ndarray, yaw: float, robot_px: float) -> None:
    draw_path(panel, pts, 1)
    draw_start(panel, tuple(int(v) for v in pts[0, 0]), 5)
    draw_robot(panel, tuple(int(v) for v in pts[-1, 0]), screen_yaw(yaw), robot_px)


class GroundTruthPanel:
    """Map panel for agents without a map: the apartment picture with the path so far and the robot."""

    def __init__(self, picture: ScenePicture, width: int, height: int):
        self.picture = picture
        self.base, self.fit = fit_into(picture.rgb, width, height)
        self.robot_px = max(8.0, 0.4 / picture.metres_per_pixel * self.fit.scale)

    def draw(self, poses: np.ndarray, goal_mask=None, grid=None) -> np.ndarray:
        img = self.base.copy()
        if len(poses):
            pts = np.array([self.fit.point(c, r) for c, r in self.picture.pixels(poses[:, :2])],
                           dtype=np.int32).reshape(-1, 1, 2)
            _draw_track(img, pts, poses[-1, 2], self.robot_px)
        return img


class SemanticMapPanel:
    """Map panel for mapping agents: the agent's map over the apartment's extent, path, goal and robot."""

    def __init__(self, bounds, width: int, height: int):
        self.bounds, self.width, self.height = bounds, width, height
        self.view: MapView | None = None

    def draw(self, smap, poses: np.ndarray, goal_mask: np.ndarray | None = None,
             scores: np.ndarray | None = None) -> np.ndarray:
        grid = smap.grid
        if self.view is None or self.view.grid != grid:  # a new map (episode reset): a new window
            self.view = MapView(grid, self.bounds, self.width, self.height)
        view = self.view
        rgb = semantic_map_rgb(view.crop(np.asarray(smap.map)))
        if scores is not None and np.shape(scores) == grid.shape:
            a = np.clip(view.crop(np.asarray(scores, dtype=np.float32)), 0.0, 1.0)[..., None] * 0.6
            rgb = (rgb * (1 - a) + np.array(SCORE_COLOR, np.float32) * a).astype(np.uint8)
        panel, fit = view.panel(rgb)
        if goal_mask is not None and np.shape(goal_mask) == grid.shape:
            _draw_goal(panel, fit, view, np.asarray(goal_mask, dtype=bool))
        if len(poses):
            _draw_track(panel, view.screen(fit, poses[:, :2]), poses[-1, 2], max(8.0, 0.4 / grid.res * fit.scale))
        return panel


class FrameComposer:
    """Builds the video frames of one episode; every frame has the same even size (`frame_size`)."""

    HEADER_H, TITLE_H, KEY_COL = 26, 18, 160

    def __init__(self, scene: Scene, width: int, height: int, max_steps: int, targets, title: str = "",
                 min_height: int = 240, truth_labels: bool = False):
        """truth_labels: the labels given are predicted; each frame gets the ground truth too (a third
        column of camera panels: the truth and where the two differ)."""
        self.truth = bool(truth_labels)
        self.ncam = 3 if self.truth else 2  # columns of camera panels
        self.s = max(1, math.ceil(min_height / height))
        self.pw, self.ph = width * self.s, height * self.s
        self.max_steps, self.targets, self.title = max_steps, tuple(targets), title
        picture = ScenePicture(scene)
        aspect = picture.rgb.shape[1] / picture.rgb.shape[0]  # the map panel follows the apartment's shape
        self.mh = 2 * self.ph + self.TITLE_H  # beside two rows of camera panels
        self.mw = int(round(self.mh * min(max(aspect, 1.0), 1.8))) // 2 * 2
        self.gt_panel = GroundTruthPanel(picture, self.mw, self.mh)
        self.map_panel = SemanticMapPanel(scene.bounds, self.mw, self.mh)
        self.map_entries = [LegendEntry("line", PATH_COLOR, "path"), LegendEntry("robot", ROBOT_COLOR, "robot"),
                            LegendEntry("start", START_COLOR, "start"), LegendEntry("goal", GOAL_COLOR, "goal"),
                            LegendEntry("box", EXPLORED_COLOR, "explored"),
                            LegendEntry("box", OBSTACLE_COLOR, "obstacle")]
        self.class_entries = [LegendEntry("box", catalog.FLOOR_COLOR, "no object (label 0)")] + [
            LegendEntry(e.kind, e.color, "other furniture" if e.text.startswith("other furniture") else e.text, e.bold)
            for e in apartment_entries(scene, self.targets)]
        w = self.ncam * self.pw + self.mw
        self._w = w + w % 2
        self.key_col = column_width(self.class_entries, 0.4, self.KEY_COL)
        _, classes_h = legend_size(self.class_entries, self._w - 12, self.key_col)
        self.footer_h = classes_h + 8
        self.top = self.HEADER_H + self.TITLE_H  # the first row of panels
        h = self.top + self.mh + self.footer_h
        self._h = h + h % 2
        self._static = self._layout()

    @property
    def frame_size(self) -> tuple[int, int]:
        """(width, height) of every frame (both even, as H.264 in yuv420p needs)."""
        return self._w, self._h

    def _layout(self) -> np.ndarray:
        """Everything that does not change during the episode: titles, legends, the colour bar."""
        img = np.full((self._h, self._w, 3), 255, dtype=np.uint8)
        pw, ph, top = self.pw, self.ph, self.top
        second = top + ph + self.TITLE_H
        titles = [("RGB camera", 0, top), ("depth", pw, top), ("labels (class of each pixel)", 0, second),
                  ("key", pw, second)]
        if self.truth:
            titles[2] = ("labels: predicted (the agent's)", 0, second)
            titles += [("labels: ground truth", 2 * pw, top), ("where they differ", 2 * pw, second)]
        for name, x, y in titles:
            put_text(img, name, (x + 6, y - 5), 0.45)
        img[second:second + 46, pw:2 * pw] = depth_colour_bar(pw)
        put_text(img, "map:", (pw + 8, second + 66), 0.4)
        draw_legend(img, self.map_entries, pw + 8, second + 72, pw - 12, 105)
        fy = top + self.mh + 4
        draw_legend(img, self.class_entries, 6, fy, self._w - 12, self.key_col)
        cv2.line(img, (0, self.HEADER_H - 1), (self._w, self.HEADER_H - 1), (0, 0, 0), 1)
        cv2.line(img, (0, fy - 3), (self._w, fy - 3), (0, 0, 0), 1)
        return img

    def _up(self, img: np.ndarray) -> np.ndarray:
        if self.s == 1:
            return img
        return cv2.resize(img, (self.pw, self.ph), interpolation=cv2.INTER_NEAREST)

    def frame(self, obs: dict, agent, poses: list, actions: list, found: list,
              truth: np.ndarray | None = None) -> np.ndarray:
        """One frame; truth: the ground-truth labels of the frame (needed with ``truth_labels``, else refused)."""
        if self.truth != (truth is not None):
            raise ValueError("the ground-truth labels are needed with truth_labels=True, and only then")
        pts = np.asarray(poses, dtype=np.float64).reshape(-1, 3)
        smap = getattr(agent, "semantic_map", None)
        if smap is not None and getattr(smap, "grid", None) is not None:
            mp = self.map_panel.draw(smap, pts, getattr(agent, "goal_mask", None), getattr(agent, "goal_scores", None))
            map_title = "semantic map (the agent's), north up"
        else:
            mp = self.gt_panel.draw(pts)
            map_title = "apartment (ground truth: the agent keeps no map), north up"
        img = self._static.copy()
        pw, ph, top = self.pw, self.ph, self.top
        second = top + ph + self.TITLE_H
        img[top:top + ph, :pw] = self._up(np.asarray(obs["rgb"], dtype=np.uint8))
        img[top:top + ph, pw:2 * pw] = self._up(colour_depth(obs["depth"]))
        img[second:second + ph, :pw] = self._up(colour_labels(obs["labels"]))
        if self.truth:
            img[top:top + ph, 2 * pw:3 * pw] = self._up(colour_labels(truth))
            diff = self._up(label_differences(obs["labels"], truth))
            diff[-18:] = 255
            draw_legend(diff, DIFF_ENTRIES, 4, ph - 19, pw - 8, (pw - 8) // 3)
            img[second:second + ph, 2 * pw:3 * pw] = diff
            img[top - self.TITLE_H:second + ph, 2 * pw - 1:2 * pw + 1] = 0
        x = self.ncam * pw
        img[top:top + self.mh, x:x + self.mw] = mp  # beside both rows, as tall as they are
        put_text(img, map_title, (x + 6, top - 5), 0.45)
        img[top:top + self.mh, x - 1:x + 1] = 0
        img[top - self.TITLE_H:second + ph, pw - 1:pw + 1] = 0
        self._header(img, agent, actions, found)
        return img

    def _header(self, img: np.ndarray, agent, actions: list, found: list) -> None:
        last = ACTION_NAMES.get(actions[-1], str(actions[-1])) if actions else "-"
        kind = GOAL_KINDS.get(getattr(agent, "goal_kind", "") or "", "")
        parts = [self.title, f"step {len(actions)}/{self.max_steps}", f"action {last}"]
        if kind:
            parts.append(f"goal: {kind}")
        text = " | ".join(p for p in parts if p)
        put_text(img, text, (6, 18), 0.5, (0, 0, 0), 1)
        # the targets, right-aligned: a swatch each, "found at step n" or "left"
        got = {c: s for s, c, _ in found}
        x = max(text_width(text, 0.5) + 24, self._w - sum(
            40 + text_width(self._target_text(c, got), 0.45, 2) for c in self.targets) - 70)
        put_text(img, f"found {len(got)}/{len(self.targets)}:", (x, 18), 0.45)
        x += text_width(f"found {len(got)}/{len(self.targets)}:", 0.45) + 8
        for c in self.targets:
            cv2.rectangle(img, (x, 7), (x + 13, 19), catalog.class_by_name(c).color, -1)
            cv2.rectangle(img, (x, 7), (x + 13, 19), (0, 0, 0), 1)
            label = self._target_text(c, got)
            put_text(img, label, (x + 18, 18), 0.45, (0, 0, 0), 2 if c in got else 1)
            x += 18 + text_width(label, 0.45, 2) + 14

    @staticmethod
    def _target_text(c: str, got: dict) -> str:
        return f"{c}: found at step {got[c]}" if c in got else f"{c}: to find"
