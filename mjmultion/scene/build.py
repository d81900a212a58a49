"""Build an apartment as MJCF with mujoco.MjSpec: walls, floors, ceiling, lights, furniture.

Rendering on a CPU (llvmpipe) costs per geom drawn, so each room's walls are one
visual mesh and each room's floor one box; collision uses full-thickness wall
boxes and a floor plane in geom group 3, which the renderer does not draw.
Names carry the labels: ``struct/room3/walls``, ``struct/room3/floor``,
``struct/wall/col12``, ``struct/floor/col``, ``struct/ceiling``, ``obj/<class>/<i>/...``.
"""

from __future__ import annotations

import mujoco
import numpy as np
import trimesh

from mjmultion import assets as assetlib
from mjmultion import catalog
from mjmultion.scene.floorplan import (
    DOOR_HEIGHT,
    WALL_HEIGHT,
    WALL_THICKNESS,
    FloorPlan,
    WallSegment,
)
from mjmultion.scene.furnish import Placement
from mjmultion.textures import Texture, load_textures

COLLISION_GROUP = 3  # not drawn by mjmultion.sim.render
VISUAL_GROUP = 1
OFFSCREEN_SIZE = (640, 480)  # the largest frame the renderer is asked for by default

EXTERIOR_RGB = (0.6, 0.6, 0.62)

# Floor finishes per room type: (texture family, weight); tints per family (multiplying the texture).
FLOORS = {"living_room": {"wood": 0.8, "carpet": 0.2}, "kitchen": {"tiles": 0.7, "wood": 0.3},
          "dining_room": {"wood": 0.8, "tiles": 0.2}, "bedroom": {"wood": 0.6, "carpet": 0.4},
          "bathroom": {"tiles": 1.0}, "hallway": {"wood": 0.6, "tiles": 0.4}, "study": {"wood": 0.7, "carpet": 0.3},
          "utility": {"tiles": 1.0}}
TINTS = {"wood": [(0.86, 0.68, 0.48), (0.62, 0.44, 0.30), (0.74, 0.52, 0.36), (0.80, 0.76, 0.70),
                  (0.50, 0.36, 0.26), (0.92, 0.82, 0.66)],
         "tiles": [(0.95, 0.95, 0.93), (0.88, 0.84, 0.76), (0.70, 0.72, 0.74), (0.64, 0.72, 0.80),
                   (0.78, 0.56, 0.44), (0.42, 0.44, 0.46)],
         "carpet": [(0.80, 0.76, 0.68), (0.56, 0.58, 0.62), (0.46, 0.52, 0.66), (0.52, 0.60, 0.48),
                    (0.70, 0.52, 0.50), (0.38, 0.36, 0.40)]}
PAINTS = [(0.93, 0.90, 0.82), (0.82, 0.88, 0.92), (0.90, 0.84, 0.84), (0.85, 0.91, 0.84), (0.95, 0.93, 0.88),
          (0.88, 0.85, 0.93), (0.93, 0.88, 0.78), (0.80, 0.84, 0.86), (0.97, 0.97, 0.96), (0.74, 0.80, 0.74),
          (0.92, 0.80, 0.70), (0.70, 0.76, 0.84)]
WALL_TEXTURE_SIZE = 1.0  # metres of wall per texture repeat, for untextured walls
LIGHT_TINTS = [(1.0, 0.93, 0.82), (1.0, 0.97, 0.92), (1.0, 1.0, 1.0), (0.92, 0.96, 1.0)]  # warm to cool


def texture_table() -> dict[str, list[Texture]]:
    """The shipped textures (assets/textures/index.json) by family."""
    table: dict[str, list[Texture]] = {}
    for tex in load_textures().values():
        table.setdefault(tex.family, []).append(tex)
    return table


def _jitter(rgb, rng, amount: float = 0.04) -> list[float]:
    return [round(float(c), 3) for c in np.clip(np.asarray(rgb) * (1 + rng.uniform(-amount, amount, 3)), 0, 1)]


