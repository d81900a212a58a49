"""What a scene's description (NAME.json) must satisfy, alone and against its compiled XML.

`description_problems(meta)`: the JSON alone: the keys every stage reads, and finite numbers
where they must be (bounds with min < max, each object's position, yaw and size, each room's
polygon), so that no NaN or inverted box reaches the navigable grid.

`model_mismatches(meta, model)`: the JSON against the compiled model. Every object of
``objects`` (and of ``clutter``) has its body in the model, with the class (kind) and instance of
its name; the body lies within `POSITION_TOLERANCE` of the JSON's position; its geoms' extent,
measured in the frame of the JSON's yaw, matches the JSON's size within `SIZE_TOLERANCE` (so a
footprint moved, grown or turned in one file only is caught); every ``obj/`` (``clutter/``) body
of the model belongs to one of them; classes are catalogue names; and the bounds hold every geom
of the apartment (the walls' outer halves within `BOUNDS_TOLERANCE`) and every room.
"""

from __future__ import annotations

import math
import re

import mujoco
import numpy as np

from mjmultion import catalog

REQUIRED_KEYS = ("name", "seed", "bounds", "rooms", "objects")
OBJECT_KEYS = ("class", "instance", "body", "position", "yaw", "size")
CLUTTER_KEYS = ("kind", "instance", "body", "position")
POSITION_TOLERANCE = 0.05  # metres: a JSON object farther than this from its XML body is a mismatch
SIZE_TOLERANCE = 0.05  # metres, per axis: the JSON's size against the extent of the body's geoms
BOUNDS_TOLERANCE = 0.1  # metres: walls reach half their thickness (0.05 m) beyond the bounds
_BODY = re.compile(r"^(obj|clutter)/([^/]+)/(\d+)/")
_ROBOT = "robot/"


def _finite(value, n: int | None = None) -> bool:
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        return False
    return arr.ndim == (0 if n is None else 1) and (n is None or arr.shape == (n,)) and bool(np.isfinite(arr).all())


def description_problems(meta) -> list[str]:
    """What is missing or malformed in a scene description on its own (empty when it is sound)."""
    missing = [k for k in REQUIRED_KEYS if not isinstance(meta, dict) or k not in meta]
    if missing:
        return [f"lacks {', '.join(missing)}"]
    problems = []
    b = meta["bounds"]
    if not _finite(b, 4) or not (b[0] < b[2] and b[1] < b[3]):
        problems.append(f"bounds {b!r} are not [xmin, ymin, xmax, ymax] with finite xmin < xmax, ymin < ymax")
    for key, needed in (("objects", OBJECT_KEYS), ("clutter", CLUTTER_KEYS)):
        items = meta.get(key, [])
        if not isinstance(items, list):
            problems.append(f"{key} is not a list")
            continue
        for i, obj in enumerate(items):
            lacking = [k for k in needed if not isinstance(obj, dict) or k not in obj]
            if lacking:
                problems.append(f"{key}[{i}] lacks {', '.join(lacking)}")
                continue
            if not _finite(obj["position"], 3):
                problems.append(f"{key}[{i}] ({obj['body']}): position {obj['position']!r} is not 3 finite numbers")
            if "yaw" in obj and not _finite(obj["yaw"]):
                problems.append(f"{key}[{i}] ({obj['body']}): yaw {obj['yaw']!r} is not a finite number")
            if "size" in obj and not (_finite(obj["size"], 3) and min(obj["size"]) > 0):
                problems.append(f"{key}[{i}] ({obj['body']}): size {obj['size']!r} is not 3 positive numbers")
    rooms = meta["rooms"]
    if not isinstance(rooms, list) or not rooms:
        problems.append("rooms is not a non-empty list")
    else:
        for i, room in enumerate(rooms):
            poly = room.get("polygon") if isinstance(room, dict) else None
            if not (isinstance(poly, list) and len(poly) >= 3 and all(_finite(p, 2) for p in poly)):
                problems.append(f"rooms[{i}]: polygon {poly!r} is not a list of at least 3 finite [x, y] points")
    return problems


def _geom_points(model: mujoco.MjModel, data: mujoco.MjData, g: int) -> np.ndarray | None:
    """World points that bound geom g: a mesh's vertices, a primitive's box corners; None for planes."""
    gtype = int(model.geom_type[g])
    if gtype == mujoco.mjtGeom.mjGEOM_PLANE:
        return None
    if gtype == mujoco.mjtGeom.mjGEOM_MESH:
        m = int(model.geom_dataid[g])
        local = model.mesh_vert[model.mesh_vertadr[m]:model.mesh_vertadr[m] + model.mesh_vertnum[m]]
    else:
        centre, half = model.geom_aabb[g][:3], model.geom_aabb[g][3:]
        signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], dtype=np.float64)
        local = signs * half + centre
    return local @ data.geom_xmat[g].reshape(3, 3).T + data.geom_xpos[g]


