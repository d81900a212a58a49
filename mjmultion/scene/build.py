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

COLLISION_GROUP = 3  # not drawn by mjmultion.sim.render
VISUAL_GROUP = 1
OFFSCREEN_SIZE = (640, 480)  # the largest frame the renderer is asked for by default

FLOOR_RGB = {"living_room": (0.62, 0.47, 0.33), "kitchen": (0.74, 0.74, 0.70), "bedroom": (0.72, 0.58, 0.42),
             "bathroom": (0.80, 0.85, 0.88), "hallway": (0.55, 0.50, 0.45)}
WALL_RGB = [(0.93, 0.90, 0.82), (0.82, 0.88, 0.92), (0.90, 0.84, 0.84), (0.85, 0.91, 0.84),
            (0.95, 0.93, 0.88), (0.88, 0.85, 0.93), (0.93, 0.88, 0.78), (0.80, 0.84, 0.86)]
EXTERIOR_RGB = (0.6, 0.6, 0.62)


def room_colours(plan: FloorPlan, rng: np.random.Generator) -> list[dict]:
    """Distinct floor and wall colours per room (type palette with a small jitter)."""
    walls = rng.permutation(len(WALL_RGB))
    out = []
    for i, room in enumerate(plan.rooms):
        floor = np.clip(np.array(FLOOR_RGB[room.type]) + rng.uniform(-0.05, 0.05, 3), 0, 1)
        out.append({"floor": [round(float(c), 3) for c in floor],
                    "wall": [round(float(c), 3) for c in WALL_RGB[int(walls[i % len(walls)])]]})
    return out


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


def _add_mesh_geom(spec, body, name: str, mesh: trimesh.Trimesh, rgba) -> None:
    spec.add_mesh(name=name, uservert=np.round(mesh.vertices, 4).ravel().tolist(),
                  userface=mesh.faces.ravel().tolist())
    body.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_MESH, meshname=name, rgba=list(rgba) + [1.0],
                  group=VISUAL_GROUP, contype=0, conaffinity=0)


def build_spec(name: str, plan: FloorPlan, placements: list[Placement], colours: list[dict],
               meshdir: str):
    """The apartment as an MjSpec (not compiled). meshdir: where the furniture files are."""
    g = mujoco.mjtGeom
    spec = mujoco.MjSpec()
    spec.modelname = name
    spec.meshdir = meshdir
    spec.compiler.degree = False
    spec.visual.quality.shadowsize = 0  # shadows cost 7x on a CPU renderer
    spec.visual.global_.offwidth, spec.visual.global_.offheight = OFFSCREEN_SIZE
    spec.visual.headlight.ambient = [0.35, 0.35, 0.35]
    spec.visual.headlight.diffuse = [0.35, 0.35, 0.35]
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
                        diffuse=[0.45, 0.45, 0.45], specular=[0.05, 0.05, 0.05], castshadow=False)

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
    for room, colour in zip(plan.rooms, colours):
        x0, y0, x1, y1 = room.rect
        world.add_geom(name=f"struct/{room.name}/floor", type=g.mjGEOM_BOX,
                       pos=[(x0 + x1) / 2, (y0 + y1) / 2, -0.005], size=[(x1 - x0) / 2, (y1 - y0) / 2, 0.005],
                       rgba=colour["floor"] + [1.0], group=VISUAL_GROUP, contype=0, conaffinity=0)
        if skins[room.index]:
            _add_mesh_geom(spec, world, f"struct/{room.name}/walls",
                           trimesh.util.concatenate(skins[room.index]), colour["wall"])
    if skins[-1]:
        _add_mesh_geom(spec, world, "struct/exterior/walls", trimesh.util.concatenate(skins[-1]), EXTERIOR_RGB)

    specs: dict[str, object] = {}
    counts: dict[str, int] = {}
    for p in placements:
        if p.asset not in specs:
            specs[p.asset] = assetlib.load_spec(assetlib.load_index()[p.asset])
        instance = counts.get(p.cls, 0)
        counts[p.cls] = instance + 1
        frame = world.add_frame(pos=list(p.position), quat=[np.cos(p.yaw / 2), 0.0, 0.0, np.sin(p.yaw / 2)])
        frame.attach_body(specs[p.asset].copy().body("root"), catalog.object_prefix(p.cls, instance), "")
    return spec


def object_records(placements: list[Placement]) -> list[dict]:
    """The scene JSON's object list: class, instance, body name, pose and size, in model order."""
    out, counts = [], {}
    for p in placements:
        instance = counts.get(p.cls, 0)
        counts[p.cls] = instance + 1
        out.append({"class": p.cls, "instance": instance, "body": catalog.object_prefix(p.cls, instance) + "root",
                    "asset": p.asset, "room": p.room, "on": p.on,
                    "position": [round(float(v), 4) for v in p.position], "yaw": round(float(p.yaw), 4),
                    "size": [round(float(v), 4) for v in p.size]})
    return out
