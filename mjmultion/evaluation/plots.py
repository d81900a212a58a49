"""Pictures of episodes: per-step video frames and the top-down trajectory figure (the paper's Fig. 1 / 3).

Everything here works in RGB uint8 arrays; only the writers convert to BGR.

- `video_frame`: RGB | depth (colour-mapped, no reading black) | labels (catalogue palette) | map,
  with a status line underneath. The map is the agent's semantic map when it has one
  (`agent.semantic_map`, SemExp's colours: unexplored white, explored light grey, obstacles dark
  grey, classes in their colours, path blue, current goal `agent.goal_mask` red, cropped to the
  explored area), otherwise the scene's ground-truth top-down picture with the path so far.
- `trajectory_figure`: the path over the apartment picture, start marked, each target found
  numbered in the order found at the pose where it was found, the target instances highlighted,
  a legend of the target classes and a caption with the episode's metrics.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from mjmultion import catalog
from mjmultion.geometry import footprint_corners
from mjmultion.scene.scene import Scene

DEPTH_FAR = 5.0  # metres: the renderer's (SemExp's) far depth limit
PATH_COLOR = (30, 90, 220)
GOAL_COLOR = (230, 0, 0)
START_COLOR = (20, 170, 20)
EXPLORED_COLOR = (225, 225, 225)
OBSTACLE_COLOR = (110, 110, 110)
UNEXPLORED_COLOR = (255, 255, 255)
TEXT_COLOR = (20, 20, 20)
FONT = cv2.FONT_HERSHEY_SIMPLEX
ACTION_NAMES = {0: "stop", 1: "forward", 2: "left", 3: "right"}


# ---- helpers -----------------------------------------------------------------------------------
def colour_depth(depth: np.ndarray, far: float = DEPTH_FAR) -> np.ndarray:
    """Depth (metres, 0 = no reading) as RGB: near bright, far dark (viridis), no reading black."""
    depth = np.asarray(depth, dtype=np.float32)
    scaled = np.clip(255.0 * (1.0 - depth / far), 0, 255).astype(np.uint8)
    rgb = cv2.cvtColor(cv2.applyColorMap(scaled, cv2.COLORMAP_VIRIDIS), cv2.COLOR_BGR2RGB)
    rgb[depth <= 0] = 0
    return rgb


def colour_labels(labels: np.ndarray) -> np.ndarray:
    """Class ids (0..16) as RGB with `catalog.palette()`."""
    return catalog.palette()[np.clip(np.asarray(labels), 0, catalog.NUM_CLASSES)]


@dataclass(frozen=True)
class Fit:
    """Where a source picture lands in a panel: panel = src * scale + offset (per axis, x = column)."""

    scale: float
    ox: float
    oy: float

    def point(self, col: float, row: float) -> tuple[int, int]:
        return int(round(col * self.scale + self.ox)), int(round(row * self.scale + self.oy))


def fit_into(src: np.ndarray, width: int, height: int, background=UNEXPLORED_COLOR) -> tuple[np.ndarray, Fit]:
    """Scale src (keeping its aspect) to fit a width x height panel, centred on a background."""
    h, w = src.shape[:2]
    scale = min(width / w, height / h)
    nw, nh = max(1, int(round(w * scale))), max(1, int(round(h * scale)))
    interp = cv2.INTER_NEAREST if scale >= 1 else cv2.INTER_AREA
    small = cv2.resize(src, (nw, nh), interpolation=interp)
    panel = np.empty((height, width, 3), dtype=np.uint8)
    panel[:] = background
    ox, oy = (width - nw) // 2, (height - nh) // 2
    panel[oy:oy + nh, ox:ox + nw] = small
    # pixel centres: source (c, r) -> panel ((c + 0.5) * s - 0.5 + ox, ...)
    sx = nw / w
    return panel, Fit(sx, ox + 0.5 * sx - 0.5, oy + 0.5 * sx - 0.5)


def put_text(img: np.ndarray, text: str, org: tuple[int, int], scale: float = 0.4, color=TEXT_COLOR,
             thickness: int = 1, outline=None) -> None:
    if outline is not None:
        cv2.putText(img, text, org, FONT, scale, outline, thickness + 2, cv2.LINE_AA)
    cv2.putText(img, text, org, FONT, scale, color, thickness, cv2.LINE_AA)


def draw_pose_arrow(img: np.ndarray, tip_from: tuple[int, int], yaw_screen: float, length: float,
                    color=PATH_COLOR) -> None:
    """A robot marker: a filled disk and a heading arrow (yaw_screen in screen coordinates, y down)."""
    x, y = tip_from
    end = (int(round(x + length * math.cos(yaw_screen))), int(round(y + length * math.sin(yaw_screen))))
    cv2.arrowedLine(img, (x, y), end, (0, 0, 0), 3, cv2.LINE_AA, tipLength=0.45)
    cv2.arrowedLine(img, (x, y), end, color, 1, cv2.LINE_AA, tipLength=0.45)
    cv2.circle(img, (x, y), max(2, int(length / 3)), color, -1, cv2.LINE_AA)
    cv2.circle(img, (x, y), max(2, int(length / 3)), (0, 0, 0), 1, cv2.LINE_AA)


# ---- the scene's ground-truth picture ----------------------------------------------------------------
class ScenePicture:
    """The scene's shipped top-down PNG and its world -> pixel transform ([col, row] = A @ [x, y, 1])."""

    def __init__(self, scene: Scene):
        path = scene.xml_path.with_suffix(".png")
        bgr = cv2.imread(str(path), cv2.IMREAD_COLOR)
        self.a = np.asarray(scene.meta["topdown"]["world_to_pixel"], dtype=np.float64)
        if bgr is None:  # no picture shipped: draw it from the description
            from mjmultion.scene import navgrid

            self.rgb = navgrid.draw_topdown(scene.meta, float(scene.meta["topdown"].get("resolution", 0.025)))
        else:
            self.rgb = cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)
        self.scene = scene

    def pixels(self, xy) -> np.ndarray:
        """(N, 2) world points -> (N, 2) float pixel (col, row)."""
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        return np.c_[xy, np.ones(len(xy))] @ self.a.T

    @property
    def metres_per_pixel(self) -> float:
        return 1.0 / abs(self.a[0, 0])


