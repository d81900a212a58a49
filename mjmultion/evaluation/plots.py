"""Pictures of apartments and episodes: shared drawing helpers, legends, the top-down trajectory figure.

Everything here works in RGB uint8 arrays; only `write_png` converts to BGR. The video frames
of a rollout are composed in `mjmultion.evaluation.frames` from these pieces.

Colours: objects are drawn in their catalogue class colours (`catalog.palette`); what an episode
adds (path, current goal, start, robot) uses black, white and a lime green that lie far from every
class colour (tests/test_video.py checks the distance), so a goal is never mistaken for a chair.

- `trajectory_figure`: the paper's Fig. 1 / 3 style picture: the path over the apartment picture,
  start marked, each target found numbered in the order found at the pose where it was found, the
  target instances outlined in full colour, other objects faded, and a legend saying all of it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from mjmultion import catalog
from mjmultion.camera import DEFAULT_CAMERA
from mjmultion.geometry import footprint_corners
from mjmultion.scene.navgrid import CLUTTER_COLOR, RUG_COLOR
from mjmultion.scene.scene import Scene

DEPTH_MIN, DEPTH_FAR = DEFAULT_CAMERA.depth_range  # metres: the camera's valid depth range (mjmultion.camera)
PATH_COLOR = (0, 0, 0)  # black (with a white halo where it crosses dark walls)
GOAL_COLOR = (0, 255, 0)  # lime: the current goal; no class colour is near it
START_COLOR = (255, 255, 255)  # white triangle, black outline
ROBOT_COLOR = (255, 255, 255)  # white disk, black outline and heading arrow
EXPLORED_COLOR = (225, 225, 225)
OBSTACLE_COLOR = (120, 120, 120)
UNEXPLORED_COLOR = (255, 255, 255)
TEXT_COLOR = (20, 20, 20)
FONT = cv2.FONT_HERSHEY_SIMPLEX
ACTION_NAMES = {0: "stop", 1: "forward", 2: "left", 3: "right"}
FADE = 0.55  # how far non-target objects fade towards white in the trajectory figure


# ---- colour maps ----------------------------------------------------------------------------------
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


# ---- placing and drawing ------------------------------------------------------------------------------
@dataclass(frozen=True)
class Fit:
    """Where a source picture lands in a panel: panel = src * scale + offset (per axis, x = column)."""

    scale: float
    ox: float
    oy: float

    def point(self, col: float, row: float) -> tuple[int, int]:
        return int(round(col * self.scale + self.ox)), int(round(row * self.scale + self.oy))


def fit_into(src: np.ndarray, width: int, height: int, background=UNEXPLORED_COLOR,
             nearest: bool = False) -> tuple[np.ndarray, Fit]:
    """Scale src (keeping its aspect) to fit a width x height panel, centred on a background."""
    h, w = src.shape[:2]
    scale = min(width / w, height / h)
    nw, nh = max(1, int(round(w * scale))), max(1, int(round(h * scale)))
    interp = cv2.INTER_NEAREST if (nearest or scale >= 1) else cv2.INTER_AREA
    small = cv2.resize(src, (nw, nh), interpolation=interp)
    panel = np.empty((height, width) + src.shape[2:], dtype=src.dtype)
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


def text_width(text: str, scale: float = 0.4, thickness: int = 1) -> int:
    return cv2.getTextSize(text, FONT, scale, thickness)[0][0]


def draw_robot(img: np.ndarray, centre: tuple[int, int], yaw_screen: float, length: float) -> None:
    """The robot: a white disk with a black rim and a black heading arrow (yaw_screen: screen angle, y down)."""
    x, y = centre
    r = max(3, int(round(length / 2.5)))
    end = (int(round(x + length * math.cos(yaw_screen))), int(round(y + length * math.sin(yaw_screen))))
    cv2.arrowedLine(img, (x, y), end, (255, 255, 255), 4, cv2.LINE_AA, tipLength=0.45)
    cv2.arrowedLine(img, (x, y), end, (0, 0, 0), 2, cv2.LINE_AA, tipLength=0.45)
    cv2.circle(img, (x, y), r, ROBOT_COLOR, -1, cv2.LINE_AA)
    cv2.circle(img, (x, y), r, (0, 0, 0), 1, cv2.LINE_AA)


def draw_start(img: np.ndarray, centre: tuple[int, int], r: int) -> None:
    """The start: a white triangle with a black outline."""
    sx, sy = centre
    tri = np.array([[sx, sy - r], [sx - r, sy + r], [sx + r, sy + r]], dtype=np.int32)
    cv2.fillPoly(img, [tri], START_COLOR, cv2.LINE_AA)
    cv2.polylines(img, [tri], True, (0, 0, 0), 1, cv2.LINE_AA)


def draw_path(img: np.ndarray, pts: np.ndarray, width: int = 1) -> None:
    """The path so far: black, on a white halo (readable over dark walls)."""
    if len(pts) > 1:
        cv2.polylines(img, [pts], False, (255, 255, 255), width + 2, cv2.LINE_AA)
        cv2.polylines(img, [pts], False, PATH_COLOR, width, cv2.LINE_AA)


# ---- legends ------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class LegendEntry:
    kind: str  # "box", "line", "start", "robot", "goal", "circle"
    color: tuple
    text: str
    bold: bool = False


def class_entries(classes, targets=()) -> list[LegendEntry]:
    """One box per class (catalogue order), targets in bold."""
    ordered = sorted(set(classes), key=catalog.class_id)
    return [LegendEntry("box", catalog.class_by_name(c).color, c, c in targets) for c in ordered]


def _swatch(img: np.ndarray, e: LegendEntry, x0: int, yy: int) -> None:
    if e.kind == "box":
        cv2.rectangle(img, (x0, yy - 10), (x0 + 13, yy + 2), e.color, -1)
        cv2.rectangle(img, (x0, yy - 10), (x0 + 13, yy + 2), (0, 0, 0), 1)
    elif e.kind == "line":
        cv2.line(img, (x0, yy - 4), (x0 + 14, yy - 4), (255, 255, 255), 4, cv2.LINE_AA)
        cv2.line(img, (x0, yy - 4), (x0 + 14, yy - 4), e.color, 2, cv2.LINE_AA)
    elif e.kind == "start":
        draw_start(img, (x0 + 7, yy - 4), 6)
    elif e.kind == "robot":
        draw_robot(img, (x0 + 4, yy - 4), 0.0, 11)
    elif e.kind == "goal":
        cv2.rectangle(img, (x0, yy - 10), (x0 + 13, yy + 2), e.color, -1)
        cv2.rectangle(img, (x0, yy - 10), (x0 + 13, yy + 2), (0, 0, 0), 1)
        cv2.circle(img, (x0 + 7, yy - 4), 9, (0, 0, 0), 1, cv2.LINE_AA)
    else:  # circle
        cv2.circle(img, (x0 + 7, yy - 4), 7, e.color, -1, cv2.LINE_AA)
        cv2.circle(img, (x0 + 7, yy - 4), 7, (0, 0, 0), 1, cv2.LINE_AA)


def column_width(entries, scale: float = 0.4, at_least: int = 0) -> int:
    """A legend column wide enough for its longest entry."""
    return max([at_least] + [30 + text_width(e.text, scale, 2 if e.bold else 1) for e in entries])


def legend_size(entries, width: int, col_w: int, row_h: int = 18) -> tuple[int, int]:
    """(columns, height) of a legend laid out in columns of col_w pixels within width."""
    ncol = max(1, min(len(entries), width // col_w))
    return ncol, row_h * math.ceil(len(entries) / ncol)


def draw_legend(img: np.ndarray, entries, x: int, y: int, width: int, col_w: int, row_h: int = 18,
                scale: float = 0.4) -> int:
    """Legend entries in columns of col_w pixels from (x, y) (top left); returns the height used."""
    ncol, height = legend_size(entries, width, col_w, row_h)
    for i, e in enumerate(entries):
        x0, yy = x + (i % ncol) * col_w, y + (i // ncol) * row_h + 13
        _swatch(img, e, x0, yy)
        put_text(img, e.text, (x0 + 19, yy), scale, TEXT_COLOR, 2 if e.bold else 1)
    return height


def depth_colour_bar(width: int, height: int = 46, far: float = DEPTH_FAR, near: float = DEPTH_MIN) -> np.ndarray:
    """A colour bar of `colour_depth` from 0 to far metres, ticked, with "black: no reading"."""
    img = np.full((height, width, 3), 255, dtype=np.uint8)
    x0, x1, top, bar_h = 8, width - 12, 4, 12
    metres = np.linspace(0.0, far, x1 - x0, dtype=np.float32)
    shown = np.where(metres < near, 0.0, metres)  # nearer than the valid range: no reading
    img[top:top + bar_h, x0:x1] = colour_depth(np.repeat(shown[None], bar_h, axis=0), far)
    cv2.rectangle(img, (x0 - 1, top - 1), (x1, top + bar_h), (0, 0, 0), 1)
    for m in range(0, int(far) + 1):
        tx = x0 + int(round(m / far * (x1 - x0 - 1)))
        cv2.line(img, (tx, top + bar_h), (tx, top + bar_h + 3), (0, 0, 0), 1)
        label = f"{m}"
        put_text(img, label, (tx - text_width(label, 0.35) // 2, top + bar_h + 14), 0.35)
    put_text(img, f"depth (m); black: no reading (under {near:g} m, over {far:g} m, or nothing)",
             (x0, height - 4), 0.35)
    return img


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


def screen_yaw(yaw: float) -> float:
    return -float(yaw)  # north up: y grows upward in the world, downward on screen


def apartment_entries(scene, targets=()) -> list[LegendEntry]:
    """What the top-down picture of a scene (anything with its ``meta``) shows: each class present
    (targets bold), other furniture, rugs, walls."""
    entries = class_entries({o["class"] for o in scene.meta["objects"]}, targets)
    entries.append(LegendEntry("box", CLUTTER_COLOR, "other furniture (not in the catalogue)"))
    if any(c["kind"] == "rug" for c in scene.meta.get("clutter", [])):
        entries.append(LegendEntry("box", RUG_COLOR, "rug"))
    entries.append(LegendEntry("box", catalog.WALL_COLOR, "wall"))
    return entries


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
    base = _dim(pic.rgb, FADE)  # everything fades; target instances are redrawn in full colour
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
        draw_path(base, scr, 2)
        draw_robot(base, tuple(int(v) for v in scr[-1, 0]), screen_yaw(pts[-1, 2]), max(10.0, 0.45 * scale))
        sx, sy = (int(v) for v in scr[0, 0])
        r = max(7, int(0.15 * scale))
        draw_start(base, (sx, sy), r)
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
    targets_e = []
    for c in targets:
        tag = f"target {c}: found #{got[c][0]} at step {got[c][1]}" if c in got else f"target {c}: not found"
        targets_e.append(LegendEntry("box", catalog.class_by_name(c).color, tag, True))
    marks = [LegendEntry("line", PATH_COLOR, "path"), LegendEntry("start", START_COLOR, "start (S)"),
             LegendEntry("robot", ROBOT_COLOR, "robot at the end, heading"),
             LegendEntry("circle", (200, 200, 200), "n: n-th target found, where")]
    faded = [LegendEntry("box", tuple(int(v) for v in _dim(np.array([[e.color]], np.uint8), FADE)[0, 0]), e.text)
             for e in apartment_entries(scene) if e.text not in targets]
    col_w, faded_w = column_width(targets_e + marks, 0.45, 200), column_width(faded, 0.4, 150)
    _, h1 = legend_size(targets_e + marks, w - 20, col_w, 20)
    _, h2 = legend_size(faded, w - 20, faded_w, 18)
    lines = 1 + (1 if title else 0)
    legend_h = 30 + 22 * lines + h1 + 22 + h2
    out = np.full((h + legend_h, w, 3), 255, dtype=np.uint8)
    out[:h] = base
    y = h + 20
    if title:
        put_text(out, title, (10, y), 0.55, (0, 0, 0), 1)
        y += 12
    y += draw_legend(out, targets_e + marks, 10, y, w - 20, col_w, 20, 0.45) + 16
    put_text(out, "faded: the rest of the apartment (not targets)", (10, y), 0.45)
    y += 6 + draw_legend(out, faded, 10, y, w - 20, faded_w, 18, 0.4) + 18
    put_text(out, caption, (10, y), 0.5, (0, 0, 0), 1)
    return out


def write_png(path, rgb: np.ndarray) -> None:
    if not cv2.imwrite(str(path), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR)):
        raise RuntimeError(f"cannot write picture {path}")