def room_colours(plan: FloorPlan, rng: np.random.Generator) -> list[dict]:
    """Each room's finishes: a floor texture with a tint, wall paint (tiles in some bathrooms)."""
    textures = texture_table()
    paints = rng.permutation(len(PAINTS))
    out = []
    for i, room in enumerate(plan.rooms):
        families = FLOORS[room.type]
        family = str(rng.choice(list(families), p=np.array(list(families.values())) / sum(families.values())))
        tex = textures[family][int(rng.integers(len(textures[family])))]
        tint = TINTS[family][int(rng.integers(len(TINTS[family])))]
        wall, wall_tex = _jitter(PAINTS[int(paints[i % len(paints)])], rng, 0.02), None
        if room.type == "bathroom" and rng.random() < 0.5 and "tiles" in textures:
            wall_tex = textures["tiles"][int(rng.integers(len(textures["tiles"])))]
            wall = _jitter(TINTS["tiles"][int(rng.integers(3))], rng, 0.02)
        elif "plaster" in textures:
            wall_tex = textures["plaster"][int(rng.integers(len(textures["plaster"])))]
        out.append({"floor": _jitter(tint, rng), "floor_texture": tex.name, "floor_repeat": tex.repeat,
                    "floor_family": family, "wall": wall, "wall_texture": wall_tex and wall_tex.name,
                    "wall_repeat": wall_tex.repeat if wall_tex else WALL_TEXTURE_SIZE})
    return out


def draw_lighting(rng: np.random.Generator) -> dict:
    """Light colour and intensity of one apartment (two directional lights and the headlight)."""
    tint = np.asarray(LIGHT_TINTS[int(rng.integers(len(LIGHT_TINTS)))])
    level = float(rng.uniform(0.75, 1.2))
    return {"diffuse": [round(float(v), 3) for v in tint * 0.45 * level],
            "ambient": [round(float(v), 3) for v in tint * float(rng.uniform(0.28, 0.42))],
            "headlight": round(float(rng.uniform(0.28, 0.4)), 3)}


def _doors_in(wall: WallSegment, plan: FloorPlan):
    return sorted((d for d in plan.doors if d.axis == wall.axis and abs(d.line - wall.line) < 1e-9
                   and wall.start - 1e-9 <= d.start and d.end <= wall.end + 1e-9), key=lambda d: d.start)


def _pieces(wall: WallSegment, plan: FloorPlan) -> list[tuple[float, float]]:
    """The spans of a wall left solid between its doors."""
    spans, t = [], wall.start
    for d in _doors_in(wall, plan):
        if d.start > t:
            spans.append((t, d.start))
        t = d.end
    if wall.end > t:
        spans.append((t, wall.end))
    return spans


def _box(center, extent) -> trimesh.Trimesh:
    box = trimesh.creation.box(extents=extent)
    box.apply_translation(center)
    return box


def _slab(wall: WallSegment, a: float, b: float, side: int, z0: float, z1: float, full: bool = False):
    """A wall box on one side (-1 low, +1 high) of the wall's centre line, or the whole thickness."""
    t = WALL_THICKNESS if full else WALL_THICKNESS / 2
    off = 0.0 if full else side * WALL_THICKNESS / 4
    ext = WALL_THICKNESS / 2  # overlap at corners
    if wall.axis == "x":
        return _box(((a + b) / 2, wall.line + off, (z0 + z1) / 2), (b - a + 2 * ext, t, z1 - z0))
    return _box((wall.line + off, (a + b) / 2, (z0 + z1) / 2), (t, b - a + 2 * ext, z1 - z0))