def _screen_yaw(yaw: float) -> float:
    return -float(yaw)  # north up: y grows upward in the world, downward on screen


def _path_points(fit: Fit, pix: np.ndarray) -> np.ndarray:
    return np.array([fit.point(c, r) for c, r in pix], dtype=np.int32).reshape(-1, 1, 2)


class GroundTruthPanel:
    """Video panel for agents without a map: the scene picture with the path so far and the robot."""

    def __init__(self, scene: Scene, width: int, height: int, picture: ScenePicture | None = None):
        self.picture = picture or ScenePicture(scene)
        self.base, self.fit = fit_into(self.picture.rgb, width, height)

    def draw(self, poses: list) -> np.ndarray:
        img = self.base.copy()
        pts = np.asarray(poses, dtype=np.float64).reshape(-1, 3)
        if len(pts):
            scr = _path_points(self.fit, self.picture.pixels(pts[:, :2]))
            cv2.circle(img, tuple(int(v) for v in scr[0, 0]), 3, START_COLOR, -1, cv2.LINE_AA)
            if len(scr) > 1:
                cv2.polylines(img, [scr], False, PATH_COLOR, 1, cv2.LINE_AA)
            arrow = max(6.0, 0.35 / self.picture.metres_per_pixel * self.fit.scale)
            draw_pose_arrow(img, tuple(int(v) for v in scr[-1, 0]), _screen_yaw(pts[-1, 2]), arrow)
        return img


