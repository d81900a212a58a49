"""Part builders of the furniture outside the catalogue ("clutter", label 0) and of the small
catalogue variants that stand on it (a plant, a vase, a row of books).

Same conventions as `mjmultion.asset_shapes` (design frame: metres, z up from the floor, front
along +x; one merged mesh per material family; collision primitives inside the visual box).
Pieces with open shelves list them in `Design.shelves` as (z of the board top, free height
above it): the bays are open at the front (+x), at least 0.25 m deep and free of collision
geoms between the side panels, so that furnishing code can stand small objects in them.
Rugs (placement "floor") have no collision geoms: the robot drives over them.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from trimesh import transformations as tf

from mjmultion.asset_shapes import (
    BLACK,
    CABINET_WHITE,
    CHROME,
    DARK_FOLIAGE,
    DARK_GREY,
    DARK_WOOD,
    FABRICS,
    FOLIAGE,
    LIGHT_WOOD,
    LINEN,
    PAPER,
    PORCELAIN,
    STEEL,
    TERRACOTTA,
    WOOD,
    Design,
    Part,
    Style,
    box,
    col_box,
    col_cyl,
    cyl,
    cyl_along,
    ellipsoid,
    frustum,
)

WOODS = (WOOD, DARK_WOOD, LIGHT_WOOD)
PAINTS = (CABINET_WHITE, (0.62, 0.64, 0.65), (0.55, 0.62, 0.52), (0.20, 0.27, 0.40))
GLASS = (0.72, 0.80, 0.85)


def _contrast(fabric) -> tuple:
    """A fabric of another hue than `fabric` (rug borders, book rows)."""
    return FABRICS[(FABRICS.index(fabric) + 2) % len(FABRICS)]


def _bar(xf: float, yc: float, z0: float, z1: float) -> list:
    """Vertical bar handle on a front at x = xf, sticking out 15 mm."""
    return [box(xf, xf + 0.015, yc - 0.008, yc + 0.008, z0, z1)]


def _knob(xf: float, yc: float, zc: float) -> list:
    return [cyl_along("x", xf, xf + 0.025, yc, zc, 0.013, 8)]


# ---- storage --------------------------------------------------------------------------
def wardrobe_0(s: Style) -> Design:
    """Two-door wardrobe: carcass on a recessed plinth, two full-height doors, bar handles."""
    d, w, h = s.j(0.6, 0.02), s.j(1.0, 0.03), s.j(2.05, 0.02)
    x0, xf, y0, y1 = -d / 2, d / 2 - 0.035, -w / 2, w / 2
    body = [box(x0, xf, y0, y1, 0.08, h), box(x0, xf - 0.04, y0 + 0.02, y1 - 0.02, 0, 0.08)]
    handles = []
    for i, (ya, yb) in enumerate(((y0 + 0.003, -0.002), (0.002, y1 - 0.003))):
        body.append(box(xf, xf + 0.02, ya, yb, 0.085, h - 0.01))
        handles += _bar(xf + 0.02, yb - 0.05 if i == 0 else ya + 0.05, 0.9, 1.3)
    cols = [col_box(x0, xf + 0.02, y0, y1, 0, h)]
    return Design([Part(s.color(s.pick(WOODS)), body, "wood"), Part(s.color(CHROME), handles, "metal")],
                  cols, "wall")


def wardrobe_1(s: Style) -> Design:
    """Three-door wardrobe over a row of three drawers, painted fronts on a wooden carcass."""
    d, w, h = s.j(0.6, 0.02), s.j(1.6, 0.05), s.j(2.15, 0.02)
    x0, xf, y0, y1 = -d / 2, d / 2 - 0.035, -w / 2, w / 2
    carcass = [box(x0, xf, y0, y1, 0.08, h), box(x0, xf - 0.04, y0 + 0.02, y1 - 0.02, 0, 0.08)]
    fronts, handles, third, split = [], [], w / 3, 0.52
    for i in range(3):
        ya, yb = y0 + i * third + 0.003, y0 + (i + 1) * third - 0.003
        fronts += [box(xf, xf + 0.02, ya, yb, split + 0.005, h - 0.01),
                   box(xf, xf + 0.02, ya, yb, 0.085, split - 0.005)]
        yh = yb - 0.05 if i < 2 else ya + 0.05
        handles += _bar(xf + 0.02, yh, 1.0, 1.35)
        handles.append(box(xf + 0.02, xf + 0.035, (ya + yb) / 2 - 0.08, (ya + yb) / 2 + 0.08,
                           split - 0.09, split - 0.07))
    cols = [col_box(x0, xf + 0.02, y0, y1, 0, h)]
    return Design([Part(s.color(s.pick(WOODS)), carcass, "wood"), Part(s.color(s.pick(PAINTS)), fronts, "paint"),
                   Part(s.color(s.pick((CHROME, BLACK))), handles, "metal")], cols, "wall")


def dresser_0(s: Style) -> Design:
    """Chest of drawers on short legs: two small drawers over three wide ones, round knobs."""
    d, w, h = s.j(0.46, 0.02), s.j(1.05, 0.06), s.j(0.88, 0.05)
    x0, xf, y0, y1 = -d / 2, d / 2 - 0.045, -w / 2, w / 2
    top_z, leg = h - 0.025, 0.1
    wood = [box(x0, xf, y0 + 0.005, y1 - 0.005, leg, top_z), box(x0, xf + 0.02, y0, y1, top_z, h)]
    wood += [frustum(x, y, 0, leg, 0.018, 0.025, 8) for x in (x0 + 0.04, xf - 0.03)
             for y in (y0 + 0.05, y1 - 0.05)]
    knobs, rows = [], 4
    rh = (top_z - leg - 0.01) / rows
    for r in range(rows):
        za, zb = leg + 0.005 + r * rh + 0.003, leg + 0.005 + (r + 1) * rh - 0.003
        zc = (za + zb) / 2
        if r == rows - 1:  # two small drawers at the top
            for ya, yb in ((y0 + 0.008, -0.002), (0.002, y1 - 0.008)):
                wood.append(box(xf, xf + 0.02, ya, yb, za, zb))
                knobs += _knob(xf + 0.02, (ya + yb) / 2, zc)
        else:
            wood.append(box(xf, xf + 0.02, y0 + 0.008, y1 - 0.008, za, zb))
            knobs += _knob(xf + 0.02, -w / 4, zc) + _knob(xf + 0.02, w / 4, zc)
    cols = [col_box(x0, xf + 0.02, y0, y1, 0, h)]
    return Design([Part(s.color(s.pick(WOODS)), wood, "wood"), Part(s.color(s.pick((CHROME, BLACK))), knobs, "metal")],
                  cols, "wall", h)


def _shelf_levels(z_bottom: float, z_top: float, n: int, t: float) -> tuple[list[float], float]:
    """Board-top heights of `n` equal bays between z_bottom and z_top (the top board's underside)."""
    sp = (z_top - z_bottom) / n
    return [z_bottom + k * sp for k in range(n)], sp - t


def bookshelf_0(s: Style) -> Design:
    """Closed-back bookcase: side panels, plinth, top and three boards: four open bays."""
    d, w, h = s.j(0.31, 0.02), s.j(0.85, 0.05), s.j(1.85, 0.03)
    x0, x1, y0, y1, t, back, zb = -d / 2, d / 2, -w / 2, w / 2, 0.02, 0.012, 0.07
    levels, clear = _shelf_levels(zb, h - t, 4, t)
    wood = [box(x0, x1, y0, y0 + t, 0, h), box(x0, x1, y1 - t, y1, 0, h), box(x0, x1, y0 + t, y1 - t, h - t, h),
            box(x0, x1 - 0.01, y0 + t, y1 - t, 0, zb)]
    wood += [box(x0 + back, x1 - 0.005, y0 + t, y1 - t, z - t, z) for z in levels[1:]]
    panel = [box(x0, x0 + back, y0 + t, y1 - t, zb, h - t)]
    cols = [col_box(x0, x1, y0, y0 + t, 0, h), col_box(x0, x1, y1 - t, y1, 0, h),
            col_box(x0, x0 + back, y0, y1, 0, h), col_box(x0, x1, y0, y1, 0, zb), col_box(x0, x1, y0, y1, h - t, h)]
    cols += [col_box(x0 + back, x1 - 0.005, y0, y1, z - t, z) for z in levels[1:]]
    return Design([Part(s.color(s.pick(WOODS)), wood, "wood"), Part(s.color(s.pick(PAINTS)), panel, "paint")],
                  cols, "wall", h, [(z, clear) for z in levels])


def bookshelf_1(s: Style) -> Design:
    """Open industrial shelf: four square steel posts with side rails, five wooden boards, back braces."""
    d, w, h = s.j(0.34, 0.02), s.j(0.95, 0.04), s.j(1.9, 0.03)
    x0, x1, y0, y1, p, t, zb = -d / 2, d / 2, -w / 2, w / 2, 0.025, 0.025, 0.12
    levels, clear = _shelf_levels(zb, h - t, 4, t)
    boards = [box(x0 + 0.002, x1 - 0.002, y0 + 0.005, y1 - 0.005, z - t, z) for z in [*levels, h]]
    steel = [box(x, x + p, y, y + p, 0, h) for x in (x0, x1 - p) for y in (y0, y1 - p)]
    steel += [box(x0 + p, x1 - p, y, y + 0.015, z - t - 0.03, z - t) for z in [*levels, h]
              for y in (y0 + 0.005, y1 - 0.02)]
    span_y, span_z = w - 2 * p, h - zb - 0.1
    ang, length = np.arctan2(span_z, span_y), np.hypot(span_y, span_z) - 0.05
    for sign in (-1, 1):
        rot = tf.rotation_matrix(sign * ang, [1, 0, 0], [0, 0, zb + span_z / 2])
        steel.append(box(x0 + 0.004, x0 + 0.01, -length / 2, length / 2, zb + span_z / 2 - 0.006,
                         zb + span_z / 2 + 0.006).apply_transform(rot))
    cols = [col_box(x0, x1, y0, y0 + p, 0, h), col_box(x0, x1, y1 - p, y1, 0, h)]
    cols += [col_box(x0, x1, y0 + 0.005, y1 - 0.005, z - t, z) for z in [*levels, h]]
    return Design([Part(s.color(s.pick(WOODS)), boards, "wood"), Part(s.color(s.pick((BLACK, DARK_GREY))), steel,
                                                                    "metal")],
                  cols, "wall", h, [(z, clear) for z in levels])


def shelf_0(s: Style) -> Design:
    """Open wall shelf unit, no back: painted sides and plinth, wooden boards, three bays."""
    d, w, h = s.j(0.3, 0.03), s.j(1.0, 0.15), s.j(1.35, 0.06)
    x0, x1, y0, y1, t, zb = -d / 2, d / 2, -w / 2, w / 2, 0.025, 0.1
    levels, clear = _shelf_levels(zb, h - t, 3, t)
    sides = [box(x0, x1, y0, y0 + t, 0, h), box(x0, x1, y1 - t, y1, 0, h),
             box(x0, x1 - 0.02, y0 + t, y1 - t, 0, zb - t)]
    boards = [box(x0, x1, y0 + t, y1 - t, z - t, z) for z in [*levels, h]]
    cols = [col_box(x0, x1, y0, y0 + t, 0, h), col_box(x0, x1, y1 - t, y1, 0, h), col_box(x0, x1, y0, y1, 0, zb)]
    cols += [col_box(x0, x1, y0 + t, y1 - t, z - t, z) for z in [*levels[1:], h]]
    return Design([Part(s.color(s.pick(PAINTS)), sides, "paint"), Part(s.color(s.pick(WOODS)), boards, "wood")],
                  cols, "wall", h, [(z, clear) for z in levels])


def cabinet_0(s: Style) -> Design:
    """Low sideboard / tv stand on tapered legs: two doors either side of two drawers."""
    d, w, h = s.j(0.45, 0.03), s.j(1.6, 0.08), s.j(0.68, 0.08)
    x0, xf, y0, y1, leg = -d / 2, d / 2 - 0.035, -w / 2, w / 2, 0.12
    carcass = [box(x0, xf, y0, y1, leg, h)]
    metal = [frustum(x, y, 0, leg, 0.012, 0.02, 8) for x in (x0 + 0.04, xf - 0.04) for y in (y0 + 0.06, y1 - 0.06)]
    fronts, third = [], w / 3
    for i in range(3):
        ya, yb = y0 + i * third + 0.003, y0 + (i + 1) * third - 0.003
        if i == 1:
            zm = (leg + h) / 2
            for za, zb in ((leg + 0.01, zm - 0.003), (zm + 0.003, h - 0.01)):
                fronts.append(box(xf, xf + 0.02, ya, yb, za, zb))
                metal.append(box(xf + 0.02, xf + 0.035, -0.07, 0.07, zb - 0.05, zb - 0.035))
        else:
            fronts.append(box(xf, xf + 0.02, ya, yb, leg + 0.01, h - 0.01))
            metal += _bar(xf + 0.02, yb - 0.04 if i == 0 else ya + 0.04, h - 0.2, h - 0.06)
    cols = [col_box(x0, xf + 0.02, y0, y1, 0, h)]
    return Design([Part(s.color(s.pick(WOODS)), carcass, "wood"),
                   Part(s.color(s.pick(PAINTS + WOODS)), fronts, "paint"),
                   Part(s.color(s.pick((BLACK, CHROME))), metal, "metal")], cols, "wall", h)


def cabinet_1(s: Style) -> Design:
    """Tall bathroom / utility cabinet: plinth, a low and a tall door, round knobs."""
    d, w, h = s.j(0.35, 0.03), s.j(0.6, 0.03), s.j(1.8, 0.02)
    x0, xf, y0, y1 = -d / 2, d / 2 - 0.045, -w / 2, w / 2
    body = [box(x0, xf, y0, y1, 0.07, h), box(x0, xf - 0.04, y0 + 0.02, y1 - 0.02, 0, 0.07),
            box(xf, xf + 0.02, y0 + 0.003, y1 - 0.003, 0.075, 0.7),
            box(xf, xf + 0.02, y0 + 0.003, y1 - 0.003, 0.71, h - 0.01)]
    knobs = _knob(xf + 0.02, y1 - 0.06, 0.62) + _knob(xf + 0.02, y1 - 0.06, 0.8)
    cols = [col_box(x0, xf + 0.02, y0, y1, 0, h)]
    return Design([Part(s.color(s.pick(PAINTS)), body, "paint"), Part(s.color(CHROME), knobs, "metal")], cols, "wall")


# ---- tables ---------------------------------------------------------------------------
def desk_0(s: Style) -> Design:
    """Writing desk: top, a three-drawer pedestal on the right, a panel leg left, modesty panel."""
    d, w, h = s.j(0.6, 0.03), s.j(1.3, 0.04), s.j(0.75, 0.02)
    x0, x1, y0, y1, t, pw = -d / 2, d / 2, -w / 2, w / 2, 0.03, 0.42
    under, xf = h - t, d / 2 - 0.04
    wood = [box(x0, x1, y0, y1, under, h), box(x0, xf, y1 - pw, y1, 0, under),
            box(x0 + 0.02, x1 - 0.03, y0, y0 + 0.03, 0, under),  # panel leg
            box(x0 + 0.02, x0 + 0.04, y0 + 0.03, y1 - pw, 0.35, under)]  # modesty panel
    fronts, handles, dh = [], [], under / 3
    for r in range(3):
        za, zb = r * dh + 0.005, (r + 1) * dh - 0.005
        fronts.append(box(xf, xf + 0.02, y1 - pw + 0.005, y1 - 0.005, za, zb))
        handles.append(box(xf + 0.02, xf + 0.035, y1 - pw / 2 - 0.07, y1 - pw / 2 + 0.07, zb - 0.05, zb - 0.035))
    cols = [col_box(x0, x1, y0, y1, under, h), col_box(x0, xf + 0.02, y1 - pw, y1, 0, under),
            col_box(x0 + 0.02, x1 - 0.03, y0, y0 + 0.03, 0, under), col_box(x0 + 0.02, x0 + 0.04, y0, y1, 0.35, under)]
    return Design([Part(s.color(s.pick(WOODS)), wood, "wood"), Part(s.color(s.pick(PAINTS + WOODS)), fronts, "paint"),
                   Part(s.color(CHROME), handles, "metal")], cols, "wall", h)


def side_table_0(s: Style) -> Design:
    """Square nightstand: panel sides, a drawer under the top, an open niche below."""
    d, w, h = s.j(0.4, 0.04), s.j(0.42, 0.04), s.j(0.55, 0.04)
    x0, xf, y0, y1, t = -d / 2, d / 2 - 0.045, -w / 2, w / 2, 0.02
    zn, zd = 0.1, h - 0.17  # niche floor, drawer bottom
    wood = [box(x0, xf, y0, y0 + t, 0, h - t), box(x0, xf, y1 - t, y1, 0, h - t),
            box(x0, x0 + 0.01, y0 + t, y1 - t, 0, h - t), box(x0 + 0.01, xf, y0 + t, y1 - t, 0, zn),
            box(x0 + 0.01, xf, y0 + t, y1 - t, zd, h - t), box(x0, xf + 0.02, y0, y1, h - t, h),
            box(xf, xf + 0.02, y0 + 0.005, y1 - 0.005, zd + 0.005, h - t - 0.005)]
    knob = _knob(xf + 0.02, 0.0, (zd + h - t) / 2)
    cols = [col_box(x0, xf, y0, y0 + t, 0, h - t), col_box(x0, xf, y1 - t, y1, 0, h - t),
            col_box(x0, x0 + 0.01, y0, y1, 0, h - t), col_box(x0, xf, y0, y1, 0, zn),
            col_box(x0, xf + 0.02, y0, y1, zd, h)]
    return Design([Part(s.color(s.pick(WOODS + PAINTS[:1])), wood, "wood"), Part(s.color(s.pick((CHROME, BLACK))), knob,
                                                                              "metal")],
                  cols, "free", h, [(zn, zd - zn)])


def side_table_1(s: Style) -> Design:
    """Round end table: disc top on a slim column and a weighted disc foot."""
    r, h = s.j(0.25, 0.06), s.j(0.55, 0.05)
    top = [cyl(0, 0, h - 0.025, h, r, 32)]
    metal = [cyl(0, 0, 0, 0.02, 0.18, 24), cyl(0, 0, 0.02, h - 0.025, 0.02, 8)]
    cols = [col_cyl(0, 0, h - 0.025, h, r), col_cyl(0, 0, 0.02, h - 0.025, 0.02), col_cyl(0, 0, 0, 0.02, 0.18)]
    return Design([Part(s.color(s.pick(WOODS)), top, "wood"), Part(s.color(s.pick((BLACK, CHROME))), metal, "metal")],
                  cols, "free", h)


def coffee_table_0(s: Style) -> Design:
    """Coffee table: top, a lower shelf board, four square legs."""
    d, w, h = s.j(0.6, 0.04), s.j(1.1, 0.04), s.j(0.42, 0.04)
    x0, x1, y0, y1, leg = -d / 2, d / 2, -w / 2, w / 2, 0.045
    wood = [box(x0, x1, y0, y1, h - 0.03, h), box(x0 + 0.04, x1 - 0.04, y0 + 0.04, y1 - 0.04, 0.1, 0.12)]
    corners = [(x, y) for x in (x0 + 0.03, x1 - 0.03 - leg) for y in (y0 + 0.03, y1 - 0.03 - leg)]
    legs = [box(x, x + leg, y, y + leg, 0, h - 0.03) for x, y in corners]
    cols = [col_box(x0, x1, y0, y1, h - 0.03, h), col_box(x0 + 0.04, x1 - 0.04, y0 + 0.04, y1 - 0.04, 0.1, 0.12)]
    cols += [col_box(x, x + leg, y, y + leg, 0, h - 0.03) for x, y in corners]
    return Design([Part(s.color(s.pick(WOODS)), wood, "wood"),
                   Part(s.color(s.pick((BLACK, DARK_WOOD))), legs, "metal")],
                  cols, "free", h)


# ---- lamps and rugs -------------------------------------------------------------------
def floor_lamp_0(s: Style) -> Design:
    """Floor lamp: weighted disc base, slim pole, drum shade."""
    hgt = s.j(1.6, 0.04)
    rb, rs0, rs1, sh = 0.14, 0.175, 0.13, 0.3
    metal = [cyl(0, 0, 0, 0.03, rb, 24), cyl(0, 0, 0.03, hgt - 0.05, 0.012, 8)]
    shade = [frustum(0, 0, hgt - sh, hgt, rs0, rs1, 24)]
    cols = [col_cyl(0, 0, 0, 0.03, rb), col_cyl(0, 0, 0.03, hgt - sh, 0.015)]
    return Design([Part(s.color(s.pick((BLACK, CHROME, STEEL))), metal, "metal"), Part(s.color(LINEN), shade, "linen")],
                  cols, "corner")


def table_lamp_0(s: Style) -> Design:
    """Table lamp: round ceramic body on a foot, brass neck, tapered shade."""
    hgt = s.j(0.45, 0.05)
    base = [cyl(0, 0, 0, 0.02, 0.06, 16), ellipsoid((0, 0, 0.12), (0.075, 0.075, 0.1), 1)]
    neck = [cyl(0, 0, 0.21, hgt - 0.15, 0.01, 8)]
    shade = [frustum(0, 0, hgt - 0.18, hgt, 0.125, 0.085, 24)]
    cols = [col_cyl(0, 0, 0, 0.22, 0.075), col_cyl(0, 0, hgt - 0.18, hgt, 0.1)]
    return Design([Part(s.color(s.pick((CABINET_WHITE, TERRACOTTA, (0.2, 0.35, 0.6)))), base, "ceramic"),
                   Part(s.color(LINEN), shade, "linen"), Part(s.color(CHROME), neck, "metal")], cols, "surface")


def rug_0(s: Style) -> Design:
    """Rectangular rug 8 mm thick with a 1.5 mm raised border band of another colour."""
    d, w, b = s.j(1.6, 0.08), s.j(2.3, 0.03), 0.08
    x0, x1, y0, y1 = -d / 2, d / 2, -w / 2, w / 2
    fabric = s.pick(FABRICS)
    field_ = [box(x0 + b, x1 - b, y0 + b, y1 - b, 0, 0.008)]
    border = [box(x0, x1, y0, y0 + b, 0, 0.0095), box(x0, x1, y1 - b, y1, 0, 0.0095),
              box(x0, x0 + b, y0 + b, y1 - b, 0, 0.0095), box(x1 - b, x1, y0 + b, y1 - b, 0, 0.0095)]
    return Design([Part(s.color(fabric), field_, "fabric"), Part(s.color(_contrast(fabric)), border, "fabric")],
                  [], "floor")


def rug_1(s: Style) -> Design:
    """Round rug 8 mm thick with a medallion of another colour on top."""
    r = s.j(0.9, 0.1)
    fabric = s.pick(FABRICS)
    return Design([Part(s.color(fabric), [cyl(0, 0, 0, 0.008, r, 40)], "fabric"),
                   Part(s.color(_contrast(fabric)), [cyl(0, 0, 0.008, 0.0095, r * 0.6, 40)], "fabric")],
                  [], "floor")


# ---- bathroom and utility -------------------------------------------------------------
def bathtub_0(s: Style) -> Design:
    """Built-in bathtub along a wall: shell walls round a sunken floor, a mixer tap at one end."""
    d, w, h = s.j(0.75, 0.03), s.j(1.65, 0.02), s.j(0.5, 0.03)
    x0, x1, y0, y1, t = -d / 2, d / 2, -w / 2, w / 2, 0.07
    shell = [box(x0 + t, x1 - t, y0 + 0.1, y1 - 0.1, 0, 0.12), box(x0, x0 + t, y0, y1, 0, h),
             box(x1 - t, x1, y0, y1, 0, h), box(x0 + t, x1 - t, y0, y0 + 0.1, 0, h),
             box(x0 + t, x1 - t, y1 - 0.1, y1, 0, h)]
    tap = [cyl(0, y1 - 0.05, h, h + 0.07, 0.018, 12), cyl_along("y", y1 - 0.18, y1 - 0.05, 0, h + 0.055, 0.013),
           cyl_along("x", -0.06, 0.06, y1 - 0.05, h + 0.035, 0.01)]
    cols = [col_box(x0, x1, y0, y1, 0, h)]
    return Design([Part(s.color(PORCELAIN, 0.01), shell, "porcelain"), Part(s.color(CHROME), tap, "metal")],
                  cols, "wall")


def shower_0(s: Style) -> Design:
    """Corner shower cabin: tray, wall panels at the back (-x) and left (-y), glass front and right."""
    d, w, h = s.j(0.9, 0.02), s.j(0.9, 0.02), s.j(2.0, 0.02)
    x0, x1, y0, y1, tray = -d / 2, d / 2, -w / 2, w / 2, 0.06
    panels = [box(x0, x1, y0, y1, 0, tray), box(x0, x0 + 0.012, y0, y1, tray, h), box(x0, x1, y0, y0 + 0.012, tray, h)]
    glass = [box(x1 - 0.03, x1 - 0.022, y0 + 0.012, y1 - 0.02, tray, h - 0.06),
             box(x0 + 0.012, x1 - 0.03, y1 - 0.028, y1 - 0.02, tray, h - 0.06)]
    metal = [box(x1 - 0.035, x1 - 0.015, y0 + 0.012, y1 - 0.015, h - 0.06, h - 0.04),
             box(x0 + 0.012, x1 - 0.035, y1 - 0.035, y1 - 0.015, h - 0.06, h - 0.04),
             box(x1 - 0.035, x1 - 0.015, y1 - 0.035, y1 - 0.015, tray, h - 0.06),
             cyl(x0 + 0.03, 0, 1.0, h - 0.12, 0.012, 8), cyl_along("x", x0 + 0.02, x0 + 0.24, 0, h - 0.13, 0.01, 8),
             cyl(x0 + 0.26, 0, h - 0.16, h - 0.14, 0.09, 16)]
    cols = [col_box(x0, x1, y0, y1, 0, h - 0.04)]
    return Design([Part(s.color(PORCELAIN, 0.01), panels, "porcelain"), Part(s.color(GLASS, 0.02), glass, "glass"),
                   Part(s.color(CHROME), metal, "metal")], cols, "corner")


def washing_machine_0(s: Style) -> Design:
    """Front-loading washing machine: cabinet, control strip with a dial, round glass door."""
    d, w, h = s.j(0.6, 0.02), s.j(0.6, 0.02), s.j(0.85, 0.02)
    x0, xf, y0, y1 = -d / 2, d / 2 - 0.05, -w / 2, w / 2
    body = [box(x0, xf, y0, y1, 0, h)]
    plastic = [box(xf, xf + 0.006, y0 + 0.02, y1 - 0.02, h - 0.12, h - 0.02),
               cyl_along("x", xf + 0.006, xf + 0.03, y1 - 0.12, h - 0.07, 0.03, 16),
               cyl_along("x", xf, xf + 0.035, 0, 0.42, 0.21, 24)]
    glass = [cyl_along("x", xf + 0.035, xf + 0.05, 0, 0.42, 0.15, 24)]
    cols = [col_box(x0, xf, y0, y1, 0, h)]
    return Design([Part(s.color(s.pick((CABINET_WHITE, STEEL))), body, "appliance"),
                   Part(s.color(s.pick((DARK_GREY, (0.85, 0.85, 0.85)))), plastic, "plastic"),
                   Part(s.color(GLASS, 0.02), glass, "glass")], cols, "wall", h)


# ---- small catalogue variants that stand on surfaces ------------------------------------
def potted_plant_2(s: Style) -> Design:
    """Small potted plant for shelves and tables: glazed pot with a leafy cluster."""
    r0, r1, ph = s.j(0.05), s.j(0.065), s.j(0.13)
    pot = [frustum(0, 0, 0, ph - 0.015, r0, r1, 16), cyl(0, 0, ph - 0.015, ph, r1 + 0.006, 16)]
    leaves = [ellipsoid((0, 0, ph + 0.09), (0.07, 0.07, 0.09))]
    for k in range(4):
        a = k * np.pi / 2 + s.rng.uniform(-0.3, 0.3)
        leaves.append(ellipsoid((0.035 * np.cos(a), 0.035 * np.sin(a), ph + s.j(0.08, 0.2)), (s.j(0.06, 0.1),) * 3))
    leaves.append(ellipsoid((0, 0, ph + 0.17), (0.045, 0.045, s.j(0.06))))
    top = max(float(m.vertices[:, 2].max()) for m in leaves)
    cols = [col_cyl(0, 0, 0, ph, r1 + 0.006), col_cyl(0, 0, ph, top, 0.055)]
    return Design([Part(s.color(s.pick((TERRACOTTA, CABINET_WHITE, (0.2, 0.35, 0.6)))), pot, "ceramic"),
                   Part(s.color(s.pick((FOLIAGE, DARK_FOLIAGE))), leaves, "foliage")], cols, "surface")


def vase_1(s: Style) -> Design:
    """Cylindrical vase with three leafy stems leaning out of it."""
    r, hv = s.j(0.055), s.j(0.22)
    body = [cyl(0, 0, 0, hv, r, 16), cyl(0, 0, hv - 0.012, hv, r + 0.005, 16)]
    stems = []
    for k in range(3):
        a, tilt, ls = k * 2 * np.pi / 3 + s.rng.uniform(-0.3, 0.3), s.rng.uniform(0.1, 0.25), s.j(0.13, 0.1)
        rot = tf.rotation_matrix(a, [0, 0, 1], [0, 0, 0]) @ tf.rotation_matrix(tilt, [0, 1, 0], [0, 0, hv - 0.1])
        stems.append(cyl(0, 0, hv - 0.1, hv + ls, 0.004, 6).apply_transform(rot))
        stems.append(ellipsoid((0, 0, hv + ls), (0.025, 0.012, 0.04), 1).apply_transform(rot))
    cols = [col_cyl(0, 0, 0, hv, r + 0.005)]
    return Design([Part(s.color(s.pick(((0.85, 0.82, 0.75), (0.2, 0.35, 0.6), (0.18, 0.18, 0.2)))), body, "ceramic"),
                   Part(s.color(DARK_FOLIAGE), stems, "foliage")], cols, "surface")


def book_1(s: Style) -> Design:
    """A row of four hardbacks standing spine-out (+x): boards and spine round a recessed page block."""
    covers, pages, y = ([], []), [], 0.0
    depths, heights = [], []
    for k in range(4):
        dk, tk, hk = s.j(0.17, 0.1), s.j(0.032, 0.25), s.j(0.23, 0.1)
        xb = -dk
        covers[k % 2].extend([box(xb, 0, y, y + 0.003, 0, hk), box(xb, 0, y + tk - 0.003, y + tk, 0, hk),
                              box(-0.004, 0, y, y + tk, 0, hk)])
        pages.append(box(xb + 0.002, -0.004, y + 0.003, y + tk - 0.003, 0.003, hk - 0.003))
        depths.append(dk)
        heights.append(hk)
        y += tk + 0.002
    cols = [col_box(-min(depths), 0, 0, y - 0.002, 0, min(heights))]
    return Design([Part(s.color((0.6, 0.1, 0.1)), covers[0], "leather"),
                   Part(s.color(s.pick(((0.1, 0.2, 0.45), (0.15, 0.35, 0.2)))), covers[1], "leather"),
                   Part(s.color(PAPER), pages, "paper")], cols, "surface")


# Generated after `asset_shapes.BUILDERS`, in this order (the order the rng is consumed in).
BUILDERS: tuple[tuple[str, int, Callable[[Style], Design]], ...] = (
    ("wardrobe", 0, wardrobe_0), ("wardrobe", 1, wardrobe_1), ("dresser", 0, dresser_0),
    ("bookshelf", 0, bookshelf_0), ("bookshelf", 1, bookshelf_1), ("desk", 0, desk_0),
    ("side_table", 0, side_table_0), ("side_table", 1, side_table_1), ("coffee_table", 0, coffee_table_0),
    ("cabinet", 0, cabinet_0), ("cabinet", 1, cabinet_1), ("floor_lamp", 0, floor_lamp_0),
    ("table_lamp", 0, table_lamp_0), ("rug", 0, rug_0), ("rug", 1, rug_1), ("bathtub", 0, bathtub_0),
    ("shower", 0, shower_0), ("washing_machine", 0, washing_machine_0), ("shelf", 0, shelf_0),
    ("potted_plant", 2, potted_plant_2), ("vase", 1, vase_1), ("book", 1, book_1),
)