def _add_mesh_geom(spec, body, name: str, mesh: trimesh.Trimesh, rgba, material: str | None = None,
                   texture_size: float = WALL_TEXTURE_SIZE) -> None:
    v = np.round(mesh.vertices, 4)
    kwargs = {}
    if material is not None:  # walls: u runs along the wall, v up it
        kwargs["usertexcoord"] = np.round(np.stack([(v[:, 0] + v[:, 1]) / texture_size, v[:, 2] / texture_size],
                                                   axis=1), 4).ravel().tolist()
    spec.add_mesh(name=name, uservert=v.ravel().tolist(), userface=mesh.faces.ravel().tolist(), **kwargs)
    body.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_MESH, meshname=name, rgba=list(rgba) + [1.0],
                  group=VISUAL_GROUP, contype=0, conaffinity=0, material=material or "")


def _material(spec, name: str, texture: str, rgba, repeat: float, added: set) -> str:
    if texture not in added:
        spec.add_texture(name=texture, type=mujoco.mjtTexture.mjTEXTURE_2D, file=f"{texture}.png")
        added.add(texture)
    mat = spec.add_material(name=name, rgba=list(rgba) + [1.0], texrepeat=[1 / repeat, 1 / repeat], texuniform=True,
                            specular=0.1, shininess=0.2)
    mat.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = texture
    return name


def build_spec(name: str, plan: FloorPlan, placements: list[Placement], colours: list[dict], lighting: dict,
               meshdir: str, texturedir: str):
    """The apartment as an MjSpec (not compiled). meshdir / texturedir: where the asset files are."""
    g = mujoco.mjtGeom
    spec = mujoco.MjSpec()
    spec.modelname = name
    spec.meshdir, spec.texturedir = meshdir, texturedir
    spec.compiler.degree = False
    spec.visual.quality.shadowsize = 0  # shadows cost 7x on a CPU renderer
    spec.visual.global_.offwidth, spec.visual.global_.offheight = OFFSCREEN_SIZE
    spec.visual.headlight.ambient = lighting["ambient"]
    spec.visual.headlight.diffuse = [lighting["headlight"]] * 3
    spec.visual.headlight.specular = [0.0, 0.0, 0.0]
    spec.option.timestep = 0.004
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST

    world = spec.worldbody
    xmin, ymin, xmax, ymax = plan.bounds
    cx, cy = (xmin + xmax) / 2, (ymin + ymax) / 2
    world.add_geom(name="struct/floor/col", type=g.mjGEOM_PLANE,
                   size=[(xmax - xmin) / 2 + 1, (ymax - ymin) / 2 + 1, 0.1], pos=[cx, cy, 0],
                   group=COLLISION_GROUP)
    world.add_geom(name="struct/ceiling", type=g.mjGEOM_BOX, pos=[cx, cy, WALL_HEIGHT + 0.025],
                   size=[(xmax - xmin) / 2 + 0.05, (ymax - ymin) / 2 + 0.05, 0.025],
                   rgba=[0.96, 0.96, 0.95, 1], group=VISUAL_GROUP, contype=0, conaffinity=0)
    for d in (np.array([0.3, 0.2, -1.0]), np.array([-0.4, -0.3, -1.0])):
        world.add_light(name=f"struct/light{len(spec.lights)}", type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL,
                        pos=[cx, cy, WALL_HEIGHT + 2], dir=(d / np.linalg.norm(d)).tolist(),
                        diffuse=lighting["diffuse"], specular=[0.05, 0.05, 0.05], castshadow=False)

    skins: dict[int, list] = {i: [] for i in range(-1, len(plan.rooms))}
    n_col = 0
    for wall in plan.walls:
        for a, b in _pieces(wall, plan):
            box = _slab(wall, a, b, 0, 0.0, WALL_HEIGHT, full=True)
            c, e = box.bounds.mean(axis=0), box.extents / 2
            world.add_geom(name=f"struct/wall/col{n_col}", type=g.mjGEOM_BOX, pos=c.tolist(), size=e.tolist(),
                           group=COLLISION_GROUP)
            n_col += 1
            for side, room in zip((-1, 1), wall.rooms):
                skins[room].append(_slab(wall, a, b, side, 0.0, WALL_HEIGHT))
        for door in _doors_in(wall, plan):  # the wall above a door: visual only, above the robot
            if not door.open:
                for side, room in zip((-1, 1), wall.rooms):
                    skins[room].append(_slab(wall, door.start + WALL_THICKNESS / 2,
                                             door.end - WALL_THICKNESS / 2, side, DOOR_HEIGHT, WALL_HEIGHT))
    textures: set[str] = set()
    for room, colour in zip(plan.rooms, colours):
        x0, y0, x1, y1 = room.rect
        floor_mat = _material(spec, f"struct/{room.name}/floor", colour["floor_texture"], colour["floor"],
                              colour["floor_repeat"], textures)
        world.add_geom(name=f"struct/{room.name}/floor", type=g.mjGEOM_BOX,
                       pos=[(x0 + x1) / 2, (y0 + y1) / 2, -0.005], size=[(x1 - x0) / 2, (y1 - y0) / 2, 0.005],
                       material=floor_mat, group=VISUAL_GROUP, contype=0, conaffinity=0)
        if skins[room.index]:
            wall_mat = None
            if colour["wall_texture"]:
                wall_mat = _material(spec, f"struct/{room.name}/walls", colour["wall_texture"], colour["wall"],
                                     1.0, textures)
            _add_mesh_geom(spec, world, f"struct/{room.name}/walls", trimesh.util.concatenate(skins[room.index]),
                           colour["wall"], wall_mat, colour["wall_repeat"])
    if skins[-1]:
        _add_mesh_geom(spec, world, "struct/exterior/walls", trimesh.util.concatenate(skins[-1]), EXTERIOR_RGB)

    specs: dict[str, object] = {}
    for p, prefix in zip(placements, body_prefixes(placements)):
        if p.asset not in specs:
            specs[p.asset] = assetlib.load_spec(assetlib.load_index()[p.asset])
        frame = world.add_frame(pos=list(p.position), quat=[np.cos(p.yaw / 2), 0.0, 0.0, np.sin(p.yaw / 2)])
        frame.attach_body(specs[p.asset].copy().body("root"), prefix, "")
        for i, rgba in enumerate(p.colors or ()):
            spec.geom(f"{prefix}visual{i}").rgba = list(rgba)
    return spec