# ---- the agent's semantic map -------------------------------------------------------------------------
def semantic_map_rgb(smap, goal_mask: np.ndarray | None = None) -> np.ndarray:
    """SemExp-style colouring of a (4 + 16, M, M) map, rows = y (not flipped)."""
    m = np.asarray(smap.map)
    img = np.empty(m.shape[1:] + (3,), dtype=np.uint8)
    img[:] = UNEXPLORED_COLOR
    img[m[1] > 0] = EXPLORED_COLOR
    img[m[0] > 0] = OBSTACLE_COLOR
    for c in catalog.CLASSES:
        ch = 3 + c.id
        if ch < m.shape[0]:
            img[m[ch] > 0] = c.color
    if m.shape[0] > 3:
        img[m[3] > 0] = PATH_COLOR
    if goal_mask is not None:
        g = np.asarray(goal_mask, dtype=bool)
        if g.shape == img.shape[:2]:
            img[g] = GOAL_COLOR
    return img


def explored_box(smap, margin: int = 12, min_size: int = 40) -> tuple[int, int, int, int]:
    """(r0, r1, c0, c1) of the explored / seen / visited area plus a margin (the whole map when empty)."""
    m = np.asarray(smap.map)
    seen = (m[0] > 0) | (m[1] > 0)
    if m.shape[0] > 3:
        seen |= m[3] > 0
    rows, cols = m.shape[1:]
    if not seen.any():
        return 0, rows, 0, cols
    rr, cc = np.nonzero(seen.any(axis=1))[0], np.nonzero(seen.any(axis=0))[0]
    r0, r1, c0, c1 = rr[0] - margin, rr[-1] + 1 + margin, cc[0] - margin, cc[-1] + 1 + margin
    for lo, hi in ((0, 1), (2, 3)):
        box = [r0, r1, c0, c1]
        if box[hi] - box[lo] < min_size:
            mid = (box[hi] + box[lo]) // 2
            box[lo], box[hi] = mid - min_size // 2, mid + min_size // 2
        r0, r1, c0, c1 = box
    return max(0, r0), min(rows, r1), max(0, c0), min(cols, c1)


class SemanticMapPanel:
    """Video panel for mapping agents: the agent's map, path and goal, cropped to the explored area."""

    def __init__(self, width: int, height: int):
        self.width, self.height = width, height

    def draw(self, smap, poses: list, goal_mask: np.ndarray | None = None) -> np.ndarray:
        if smap is None or getattr(smap, "grid", None) is None:
            img = np.empty((self.height, self.width, 3), dtype=np.uint8)
            img[:] = UNEXPLORED_COLOR
            return img
        rgb = semantic_map_rgb(smap, goal_mask)
        r0, r1, c0, c1 = explored_box(smap)
        crop = rgb[r0:r1, c0:c1][::-1]  # north up
        panel, fit = fit_into(crop, self.width, self.height)
        pts = np.asarray(poses, dtype=np.float64).reshape(-1, 3)
        if len(pts):
            grid = smap.grid
            cols = (pts[:, 0] - grid.x0) / grid.res - 0.5 - c0
            rows = (r1 - 1) - ((pts[:, 1] - grid.y0) / grid.res - 0.5)  # row in the flipped crop
            scr = np.array([fit.point(c, r) for c, r in zip(cols, rows)], dtype=np.int32).reshape(-1, 1, 2)
            if len(scr) > 1:
                cv2.polylines(panel, [scr], False, PATH_COLOR, 1, cv2.LINE_AA)
            arrow = max(6.0, 0.35 / grid.res * fit.scale)
            draw_pose_arrow(panel, tuple(int(v) for v in scr[-1, 0]), _screen_yaw(pts[-1, 2]), arrow)
        return panel