def model_mismatches(meta: dict, model: mujoco.MjModel) -> list[str]:
    """Where a (sound) description and a compiled model of its XML disagree; robot bodies are ignored."""
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    bodies: dict[str, int] = {}
    for i in range(model.nbody):
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, i) or ""
        if name.startswith(("obj/", "clutter/")):
            bodies[name] = i
    points: dict[int, list[np.ndarray]] = {}  # body id -> its geoms' world points
    geoms: dict[int, list[int]] = {}  # body id -> its geom ids
    outside = []
    xmin, ymin, xmax, ymax = (float(v) for v in meta["bounds"])
    tol = BOUNDS_TOLERANCE
    for g in range(model.ngeom):
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or f"geom {g}"
        if name.startswith(_ROBOT):
            continue
        geoms.setdefault(int(model.geom_bodyid[g]), []).append(g)
        pts = _geom_points(model, data, g)
        if pts is None:
            continue
        points.setdefault(int(model.geom_bodyid[g]), []).append(pts)
        lo, hi = pts[:, :2].min(axis=0), pts[:, :2].max(axis=0)
        if lo[0] < xmin - tol or lo[1] < ymin - tol or hi[0] > xmax + tol or hi[1] > ymax + tol:
            outside.append(f"geom {name!r} reaches x {lo[0]:.2f}..{hi[0]:.2f}, y {lo[1]:.2f}..{hi[1]:.2f} m, "
                           f"outside the bounds {meta['bounds']} (tolerance {tol} m)")
    problems = outside[:1]
    for i, room in enumerate(meta["rooms"]):
        poly = np.asarray(room["polygon"], dtype=np.float64)
        if (poly[:, 0].min() < xmin - tol or poly[:, 1].min() < ymin - tol or poly[:, 0].max() > xmax + tol
                or poly[:, 1].max() > ymax + tol):
            problems.append(f"rooms[{i}] ({room.get('name')}) lies partly outside the bounds {meta['bounds']}")
    groups = [("obj", "objects", "class")]
    if "clutter" in meta:
        groups.append(("clutter", "clutter", "kind"))
    for prefix, key, label in groups:
        listed: set[tuple[str, int]] = set()
        for n, rec in enumerate(meta.get(key) or []):
            what, inst, body = rec.get(label), rec.get("instance"), rec.get("body")
            where = f"{key}[{n}] ({body})"
            if label == "class":
                try:
                    canonical = catalog.class_by_name(what).name
                except catalog.UnknownClassError:
                    problems.append(f"{where}: unknown class {what!r}; classes are "
                                    f"{', '.join(c.name for c in catalog.CLASSES)}")
                    continue
                if canonical != what:
                    problems.append(f"{where}: class {what!r} is not a catalogue name (use {canonical!r})")
                    continue
            listed.add((str(what), inst if isinstance(inst, int) else -1))
            if body not in bodies:
                problems.append(f"{where}: body {body!r} is not in the XML")
                continue
            m = _BODY.match(body)
            if m is None or m.group(1) != prefix or m.group(2) != what or int(m.group(3)) != inst:
                problems.append(f"{where}: {label} {what!r} instance {inst!r} does not match the body's name")
                continue
            bid = bodies[body]
            pos = np.asarray(rec["position"], dtype=np.float64)
            d = float(np.linalg.norm(data.xpos[bid] - pos))
            if not d <= POSITION_TOLERANCE:
                xyz = ", ".join(f"{v:.3f}" for v in data.xpos[bid])
                problems.append(f"{where}: position {[round(float(v), 3) for v in pos]} is {d:.3f} m from the "
                                f"XML body's [{xyz}] (tolerance {POSITION_TOLERANCE} m)")
                continue
            missing = _missing_geometry(model, geoms.get(bid, []), collides=prefix == "obj")
            if missing:
                problems.append(f"{where}: the XML body has {missing}: the object could not be "
                                f"{'seen' if 'visible' in missing else 'bumped into'}")
                continue
            if "size" in rec and points.get(bid):
                problems += _size_mismatch(where, rec, np.concatenate(points[bid]), data.xpos[bid])
        for name in bodies:
            m = _BODY.match(name)
            if not name.startswith(prefix + "/") or (m is not None and (m.group(2), int(m.group(3))) in listed):
                continue
            if m is not None and prefix == "obj" and not _known_class(m.group(2)):
                problems.append(f"XML body {name!r} has class {m.group(2)!r}, which is not a catalogue class "
                                f"(classes are {', '.join(c.name for c in catalog.CLASSES)})")
            else:
                problems.append(f"XML body {name!r} is not in the JSON's {key}")
    return problems


def _missing_geometry(model: mujoco.MjModel, geom_ids: list[int], collides: bool) -> str:
    """What a listed object's body lacks: a visible geom (any group but 3, the collision primitives'),
    and for a catalogue object a colliding one too (rugs, clutter, are only drawn); '' if nothing."""
    if not geom_ids:
        return "no geoms at all (no visible geom)"
    if not any(int(model.geom_group[g]) != 3 for g in geom_ids):
        return "no visible geom (only collision primitives, group 3)"
    if collides and not any(model.geom_contype[g] or model.geom_conaffinity[g] for g in geom_ids):
        return "no colliding geom (contype and conaffinity 0 on all of them)"
    return ""


def _known_class(name: str) -> bool:
    try:
        return catalog.class_by_name(name).name == name
    except catalog.UnknownClassError:
        return False


def _size_mismatch(where: str, rec: dict, pts: np.ndarray, origin: np.ndarray) -> list[str]:
    """The body's extent in the frame of the JSON's position and yaw against the JSON's size."""
    yaw = float(rec.get("yaw", 0.0))
    c, s = math.cos(yaw), math.sin(yaw)
    rel = pts - origin
    local = np.stack([rel[:, 0] * c + rel[:, 1] * s, -rel[:, 0] * s + rel[:, 1] * c, rel[:, 2]], axis=1)
    extent = local.max(axis=0) - local.min(axis=0)
    size = np.asarray(rec["size"], dtype=np.float64)
    if np.all(np.abs(extent - size) <= SIZE_TOLERANCE):
        return []
    return [f"{where}: size {[round(float(v), 3) for v in size]} at yaw {yaw:.3f} does not match the XML geoms' "
            f"extent {[round(float(v), 3) for v in extent]} (tolerance {SIZE_TOLERANCE} m per axis)"]