def body_prefixes(placements: list[Placement]) -> list[str]:
    """The name prefix of each placement: obj/<class>/<i>/ (catalogue) or clutter/<kind>/<i>/."""
    counts: dict[str, int] = {}
    out = []
    for p in placements:
        instance = counts.get(p.cls, 0)
        counts[p.cls] = instance + 1
        out.append(catalog.object_prefix(p.cls, instance) if p.labelled else catalog.clutter_prefix(p.cls, instance))
    return out


def object_records(placements: list[Placement]) -> tuple[list[dict], list[dict]]:
    """The scene JSON's `objects` (catalogue classes) and `clutter` (other furniture), in model order.

    Each record: class (or kind), instance, body name, asset, room, pose and size; a small object
    standing on something names its support's body in `on` and carries the support's footprint in
    `support` (its reach runs across that top).
    """
    prefixes = body_prefixes(placements)
    objects, clutter = [], []
    for p, prefix in zip(placements, prefixes):
        support = None if p.on is None else placements[p.on]
        record = {"class" if p.labelled else "kind": p.cls, "instance": int(prefix.split("/")[2]),
                  "body": prefix + "root", "asset": p.asset, "room": p.room,
                  "on": None if support is None else prefixes[p.on] + "root",
                  "support": None if support is None else {
                      "position": [round(float(v), 4) for v in support.position],
                      "yaw": round(float(support.yaw), 4), "size": [round(float(v), 4) for v in support.size]},
                  "position": [round(float(v), 4) for v in p.position], "yaw": round(float(p.yaw), 4),
                  "size": [round(float(v), 4) for v in p.size]}
        (objects if p.labelled else clutter).append(record)
    return objects, clutter