# ---- the whole frame ---------------------------------------------------------------------------------
class FrameComposer:
    """Builds the video frames of one episode; every frame has the same size (`frame_size`)."""

    def __init__(self, scene: Scene, width: int, height: int, max_steps: int, targets, min_height: int = 240):
        self.s = max(1, math.ceil(min_height / height))
        self.pw, self.ph = width * self.s, height * self.s
        self.status_h = 22
        self.max_steps, self.targets = max_steps, tuple(targets)
        picture = ScenePicture(scene)
        aspect = picture.rgb.shape[1] / picture.rgb.shape[0]  # the map panel follows the apartment's shape
        self.mw = int(round(self.ph * min(max(aspect, 4 / 3), 2.2))) // 2 * 2
        self.gt_panel = GroundTruthPanel(scene, self.mw, self.ph, picture)
        self.map_panel = SemanticMapPanel(self.mw, self.ph)

    @property
    def frame_size(self) -> tuple[int, int]:
        """(width, height) of every frame."""
        w = 3 * self.pw + self.mw
        return w + w % 2, self.ph + self.status_h + (self.ph + self.status_h) % 2

    def _up(self, img: np.ndarray) -> np.ndarray:
        if self.s == 1:
            return img
        return cv2.resize(img, (self.pw, self.ph), interpolation=cv2.INTER_NEAREST)

    def frame(self, obs: dict, agent, poses: list, actions: list, found: list) -> np.ndarray:
        smap = getattr(agent, "semantic_map", None)
        if smap is not None:
            mp = self.map_panel.draw(smap, poses, getattr(agent, "goal_mask", None))
        else:
            mp = self.gt_panel.draw(poses)
        rgb = self._up(np.asarray(obs["rgb"], dtype=np.uint8))
        depth = self._up(colour_depth(obs["depth"]))
        labels = self._up(colour_labels(obs["labels"]))
        w, h = self.frame_size
        img = np.full((h, w, 3), 255, dtype=np.uint8)
        x = 0
        for panel in (rgb, depth, labels, mp):
            img[:self.ph, x:x + panel.shape[1]] = panel
            x += panel.shape[1]
        for xs in (self.pw, 2 * self.pw, 3 * self.pw):
            img[:self.ph, xs - 1:xs + 1] = 0
        step = len(actions)
        last = ACTION_NAMES.get(actions[-1], str(actions[-1])) if actions else "-"
        got = [c for _, c, _ in found]
        rest = [c for c in self.targets if c not in got]
        text = (f"step {step}/{self.max_steps}  action {last}  found {len(got)}/{len(self.targets)}: "
                f"{', '.join(got) or '-'}  remaining: {', '.join(rest) or '-'}")
        put_text(img, text, (6, self.ph + 15), 0.45)
        return img


# ---- the trajectory figure ------------------------------------------------------------------------------
def _dim(rgb: np.ndarray, amount: float) -> np.ndarray:
    return (rgb.astype(np.float32) * (1 - amount) + 255 * amount).astype(np.uint8)


