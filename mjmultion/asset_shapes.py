"""Part builders of the furniture assets: one function per style variant.

Every builder takes a `Style` (the shared random generator, used for a few
percent of jitter in sizes and colours) and returns a `Design`: up to three
visual parts (one merged mesh per colour) and up to eight collision primitives.

Conventions of the design frame (`mjmultion.assets` recentres the bounding box
afterwards, so builders only need to be roughly centred): metres, z up from the
floor (z = 0 is the bottom of the object), the front (seat front, screen, doors,
bed foot) faces +x and the back is at -x. Each visual mesh is a union of closed
trimesh primitives (boxes, cylinders, frusta, ellipsoids, tori), so MuJoCo's mesh
volume and inertia computation works; primitives may overlap.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import trimesh
from trimesh import transformations as tf

# ---- materials (linear RGB 0..1) ------------------------------------------------------
WOOD = (0.55, 0.37, 0.22)
DARK_WOOD = (0.33, 0.22, 0.14)
LIGHT_WOOD = (0.76, 0.60, 0.42)
FABRICS = ((0.45, 0.47, 0.50), (0.25, 0.33, 0.48), (0.70, 0.64, 0.55), (0.30, 0.42, 0.32),
           (0.55, 0.24, 0.20))
LINEN = (0.93, 0.92, 0.89)
PORCELAIN = (0.95, 0.95, 0.94)
BLACK = (0.06, 0.06, 0.07)
SCREEN = (0.10, 0.11, 0.15)
FOLIAGE = (0.22, 0.45, 0.18)
DARK_FOLIAGE = (0.17, 0.36, 0.16)
TERRACOTTA = (0.70, 0.38, 0.24)
STEEL = (0.72, 0.73, 0.75)
CHROME = (0.82, 0.83, 0.85)
DARK_GREY = (0.22, 0.22, 0.24)
STONE = (0.58, 0.57, 0.55)
CABINET_WHITE = (0.90, 0.90, 0.88)
PAPER = (0.94, 0.91, 0.82)


# ---- style jitter ---------------------------------------------------------------------
class Style:
    """Deterministic jitter drawn from the one generator passed through generation."""

    def __init__(self, rng: np.random.Generator):
        self.rng = rng

    def j(self, x: float, frac: float = 0.03) -> float:
        """x scaled by a random factor in [1 - frac, 1 + frac]."""
        return float(x * (1.0 + self.rng.uniform(-frac, frac)))

    def color(self, rgb, frac: float = 0.05) -> tuple[float, float, float, float]:
        """rgba with the brightness jittered by up to `frac` and the hue only very slightly."""
        scale = 1.0 + self.rng.uniform(-frac, frac) + self.rng.uniform(-0.012, 0.012, 3)
        c = np.clip(np.asarray(rgb, float) * scale, 0.0, 1.0)
        return (*(round(float(v), 3) for v in c), 1.0)

    def pick(self, options):
        return options[int(self.rng.integers(len(options)))]


# ---- design containers ----------------------------------------------------------------
@dataclass
class Col:
    """A collision primitive in MJCF terms: pos and size (half sizes; cylinders along z)."""

    kind: str  # "box" | "cylinder" | "capsule"
    pos: tuple[float, float, float]
    size: tuple[float, ...]

    def half_extents(self) -> np.ndarray:
        if self.kind == "box":
            return np.asarray(self.size, float)
        r, h = self.size
        return np.array([r, r, h + (r if self.kind == "capsule" else 0.0)])


@dataclass
class Part:
    """One visual mesh: its default colour, its primitives and its material family."""

    rgba: tuple[float, float, float, float]
    meshes: list[trimesh.Trimesh]
    material: str  # a family of `mjmultion.assets.MATERIAL_PALETTES` ("wood", "fabric", ...)


@dataclass
class Design:
    parts: list[Part]
    cols: list[Col]  # may be empty only for placement "floor" (rugs: the robot drives over them)
    placement: str  # "wall" | "free" | "corner" | "surface" | "floor"
    surface_height: float | None = None  # z of a usable flat top, in the design frame
    # open shelf levels (z of the board top, free height above it), in the design frame
    shelves: list[tuple[float, float]] = field(default_factory=list)


# ---- closed primitives ----------------------------------------------------------------
def _mesh(m: trimesh.Trimesh) -> trimesh.Trimesh:
    return trimesh.Trimesh(np.asarray(m.vertices, float), np.asarray(m.faces, np.int64), process=False)


def box(x0, x1, y0, y1, z0, z1, yaw: float = 0.0, about=(0.0, 0.0)) -> trimesh.Trimesh:
    """Axis-aligned box from its extents, optionally turned by `yaw` about (x, y) = `about`."""
    t = tf.translation_matrix([(x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2])
    if yaw:
        t = tf.rotation_matrix(yaw, [0, 0, 1], [about[0], about[1], 0]) @ t
    return _mesh(trimesh.creation.box([x1 - x0, y1 - y0, z1 - z0], transform=t))


def frustum(x, y, z0, z1, r0, r1, sections=16, sx=1.0, sy=1.0) -> trimesh.Trimesh:
    """Vertical truncated cone, radius r0 at z0 and r1 at z1 (elliptic with sx, sy)."""
    m = trimesh.creation.cylinder(radius=1.0, height=z1 - z0, sections=sections)
    v = np.asarray(m.vertices, float).copy()
    r = np.where(v[:, 2] > 0, r1, r0)
    v[:, 0] = x + v[:, 0] * r * sx
    v[:, 1] = y + v[:, 1] * r * sy
    v[:, 2] += (z0 + z1) / 2
    return trimesh.Trimesh(v, np.asarray(m.faces, np.int64), process=False)


def cyl(x, y, z0, z1, r, sections=16, sx=1.0, sy=1.0) -> trimesh.Trimesh:
    """Vertical cylinder (elliptic with sx, sy)."""
    return frustum(x, y, z0, z1, r, r, sections, sx, sy)


def cyl_along(axis: str, a0, a1, c1, c2, r, sections=12) -> trimesh.Trimesh:
    """Horizontal cylinder along 'x' (c1, c2 = y, z) or 'y' (c1, c2 = x, z) from a0 to a1."""
    m = cyl(0.0, 0.0, -(a1 - a0) / 2, (a1 - a0) / 2, r, sections)
    mid = (a0 + a1) / 2
    if axis == "x":
        t = tf.translation_matrix([mid, c1, c2]) @ tf.rotation_matrix(np.pi / 2, [0, 1, 0])
    else:
        t = tf.translation_matrix([c1, mid, c2]) @ tf.rotation_matrix(-np.pi / 2, [1, 0, 0])
    return m.apply_transform(t)


def ellipsoid(center, radii, subdiv=1, rot=None) -> trimesh.Trimesh:
    """Icosphere scaled to `radii`, then rotated by the 4x4 `rot` about its centre."""
    m = _mesh(trimesh.creation.icosphere(subdivisions=subdiv, radius=1.0))
    m.vertices = np.asarray(m.vertices) * np.asarray(radii, float)
    if rot is not None:
        m.apply_transform(rot)
    return m.apply_translation(center)


def torus(center, major, minor, axis="z", sections=(12, 6)) -> trimesh.Trimesh:
    m = _mesh(trimesh.creation.torus(major, minor, major_sections=sections[0], minor_sections=sections[1]))
    if axis == "x":
        m.apply_transform(tf.rotation_matrix(np.pi / 2, [0, 1, 0]))
    elif axis == "y":
        m.apply_transform(tf.rotation_matrix(np.pi / 2, [1, 0, 0]))
    return m.apply_translation(center)


def col_box(x0, x1, y0, y1, z0, z1) -> Col:
    return Col("box", ((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2),
               ((x1 - x0) / 2, (y1 - y0) / 2, (z1 - z0) / 2))


def col_cyl(x, y, z0, z1, r) -> Col:
    return Col("cylinder", (x, y, (z0 + z1) / 2), (r, (z1 - z0) / 2))


# ---- chairs ---------------------------------------------------------------------------
def chair_0(s: Style) -> Design:
    """Four-leg wooden dining chair with a vertical-slat back and a thin seat pad."""
    d, w, h, top = s.j(0.44), s.j(0.46), s.j(0.45), s.j(0.9)
    leg, seat_t, pad = 0.04, 0.035, 0.02
    x0, x1, y0, y1 = -d / 2, d / 2, -w / 2, w / 2
    seat_z = h - pad  # top of the wooden seat board
    wood = [box(x1 - leg, x1, y0, y0 + leg, 0, seat_z - seat_t),
            box(x1 - leg, x1, y1 - leg, y1, 0, seat_z - seat_t),
            box(x0, x0 + leg, y0, y0 + leg, 0, top), box(x0, x0 + leg, y1 - leg, y1, 0, top),
            box(x0, x1, y0, y1, seat_z - seat_t, seat_z),
            box(x0 + leg, x1 - leg, y0 + 0.01, y0 + 0.03, 0.14, 0.17),  # side stretchers
            box(x0 + leg, x1 - leg, y1 - 0.03, y1 - 0.01, 0.14, 0.17),
            box(x0 + 0.005, x0 + 0.03, y0 + leg, y1 - leg, top - 0.1, top - 0.02)]  # top rail
    for yc in (-0.1, 0.0, 0.1):
        wood.append(box(x0 + 0.01, x0 + 0.028, yc - 0.02, yc + 0.02, seat_z, top - 0.1))
    cushion = [box(x0 + leg, x1 - 0.01, y0 + 0.02, y1 - 0.02, seat_z, h)]
    cols = [col_box(x1 - leg, x1, y0, y0 + leg, 0, seat_z - seat_t),
            col_box(x1 - leg, x1, y1 - leg, y1, 0, seat_z - seat_t),
            col_box(x0, x0 + leg, y0, y0 + leg, 0, seat_z - seat_t),
            col_box(x0, x0 + leg, y1 - leg, y1, 0, seat_z - seat_t),
            col_box(x0, x1, y0, y1, seat_z - seat_t, h), col_box(x0, x0 + leg, y0, y1, h, top)]
    return Design([Part(s.color(s.pick((WOOD, DARK_WOOD, LIGHT_WOOD))), wood, "wood"),
                   Part(s.color(s.pick(FABRICS)), cushion, "fabric")], cols, "free")


def chair_1(s: Style) -> Design:
    """Upholstered armchair: boxy body, wide arms, loose seat and back cushions, short legs."""
    d, w, top = s.j(0.78), s.j(0.76), s.j(0.86)
    x0, x1, y0, y1 = -d / 2, d / 2, -w / 2, w / 2
    arm, back, leg_h, base_top, seat = 0.14, 0.16, 0.12, 0.36, 0.45
    frame = [box(x0, x1, y0, y1, leg_h, base_top),
             box(x0, x1, y0, y0 + arm, base_top, 0.62), box(x0, x1, y1 - arm, y1, base_top, 0.62),
             box(x0, x0 + back, y0 + arm, y1 - arm, base_top, top)]
    cushions = [box(x0 + back, x1 - 0.01, y0 + arm, y1 - arm, base_top, seat),
                box(x0 + back, x0 + back + 0.1, y0 + arm + 0.01, y1 - arm - 0.01, seat, top - 0.06)]
    legs = [frustum(x, y, 0, leg_h, 0.018, 0.025, 12)
            for x in (x0 + 0.06, x1 - 0.06) for y in (y0 + 0.06, y1 - 0.06)]
    fabric = s.pick(FABRICS)
    cols = [col_box(x0, x1, y0, y1, 0, seat), col_box(x0, x0 + back, y0, y1, seat, top),
            col_box(x0 + back, x1, y0, y0 + arm, seat, 0.62),
            col_box(x0 + back, x1, y1 - arm, y1, seat, 0.62)]
    return Design([Part(s.color(fabric), frame, "fabric"), Part(s.color(np.asarray(fabric) * 1.12), cushions, "fabric"),
                   Part(s.color(DARK_WOOD), legs, "wood")], cols, "free")


def chair_2(s: Style) -> Design:
    """Office swivel chair: five-star base on casters, gas column, seat, backrest, arms."""
    reach, h, top = s.j(0.3), s.j(0.48), s.j(1.02)
    sd, sw = 0.46, 0.48
    base, plastic = [cyl(0, 0, 0.06, 0.11, 0.05, 12), cyl(0, 0, 0.11, h - 0.08, 0.025, 12)], []
    for k in range(5):
        a = np.pi + k * 2 * np.pi / 5  # one leg straight back, for stability
        base.append(box(0, reach, -0.022, 0.022, 0.07, 0.1, yaw=a))
        plastic.append(cyl(reach * np.cos(a) * 0.93, reach * np.sin(a) * 0.93, 0, 0.075, 0.025, 12))
    bx = -sd / 2  # back edge of the seat
    fabric = [box(-sd / 2, sd / 2, -sw / 2, sw / 2, h - 0.08, h),
              box(bx - 0.02, bx + 0.04, -0.22, 0.22, h + 0.12, top)]
    plastic += [box(bx - 0.01, bx + 0.02, -0.04, 0.04, h - 0.08, h + 0.14),  # back support
                box(-0.05, 0.0, -sw / 2 - 0.01, -sw / 2 + 0.02, h, h + 0.2),
                box(-0.05, 0.0, sw / 2 - 0.02, sw / 2 + 0.01, h, h + 0.2),
                box(-0.15, 0.1, -sw / 2 - 0.02, -sw / 2 + 0.04, h + 0.2, h + 0.23),
                box(-0.15, 0.1, sw / 2 - 0.04, sw / 2 + 0.02, h + 0.2, h + 0.23)]
    cols = [col_cyl(0, 0, 0, 0.11, reach * np.cos(np.pi / 5)), col_cyl(0, 0, 0.11, h - 0.08, 0.03),
            col_box(-sd / 2, sd / 2, -sw / 2, sw / 2, h - 0.08, h),
            col_box(bx - 0.02, bx + 0.04, -0.22, 0.22, h, top),
            col_box(-0.15, 0.1, -sw / 2 - 0.02, -sw / 2 + 0.04, h, h + 0.23),
            col_box(-0.15, 0.1, sw / 2 - 0.04, sw / 2 + 0.02, h, h + 0.23)]
    return Design([Part(s.color(s.pick((BLACK, FABRICS[1], FABRICS[0]))), fabric, "fabric"),
                   Part(s.color(DARK_GREY), plastic, "plastic"), Part(s.color(CHROME), base, "metal")], cols, "free")


# ---- couches --------------------------------------------------------------------------
def couch_0(s: Style) -> Design:
    """Three-seat sofa: box frame and arms, three seat and three back cushions, wooden feet."""
    d, w, top = s.j(0.92), s.j(2.0), s.j(0.85)
    x0, x1, y0, y1 = -d / 2, d / 2, -w / 2, w / 2
    arm, back, leg_h, base_top, seat = 0.18, 0.2, 0.1, 0.4, 0.52
    frame = [box(x0, x1, y0, y1, leg_h, base_top),
             box(x0, x1, y0, y0 + arm, base_top, 0.63), box(x0, x1, y1 - arm, y1, base_top, 0.63),
             box(x0, x0 + back, y0 + arm, y1 - arm, base_top, top)]
    cushions, cw = [], (w - 2 * arm) / 3
    for i in range(3):
        ya, yb = y0 + arm + i * cw + 0.005, y0 + arm + (i + 1) * cw - 0.005
        cushions += [box(x0 + back, x1 - 0.01, ya, yb, base_top, seat),
                     box(x0 + back, x0 + back + 0.15, ya, yb, seat, top - 0.05)]
    legs = [cyl(x, y, 0, leg_h, 0.025, 12) for x in (x0 + 0.06, x1 - 0.06) for y in (y0 + 0.06, y1 - 0.06)]
    fabric = s.pick(FABRICS)
    cols = [col_box(x0, x1, y0, y1, 0, seat), col_box(x0, x0 + back + 0.15, y0 + arm, y1 - arm, seat, top),
            col_box(x0, x1, y0, y0 + arm, seat, 0.63), col_box(x0, x1, y1 - arm, y1, seat, 0.63)]
    return Design([Part(s.color(fabric), frame, "fabric"), Part(s.color(np.asarray(fabric) * 1.1), cushions, "fabric"),
                   Part(s.color(DARK_WOOD), legs, "wood")], cols, "wall")


def couch_1(s: Style) -> Design:
    """Two-seat loveseat with rolled arms and back, throw pillows and slim metal legs."""
    d, w, top = s.j(0.86), s.j(1.5), s.j(0.84)
    x0, x1, y0, y1 = -d / 2, d / 2, -w / 2, w / 2
    arm, back, leg_h, base_top, seat = 0.16, 0.18, 0.14, 0.42, 0.53
    ra, rb = arm / 2, back / 2
    frame = [box(x0, x1, y0 + arm, y1 - arm, leg_h, base_top),
             box(x0, x1, y0, y0 + arm, leg_h, 0.56), box(x0, x1, y1 - arm, y1, leg_h, 0.56),
             cyl_along("x", x0, x1, y0 + ra, 0.56, ra), cyl_along("x", x0, x1, y1 - ra, 0.56, ra),
             box(x0, x0 + back, y0 + arm, y1 - arm, base_top, top - rb),
             cyl_along("y", y0 + arm, y1 - arm, x0 + rb, top - rb, rb)]
    cw = (w - 2 * arm) / 2
    cushions = [box(x0 + back, x1 - 0.01, y0 + arm + i * cw + 0.005, y0 + arm + (i + 1) * cw - 0.005,
                    base_top, seat) for i in range(2)]
    for side in (-1, 1):  # pillows leaning back in the corners, turned a little
        yc = side * (w / 2 - arm - 0.14)
        rot = tf.rotation_matrix(-0.3, [0, 1, 0]) @ tf.rotation_matrix(side * 0.2, [0, 0, 1])
        cushions.append(ellipsoid((x0 + back + 0.07, yc, seat + 0.18), (0.06, 0.2, 0.18), 1, rot))
    legs = [frustum(x, y, 0, leg_h, 0.012, 0.02, 12)
            for x in (x0 + 0.05, x1 - 0.05) for y in (y0 + 0.05, y1 - 0.05)]
    cols = [col_box(x0, x1, y0, y1, 0, seat), col_box(x0, x0 + back, y0 + arm, y1 - arm, seat, top),
            col_box(x0, x1, y0, y0 + arm, seat, 0.56 + ra), col_box(x0, x1, y1 - arm, y1, seat, 0.56 + ra)]
    fabric = s.pick(FABRICS)
    pillow = FABRICS[(FABRICS.index(fabric) + 2) % len(FABRICS)]
    return Design([Part(s.color(fabric), frame, "fabric"), Part(s.color(pillow), cushions, "fabric"),
                   Part(s.color(BLACK), legs, "metal")],
                  cols, "wall")


# ---- beds -----------------------------------------------------------------------------
def bed_0(s: Style) -> Design:
    """Double platform bed with a tall headboard, mattress, two pillows and a duvet."""
    length, w, head_h = s.j(2.05), s.j(1.62), s.j(1.05)
    x0, x1, y0, y1 = -length / 2, length / 2, -w / 2, w / 2
    hb, frame_top, mat_top = 0.06, 0.32, 0.56
    wood = [box(x0 + 0.1, x1 - 0.05, y0 + 0.05, y1 - 0.05, 0, 0.08),
            box(x0 + hb, x1, y0, y1, 0.08, frame_top),
            box(x0, x0 + hb, y0, y1, 0, head_h)]
    bedding = [box(x0 + hb + 0.02, x1 - 0.02, y0 + 0.02, y1 - 0.02, frame_top, mat_top)]
    for yc in (-w / 4, w / 4):
        bedding.append(ellipsoid((x0 + hb + 0.26, yc, mat_top + 0.03), (0.2, w / 4 - 0.04, 0.08), 1))
    fold = x0 + hb + 0.52
    duvet = [box(fold, x1, y0, y1, frame_top - 0.02, mat_top + 0.03),
             box(fold - 0.15, fold + 0.05, y0 + 0.005, y1 - 0.005, frame_top, mat_top + 0.05)]
    cols = [col_box(x0 + hb, x1, y0, y1, 0, mat_top + 0.05), col_box(x0, x0 + hb, y0, y1, 0, head_h)]
    return Design([Part(s.color(s.pick((WOOD, DARK_WOOD, FABRICS[0]))), wood, "wood"),
                   Part(s.color(LINEN), bedding, "linen"),
                   Part(s.color(s.pick(FABRICS)), duvet, "fabric")], cols, "wall")


def bed_1(s: Style) -> Design:
    """Single frame bed on four posts, spindle headboard, low footboard, mattress, blanket."""
    length, w, head_h = s.j(2.02), s.j(0.98), s.j(0.95)
    x0, x1, y0, y1 = -length / 2, length / 2, -w / 2, w / 2
    p, foot_h, mat0, mat_top = 0.05, 0.62, 0.33, 0.55
    frame = [box(x0, x0 + p, y0, y0 + p, 0, head_h), box(x0, x0 + p, y1 - p, y1, 0, head_h),
             box(x1 - p, x1, y0, y0 + p, 0, foot_h), box(x1 - p, x1, y1 - p, y1, 0, foot_h),
             box(x0 + p, x1 - p, y0 + 0.005, y0 + 0.03, 0.22, mat0),
             box(x0 + p, x1 - p, y1 - 0.03, y1 - 0.005, 0.22, mat0),
             box(x0 + 0.01, x0 + 0.04, y0 + p, y1 - p, head_h - 0.08, head_h - 0.02),
             box(x0 + 0.01, x0 + 0.04, y0 + p, y1 - p, 0.3, 0.36),
             box(x1 - 0.04, x1 - 0.01, y0 + p, y1 - p, 0.3, foot_h - 0.04)]
    for i in range(1, 6):
        yc = y0 + p + i * (w - 2 * p) / 6
        frame.append(box(x0 + 0.015, x0 + 0.035, yc - 0.012, yc + 0.012, 0.36, head_h - 0.08))
    bedding = [box(x0 + p, x1 - p, y0 + 0.03, y1 - 0.03, mat0, mat_top),
               ellipsoid((x0 + p + 0.25, 0, mat_top + 0.03), (0.18, w / 2 - 0.12, 0.07), 1)]
    blanket = [box(x0 + 0.75, x1 - p - 0.01, y0 + 0.01, y1 - 0.01, 0.4, mat_top + 0.025)]
    cols = [col_box(x0 + p, x1, y0, y1, 0, foot_h), col_box(x0, x0 + p, y0, y1, 0, head_h)]
    return Design([Part(s.color(s.pick((LIGHT_WOOD, WOOD, BLACK))), frame, "wood"),
                   Part(s.color(LINEN), bedding, "linen"),
                   Part(s.color(s.pick(FABRICS)), blanket, "fabric")], cols, "wall")


# ---- toilets --------------------------------------------------------------------------
def toilet_0(s: Style) -> Design:
    """Close-coupled toilet: pedestal, bowl, closed seat lid, cistern with lid and button."""
    bx, by = s.j(0.25), s.j(0.18)  # bowl half length / half width at the rim
    tank_h = s.j(0.36)
    c = 0.08  # bowl centre x
    bowl = [frustum(c - 0.03, 0, 0, 0.3, 1, 1.35, 16, 0.13, 0.11),
            frustum(c, 0, 0.28, 0.4, 1, 1.25, 16, bx / 1.25, by / 1.25),
            box(-0.2, 0.0, -0.1, 0.1, 0.04, 0.42),
            box(-0.35, -0.17, -0.2, 0.2, 0.38, 0.38 + tank_h),
            box(-0.355, -0.16, -0.205, 0.205, 0.38 + tank_h, 0.41 + tank_h),
            cyl(-0.26, 0, 0.41 + tank_h, 0.42 + tank_h, 0.022, 12)]
    seat = [cyl(c, 0, 0.4, 0.44, 1, 16, bx + 0.005, by + 0.005), box(-0.17, c, -0.13, 0.13, 0.4, 0.44)]
    cols = [col_box(-0.17, c + bx, -by, by, 0, 0.44),
            col_box(-0.355, -0.16, -0.205, 0.205, 0.38, 0.42 + tank_h)]
    return Design([Part(s.color(PORCELAIN, 0.01), bowl, "porcelain"),
                   Part(s.color((0.97, 0.97, 0.96), 0.01), seat, "porcelain")],
                  cols, "wall")


def toilet_1(s: Style) -> Design:
    """Wall-hung style compact toilet: floor-standing pre-wall box, cantilevered bowl, flush plate."""
    top, bowl_front = s.j(0.82), s.j(0.3)
    x0, xw = -0.3, -0.15  # back of the box, its front face
    wall = [box(x0, xw, -0.2, 0.2, 0, top)]
    bowl = [box(xw, bowl_front - 0.15, -0.17, 0.17, 0.29, 0.4),
            cyl(bowl_front - 0.15, 0, 0.29, 0.4, 1, 16, 0.15, 0.17),
            frustum(0.05, 0, 0.24, 0.29, 1, 1.5, 16, 0.13, 0.1),
            box(xw, bowl_front - 0.2, -0.17, 0.17, 0.4, 0.43),
            cyl(bowl_front - 0.2, 0, 0.4, 0.43, 1, 16, 0.2, 0.17)]
    plate = [box(xw, xw + 0.012, -0.11, 0.11, top - 0.22, top - 0.07)]
    cols = [col_box(x0, xw, -0.2, 0.2, 0, top), col_box(xw, bowl_front, -0.17, 0.17, 0.24, 0.43)]
    return Design([Part(s.color(PORCELAIN, 0.01), bowl, "porcelain"), Part(s.color((0.8, 0.8, 0.78)), wall, "paint"),
                   Part(s.color(CHROME), plate, "metal")], cols, "wall")


# ---- tvs ------------------------------------------------------------------------------
def _screen(sw: float, z0: float, sh: float, xb: float) -> tuple[list, list]:
    """Bezel panel (back at xb, 4 cm thick) and the glass in front of it, facing +x."""
    bezel = [box(xb, xb + 0.04, -sw / 2, sw / 2, z0, z0 + sh)]
    glass = [box(xb + 0.04, xb + 0.043, -sw / 2 + 0.012, sw / 2 - 0.012, z0 + 0.012, z0 + sh - 0.02)]
    return bezel, glass


def tv_0(s: Style) -> Design:
    """Flat screen on a small foot stand, on a low wooden media cabinet with three fronts."""
    cw, cd, ch, sw = s.j(1.3), s.j(0.42), s.j(0.48), s.j(1.12)
    sh = sw * 0.58
    x0, x1 = -cd / 2, cd / 2
    wood = [box(x0, x1 - 0.01, -cw / 2, cw / 2, 0.06, ch)]
    wood += [cyl(x, y, 0, 0.06, 0.02, 12)
             for x in (x0 + 0.05, x1 - 0.06) for y in (-cw / 2 + 0.06, cw / 2 - 0.06)]
    black = [box(-0.11, 0.06, -0.16, 0.16, ch, ch + 0.015), box(-0.05, -0.02, -0.03, 0.03, ch, ch + 0.08)]
    third = cw / 3
    for i in range(3):
        ya, yb = -cw / 2 + i * third + 0.004, -cw / 2 + (i + 1) * third - 0.004
        wood.append(box(x1 - 0.01, x1, ya, yb, 0.08, ch - 0.02))
        black.append(box(x1, x1 + 0.012, (ya + yb) / 2 - 0.06, (ya + yb) / 2 + 0.06, ch - 0.07, ch - 0.055))
    bezel, glass = _screen(sw, ch + 0.06, sh, -0.06)
    cols = [col_box(x0, x1, -cw / 2, cw / 2, 0, ch),
            col_box(-0.11, -0.017, -sw / 2, sw / 2, ch, ch + 0.06 + sh)]
    return Design([Part(s.color(s.pick((WOOD, DARK_WOOD, LIGHT_WOOD))), wood, "wood"),
                   Part(s.color(BLACK), black + bezel, "plastic"),
                   Part(s.color(SCREEN, 0.02), glass, "screen")], cols, "wall")


def tv_1(s: Style) -> Design:
    """Larger flat screen on a floor pedestal: base plate, column, screen at viewing height."""
    sw, z0 = s.j(1.2), s.j(0.55)
    sh = sw * 0.57
    stand = [box(-0.2, 0.2, -0.3, 0.3, 0, 0.03), box(-0.12, -0.06, -0.05, 0.05, 0.03, z0 + sh - 0.1),
             box(-0.1, -0.06, -0.15, 0.15, z0 + 0.15, z0 + 0.35)]
    bezel, glass = _screen(sw, z0, sh, -0.06)
    cols = [col_box(-0.2, 0.2, -0.3, 0.3, 0, 0.03), col_box(-0.12, -0.06, -0.05, 0.05, 0.03, z0),
            col_box(-0.12, -0.017, -sw / 2, sw / 2, z0, z0 + sh)]
    return Design([Part(s.color(DARK_GREY), stand, "metal"), Part(s.color(BLACK), bezel, "plastic"),
                   Part(s.color(SCREEN, 0.02), glass, "screen")],
                  cols, "wall")


# ---- potted plants --------------------------------------------------------------------
def potted_plant_0(s: Style) -> Design:
    """Bushy plant: a round cluster of leaf balls over a tapered terracotta pot with a rim."""
    r0, r1, ph = s.j(0.13), s.j(0.17), s.j(0.36)
    pot = [frustum(0, 0, 0, ph - 0.03, r0, r1), cyl(0, 0, ph - 0.04, ph, r1 + 0.015)]
    foliage = [ellipsoid((0, 0, ph + 0.24), (0.2, 0.2, 0.22))]
    for k in range(4):
        a = k * np.pi / 2 + s.rng.uniform(-0.3, 0.3)
        rr = s.j(0.08, 0.2)
        foliage.append(ellipsoid((rr * np.cos(a), rr * np.sin(a), ph + s.j(0.22, 0.3)),
                                 (s.j(0.14, 0.1),) * 3))
    foliage.append(ellipsoid((0, 0, ph + 0.42), (0.15, 0.15, s.j(0.17))))
    fol_top = max(float(m.vertices[:, 2].max()) for m in foliage)
    lo = np.min([m.vertices[:, :2].min(0) for m in foliage], axis=0)
    hi = np.max([m.vertices[:, :2].max(0) for m in foliage], axis=0)
    r_fol = min(float((-lo).min()), float(hi.min())) * 0.9  # a cylinder inside the leaves' footprint
    cols = [col_cyl(0, 0, 0, ph, r1 + 0.015), col_cyl(0, 0, ph, fol_top, r_fol)]
    return Design([Part(s.color(TERRACOTTA), pot, "ceramic"), Part(s.color(FOLIAGE), foliage, "foliage")],
                  cols, "corner")


def potted_plant_1(s: Style) -> Design:
    """Tall slim snake plant: upright blade leaves fanning out of a square planter."""
    half, ph = s.j(0.15), s.j(0.42)
    planter = [box(-half + 0.01, half - 0.01, -half + 0.01, half - 0.01, 0, ph - 0.03),
               box(-half, half, -half, half, ph - 0.03, ph)]
    leaves = []
    for k in range(7):
        yaw = k * 2 * np.pi / 7 + s.rng.uniform(-0.2, 0.2)
        tilt = 0.0 if k == 0 else s.rng.uniform(0.06, 0.16)
        hz = s.j(0.42 if k == 0 else 0.34, 0.12)
        rot = tf.rotation_matrix(yaw, [0, 0, 1]) @ tf.rotation_matrix(tilt, [0, 1, 0])
        off = 0.0 if k == 0 else 0.05
        base = (off * np.cos(yaw), off * np.sin(yaw), ph - 0.02)
        leaf = ellipsoid((0, 0, hz), (0.015, 0.05, hz), 1).apply_transform(rot).apply_translation(base)
        leaves.append(leaf)
    top = max(float(m.vertices[:, 2].max()) for m in leaves)
    cols = [col_box(-half, half, -half, half, 0, ph), col_box(-0.08, 0.08, -0.08, 0.08, ph, top)]
    color = s.pick(((0.88, 0.88, 0.86), DARK_GREY, TERRACOTTA))
    return Design([Part(s.color(color), planter, "ceramic"), Part(s.color(DARK_FOLIAGE), leaves, "foliage")],
                  cols, "corner")


# ---- tables ---------------------------------------------------------------------------
def dining_table_0(s: Style) -> Design:
    """Rectangular four-leg dining table with aprons."""
    d, w, h = s.j(0.9), s.j(1.4), s.j(0.75)
    x0, x1, y0, y1 = -d / 2, d / 2, -w / 2, w / 2
    t, leg, inset, ap = 0.035, 0.06, 0.04, 0.08
    lx0, lx1, ly0, ly1 = x0 + inset, x1 - inset, y0 + inset, y1 - inset
    under = h - t
    wood = [box(x0, x1, y0, y1, under, h)]
    legs = [(lx0, ly0), (lx0, ly1 - leg), (lx1 - leg, ly0), (lx1 - leg, ly1 - leg)]
    wood += [box(x, x + leg, y, y + leg, 0, under) for x, y in legs]
    wood += [box(lx0 + 0.01, lx0 + 0.035, ly0 + leg, ly1 - leg, under - ap, under),
             box(lx1 - 0.035, lx1 - 0.01, ly0 + leg, ly1 - leg, under - ap, under),
             box(lx0 + leg, lx1 - leg, ly0 + 0.01, ly0 + 0.035, under - ap, under),
             box(lx0 + leg, lx1 - leg, ly1 - 0.035, ly1 - 0.01, under - ap, under)]
    cols = [col_box(x0, x1, y0, y1, under - ap, h)]
    cols += [col_box(x, x + leg, y, y + leg, 0, under - ap) for x, y in legs]
    return Design([Part(s.color(s.pick((WOOD, DARK_WOOD, LIGHT_WOOD))), wood, "wood")], cols, "free", h)


def dining_table_1(s: Style) -> Design:
    """Round pedestal dining table: disc top, column, disc foot."""
    r, h = s.j(0.5), s.j(0.75)
    t = 0.035
    top = [cyl(0, 0, h - t, h, r, 24), cyl(0, 0, h - t - 0.03, h - t, 0.2, 16)]
    stand = [cyl(0, 0, 0.0, 0.03, 0.28, 16), frustum(0, 0, 0.03, 0.15, 0.2, 0.07, 16),
             cyl(0, 0, 0.15, h - t - 0.03, 0.055, 12)]
    cols = [col_cyl(0, 0, h - t - 0.03, h, r), col_cyl(0, 0, 0.15, h - t - 0.03, 0.06),
            col_cyl(0, 0, 0, 0.15, 0.28)]
    return Design([Part(s.color(s.pick((WOOD, LIGHT_WOOD))), top, "wood"),
                   Part(s.color(s.pick((BLACK, DARK_WOOD))), stand, "metal")],
                  cols, "free", h)


# ---- kitchen --------------------------------------------------------------------------
def oven(s: Style) -> Design:
    """Free-standing cooker: steel body, glass-windowed door with bar handle, knobs, ceramic hob."""
    w, h = s.j(0.6, 0.02), s.j(0.9, 0.02)
    x0, xf, y0, y1 = -0.3, 0.28, -w / 2, w / 2
    hob = h - 0.015
    steel = [box(x0, xf, y0, y1, 0, hob), box(xf, xf + 0.02, y0 + 0.005, y1 - 0.005, 0.09, h - 0.16),
             box(xf, xf + 0.02, y0 + 0.005, y1 - 0.005, 0.005, 0.075),
             box(xf + 0.02, xf + 0.05, y0 + 0.07, y0 + 0.09, h - 0.2, h - 0.18),
             box(xf + 0.02, xf + 0.05, y1 - 0.09, y1 - 0.07, h - 0.2, h - 0.18),
             cyl_along("y", y0 + 0.06, y1 - 0.06, xf + 0.05, h - 0.19, 0.012)]
    for xc, yc, rr in ((-0.15, -0.15, 0.09), (-0.15, 0.15, 0.07), (0.1, -0.15, 0.07), (0.1, 0.15, 0.09)):
        steel.append(cyl(xc, yc, hob, h + 0.002, rr, 16))
    black = [box(x0, xf, y0, y1, hob - 0.01, h), box(xf, xf + 0.022, y0 + 0.005, y1 - 0.005, h - 0.15, hob),
             box(xf + 0.02, xf + 0.023, y0 + 0.1, y1 - 0.1, 0.25, h - 0.3)]
    for i in range(5):
        black.append(cyl_along("x", xf + 0.02, xf + 0.04, y0 + 0.1 + i * (w - 0.2) / 4, h - 0.08, 0.018))
    cols = [col_box(x0, xf + 0.04, y0, y1, 0, h)]
    return Design([Part(s.color(STEEL, 0.02), steel, "appliance"), Part(s.color(BLACK), black, "plastic")],
                  cols, "wall")


def _base_cabinet(w: float, h: float, doors: int, drawers: bool):
    """Kitchen base unit (carcass, recessed plinth, fronts, bar handles) and its stone worktop."""
    x0, xf, y0, y1 = -0.3, 0.27, -w / 2, w / 2
    top_z = h - 0.04
    body = [box(x0, xf - 0.06, y0 + 0.01, y1 - 0.01, 0, 0.1), box(x0, xf, y0, y1, 0.1, top_z)]
    handles, door_top = [], top_z - (0.17 if drawers else 0.02)
    dw = w / doors
    for i in range(doors):
        ya, yb = y0 + i * dw + 0.003, y0 + (i + 1) * dw - 0.003
        body.append(box(xf, xf + 0.018, ya, yb, 0.11, door_top - 0.005))
        yh = yb - 0.05 if i % 2 == 0 else ya + 0.05
        handles.append(box(xf + 0.018, xf + 0.035, yh - 0.008, yh + 0.008, door_top - 0.2, door_top - 0.05))
        if drawers:
            body.append(box(xf, xf + 0.018, ya, yb, door_top, top_z - 0.01))
            handles.append(cyl_along("y", (ya + yb) / 2 - 0.1, (ya + yb) / 2 + 0.1, xf + 0.024, top_z - 0.06,
                                     0.008))
    worktop = [box(x0, xf + 0.05, y0, y1, top_z, h)]
    return body, handles, worktop, (x0, xf + 0.05, y0, y1, top_z)


def sink(s: Style) -> Design:
    """Kitchen sink unit: two-door base cabinet, worktop, steel basin and a swan-neck tap."""
    w, h = s.j(0.8, 0.02), s.j(0.9, 0.02)
    body, steel, worktop, (x0, x1, y0, y1, top_z) = _base_cabinet(w, h, 2, False)
    bx0, bx1, by = -0.17, 0.2, 0.27
    steel += [box(bx0, bx1, -by, by, h, h + 0.003), box(bx0, bx1, -by, -by + 0.03, h, h + 0.02),
              box(bx0, bx1, by - 0.03, by, h, h + 0.02), box(bx0, bx0 + 0.03, -by, by, h, h + 0.02),
              box(bx1 - 0.03, bx1, -by, by, h, h + 0.02),
              cyl(-0.24, 0, h, h + 0.03, 0.03, 12), cyl(-0.24, 0, h + 0.03, h + 0.26, 0.015, 12),
              cyl_along("x", -0.24, -0.07, 0, h + 0.245, 0.013),
              cyl(-0.08, 0, h + 0.19, h + 0.245, 0.012, 12),
              box(-0.26, -0.22, 0.015, 0.08, h + 0.08, h + 0.095)]
    cols = [col_box(x0, x1, y0, y1, 0, h + 0.02), col_cyl(-0.24, 0, h + 0.02, h + 0.26, 0.03)]
    return Design([Part(s.color(s.pick((CABINET_WHITE, LIGHT_WOOD, FABRICS[0]))), body, "paint"),
                   Part(s.color(STONE), worktop, "stone"), Part(s.color(CHROME), steel, "metal")], cols, "wall")


def counter(s: Style) -> Design:
    """Kitchen counter: base unit with two drawers over two doors, overhanging stone worktop."""
    w, h = s.j(1.2, 0.02), s.j(0.9, 0.02)
    body, handles, worktop, (x0, x1, y0, y1, _) = _base_cabinet(w, h, 2, True)
    cols = [col_box(x0, x1, y0, y1, 0, h)]
    return Design([Part(s.color(s.pick((CABINET_WHITE, LIGHT_WOOD, WOOD))), body, "paint"),
                   Part(s.color(s.pick((STONE, (0.2, 0.2, 0.21), (0.85, 0.84, 0.8)))), worktop, "stone"),
                   Part(s.color(CHROME), handles, "metal")], cols, "wall", h)


def refrigerator(s: Style) -> Design:
    """Fridge-freezer: cabinet, freezer door over the main door, vertical bar handles."""
    w, h, d = s.j(0.75, 0.02), s.j(1.8, 0.02), s.j(0.66, 0.02)
    x0, xf, y0, y1 = -d / 2, d / 2 - 0.07, -w / 2, w / 2
    split = h * 0.66
    body = [box(x0, xf, y0, y1, 0, h), box(xf, xf + 0.04, y0 + 0.003, y1 - 0.003, 0.02, split - 0.005),
            box(xf, xf + 0.04, y0 + 0.003, y1 - 0.003, split + 0.005, h - 0.005)]
    yh = y1 - 0.06
    handles = [box(xf, xf + 0.035, y0 + 0.05, y1 - 0.05, 0.0, 0.02)]  # dark plinth grille
    for z0, z1 in ((split - 0.45, split - 0.08), (split + 0.08, split + 0.35)):
        handles += [cyl(xf + 0.06, yh, z0, z1, 0.012, 12),
                    box(xf + 0.04, xf + 0.06, yh - 0.008, yh + 0.008, z0, z0 + 0.02),
                    box(xf + 0.04, xf + 0.06, yh - 0.008, yh + 0.008, z1 - 0.02, z1)]
    cols = [col_box(x0, xf + 0.04, y0, y1, 0, h)]
    return Design([Part(s.color(s.pick((STEEL, CABINET_WHITE))), body, "appliance"),
                   Part(s.color(DARK_GREY), handles, "plastic")],
                  cols, "wall")


# ---- small objects (stood on surfaces) ------------------------------------------------
def book(s: Style) -> Design:
    """Hardback lying flat: boards and spine round a block of pages (spine at -x)."""
    d, w, t = s.j(0.15, 0.05), s.j(0.22, 0.05), s.j(0.035, 0.1)
    x0, x1, y0, y1 = -d / 2, d / 2, -w / 2, w / 2
    cover = [box(x0, x1, y0, y1, 0, 0.004), box(x0, x1, y0, y1, t - 0.004, t),
             box(x0, x0 + 0.005, y0, y1, 0, t)]
    pages = [box(x0 + 0.004, x1 - 0.003, y0 + 0.003, y1 - 0.003, 0.003, t - 0.003)]
    return Design([Part(s.color(s.pick(((0.6, 0.1, 0.1), (0.1, 0.2, 0.45), (0.15, 0.35, 0.2)))), cover, "leather"),
                   Part(s.color(PAPER), pages, "paper")], [col_box(x0, x1, y0, y1, 0, t)], "surface")


def clock(s: Style) -> Design:
    """Table clock: round case on a small plinth, white dial facing +x, hands at ten past ten."""
    r = s.j(0.11)
    zc = 0.03 + r
    case = [box(-0.04, 0.04, -0.1, 0.1, 0, 0.035), cyl_along("x", -0.035, 0.02, 0, zc, r, 16)]
    dial = [cyl_along("x", 0.02, 0.025, 0, zc, r - 0.012, 16)]
    hands = [cyl_along("x", 0.025, 0.031, 0, zc, 0.007, 8)]
    for ang, length in ((np.deg2rad(60), r * 0.55), (np.deg2rad(-60), r * 0.8)):  # 10 and 2 o'clock
        hands.append(box(0.025, 0.029, -0.004, 0.004, zc, zc + length)
                     .apply_transform(tf.rotation_matrix(ang, [1, 0, 0], [0, 0, zc])))
    for k in range(4):  # 12, 3, 6, 9 marks
        hands.append(box(0.025, 0.028, -0.004, 0.004, zc + r - 0.035, zc + r - 0.02)
                     .apply_transform(tf.rotation_matrix(k * np.pi / 2, [1, 0, 0], [0, 0, zc])))
    cols = [col_box(-0.035, 0.025, -0.1, 0.1, 0, zc + r)]
    return Design([Part(s.color(s.pick((DARK_WOOD, (0.7, 0.15, 0.12), CHROME))), case, "wood"),
                   Part(s.color((0.96, 0.95, 0.92)), dial, "paper"), Part(s.color(BLACK), hands, "metal")],
                  cols, "surface")


def vase(s: Style) -> Design:
    """Ceramic vase: foot, round belly, narrow neck, flared lip."""
    rb, hgt = s.j(0.072), s.j(0.3)
    body = [cyl(0, 0, 0, 0.03, 0.045, 16), ellipsoid((0, 0, 0.12), (rb, rb, 0.11), 2),
            frustum(0, 0, 0.2, hgt - 0.03, 0.036, 0.028, 16),
            frustum(0, 0, hgt - 0.031, hgt, 0.028, 0.045, 16)]
    cols = [col_cyl(0, 0, 0, hgt, 0.045)]
    return Design([Part(s.color(s.pick(((0.2, 0.35, 0.6), (0.85, 0.82, 0.75), (0.6, 0.25, 0.2)))), body, "ceramic")],
                  cols, "surface")


def cup(s: Style) -> Design:
    """Mug with a ring handle on its +y side and coffee inside."""
    r, hgt = s.j(0.04, 0.05), s.j(0.095, 0.05)
    mug = [cyl(0, 0, 0, hgt, r, 16), torus((0, r + 0.008, hgt * 0.55), 0.022, 0.0065, "x")]
    coffee = [cyl(0, 0, hgt, hgt + 0.001, r - 0.005, 16)]
    cols = [col_cyl(0, 0, 0, hgt, r)]
    return Design([Part(s.color(s.pick((PORCELAIN, (0.75, 0.2, 0.15), (0.2, 0.35, 0.55)))), mug, "ceramic"),
                   Part(s.color((0.25, 0.14, 0.07)), coffee, "liquid")], cols, "surface")


def bottle(s: Style) -> Design:
    """Glass bottle: body, shoulder, neck, label band and screw cap."""
    r, hgt = s.j(0.036, 0.05), s.j(0.3, 0.05)
    body_top = hgt * 0.66
    glass = [cyl(0, 0, 0, body_top, r, 16), frustum(0, 0, body_top, hgt * 0.82, r, 0.014, 16),
             cyl(0, 0, hgt * 0.82, hgt - 0.018, 0.014, 12)]
    label = [cyl(0, 0, hgt * 0.2, hgt * 0.5, r + 0.0008, 16)]
    cap = [cyl(0, 0, hgt - 0.02, hgt, 0.016, 12)]
    cols = [col_cyl(0, 0, 0, hgt, r)]
    return Design([Part(s.color(s.pick(((0.15, 0.4, 0.2), (0.4, 0.22, 0.08)))), glass, "tinted_glass"),
                   Part(s.color(PAPER), label, "paper"), Part(s.color(s.pick((CHROME, BLACK))), cap, "metal")],
                  cols, "surface")


# (class, variant, builder), in generation order (the order the rng is consumed in); generated
# first, before `asset_clutter.BUILDERS` (see `assets.BUILDERS`).
BUILDERS: tuple[tuple[str, int, Callable[[Style], Design]], ...] = (
    ("chair", 0, chair_0), ("chair", 1, chair_1), ("chair", 2, chair_2),
    ("couch", 0, couch_0), ("couch", 1, couch_1),
    ("potted_plant", 0, potted_plant_0), ("potted_plant", 1, potted_plant_1),
    ("bed", 0, bed_0), ("bed", 1, bed_1),
    ("toilet", 0, toilet_0), ("toilet", 1, toilet_1),
    ("tv", 0, tv_0), ("tv", 1, tv_1),
    ("dining_table", 0, dining_table_0), ("dining_table", 1, dining_table_1),
    ("oven", 0, oven), ("sink", 0, sink), ("refrigerator", 0, refrigerator),
    ("book", 0, book), ("clock", 0, clock), ("vase", 0, vase), ("cup", 0, cup), ("bottle", 0, bottle),
    ("counter", 0, counter),
)