def trajectory_figure(scene: Scene, poses, found, targets, caption: str, title: str = "",
                      min_width: int = 900) -> np.ndarray:
    """The paper's Fig. 1 / 3 style picture: path over the apartment, start, numbered finds, legend, metrics.

    poses: (N, 3) [x, y, yaw]; found: (step, class, [x, y]) in the order found; targets: the classes.
    """
    pic = ScenePicture(scene)
    s = max(1, math.ceil(min_width / max(pic.rgb.shape[:2])))
    base = _dim(pic.rgb, 0.45)  # non-target objects fade; targets are redrawn in full colour
    base = cv2.resize(base, (pic.rgb.shape[1] * s, pic.rgb.shape[0] * s), interpolation=cv2.INTER_NEAREST)

    def to_screen(xy) -> np.ndarray:
        return (pic.pixels(xy) + 0.5) * s - 0.5

    targets = tuple(targets)
    for obj in scene.objects:
        if obj["class"] not in targets:
            continue
        corners = to_screen(footprint_corners(obj["position"], obj["size"], obj["yaw"]))
        poly = np.round(corners).astype(np.int32).reshape(-1, 1, 2)
        cv2.fillPoly(base, [poly], catalog.class_by_name(obj["class"]).color, cv2.LINE_AA)
        cv2.polylines(base, [poly], True, (0, 0, 0), 2, cv2.LINE_AA)
    pts = np.asarray(poses, dtype=np.float64).reshape(-1, 3)
    scale = pic.a[0, 0] * s  # pixels per metre
    if len(pts):
        scr = np.round(to_screen(pts[:, :2])).astype(np.int32).reshape(-1, 1, 2)
        if len(scr) > 1:
            cv2.polylines(base, [scr], False, (255, 255, 255), 5, cv2.LINE_AA)
            cv2.polylines(base, [scr], False, PATH_COLOR, 2, cv2.LINE_AA)
        draw_pose_arrow(base, tuple(int(v) for v in scr[-1, 0]), _screen_yaw(pts[-1, 2]), max(8.0, 0.4 * scale))
        sx, sy = (int(v) for v in scr[0, 0])
        r = max(7, int(0.15 * scale))
        tri = np.array([[sx, sy - r], [sx - r, sy + r], [sx + r, sy + r]], dtype=np.int32)
        cv2.fillPoly(base, [tri], START_COLOR, cv2.LINE_AA)
        cv2.polylines(base, [tri], True, (0, 0, 0), 1, cv2.LINE_AA)
        put_text(base, "S", (sx + r + 2, sy + 4), 0.5, (0, 0, 0), 1, outline=(255, 255, 255))
    radius = max(9, int(0.18 * scale))
    for n, (_step, cls, xy) in enumerate(found, 1):
        cx, cy = (int(round(v)) for v in to_screen([xy])[0])
        cv2.circle(base, (cx, cy), radius, catalog.class_by_name(cls).color, -1, cv2.LINE_AA)
        cv2.circle(base, (cx, cy), radius, (0, 0, 0), 2, cv2.LINE_AA)
        label = str(n)
        (tw, th), _ = cv2.getTextSize(label, FONT, 0.55, 2)
        put_text(base, label, (cx - tw // 2, cy + th // 2), 0.55, (255, 255, 255), 2, outline=(0, 0, 0))

    # legend and caption below the map (the figure is at least min_width wide, the map centred)
    h, w = base.shape[:2]
    if w < min_width:
        left = (min_width - w) // 2
        padded = np.full((h, min_width, 3), 255, dtype=np.uint8)
        padded[:, left:left + w] = base
        base, w = padded, min_width
    got = {cls: (n, step) for n, (step, cls, _) in enumerate(found, 1)}
    lines = 1 + (1 if title else 0)
    ncol = max(1, min(4, w // 225))
    legend_h = 34 + 22 * lines + 22 * math.ceil((len(targets) + 3) / ncol)
    out = np.full((h + legend_h, w, 3), 255, dtype=np.uint8)
    out[:h] = base
    y = h + 22
    if title:
        put_text(out, title, (10, y), 0.55, (0, 0, 0), 1)
        y += 22
    entries = []
    for c in targets:
        tag = f"{c}: found #{got[c][0]} at step {got[c][1]}" if c in got else f"{c}: not found"
        entries.append(("box", catalog.class_by_name(c).color, tag))
    entries += [("line", PATH_COLOR, "path"), ("start", START_COLOR, "start"),
                ("circle", (200, 200, 200), "n = n-th target found (at that pose)")]
    col_w = max(1, w // ncol)
    for i, (kind, color, text) in enumerate(entries):
        x0 = 10 + (i % ncol) * col_w
        yy = y + (i // ncol) * 22
        if kind == "box":
            cv2.rectangle(out, (x0, yy - 11), (x0 + 14, yy + 3), color, -1)
            cv2.rectangle(out, (x0, yy - 11), (x0 + 14, yy + 3), (0, 0, 0), 1)
        elif kind == "line":
            cv2.line(out, (x0, yy - 4), (x0 + 14, yy - 4), color, 2, cv2.LINE_AA)
        elif kind == "start":
            tri = np.array([[x0 + 7, yy - 11], [x0, yy + 3], [x0 + 14, yy + 3]], dtype=np.int32)
            cv2.fillPoly(out, [tri], color)
        else:
            cv2.circle(out, (x0 + 7, yy - 4), 7, color, -1, cv2.LINE_AA)
            cv2.circle(out, (x0 + 7, yy - 4), 7, (0, 0, 0), 1, cv2.LINE_AA)
        put_text(out, text, (x0 + 20, yy), 0.45)
    y += 22 * math.ceil(len(entries) / ncol) + 6
    put_text(out, caption, (10, y), 0.5, (0, 0, 0), 1)
    return out


def write_png(path, rgb: np.ndarray) -> None:
    if not cv2.imwrite(str(path), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR)):
        raise RuntimeError(f"cannot write picture {path}")
