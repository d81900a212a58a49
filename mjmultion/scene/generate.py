"""One seed -> one valid apartment: floor plan, furniture, MJCF, navigability check, files.

Everything is drawn from one ``np.random.Generator`` made from the seed, so the
same seed gives byte-identical XML, JSON and PNG. An apartment that fails the
validity check (rooms not connected for the robot, an object with no navigable
cell within d_s, a gap the navigable grid calls passable that is narrower than
the robot's disk: `navgrid.validate_for_robot`) is thrown away and the generator
draws again from the same stream.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path

import cv2
import mujoco
import numpy as np

from mjmultion import assets as assetlib
from mjmultion import catalog
from mjmultion.scene import navgrid
from mjmultion.scene.build import (
    _pieces,
    _slab,
    build_spec,
    draw_lighting,
    object_records,
    room_colours,
)
from mjmultion.scene.floorplan import FloorPlan, FloorPlanError, draw_room_count, generate_floorplan
from mjmultion.scene.furnish import FurnishError, Placement, without_assets
from mjmultion.scene.room_rules import furnish_plan
from mjmultion.textures import TEXTURE_DIR

GENERATOR_VERSION = 2  # 2: homes of 4-12 rooms with corridors, L/U outlines, clutter, textures, lighting
PICTURE_RES = 0.025  # metres per pixel of the top-down PNG


class SceneGenerationError(RuntimeError):
    """An apartment request that cannot be met."""


@dataclass
class GeneratedScene:
    name: str
    seed: int
    spec: mujoco.MjSpec
    model: mujoco.MjModel
    meta: dict
    nav: navgrid.NavGrid

    def picture(self) -> np.ndarray:
        return navgrid.draw_topdown(self.meta, PICTURE_RES)


def _wall_polygons(plan: FloorPlan) -> list[list[list[float]]]:
    out = []
    for wall in plan.walls:
        for a, b in _pieces(wall, plan):
            lo, hi = _slab(wall, a, b, 0, 0.0, 1.0, full=True).bounds
            out.append([[round(float(x), 4), round(float(y), 4)] for x, y in
                        ((lo[0], lo[1]), (hi[0], lo[1]), (hi[0], hi[1]), (lo[0], hi[1]))])
    return out


def _meta(name: str, seed: int, plan: FloorPlan, colours, lighting, placements) -> dict:
    objects, clutter = object_records(placements)
    counts: dict[str, int] = {}
    for o in objects:
        counts[o["class"]] = counts.get(o["class"], 0) + 1
    return {
        "name": name,
        "seed": int(seed),
        "generator_version": GENERATOR_VERSION,
        "bounds": [round(v, 4) for v in plan.bounds],
        "area": round(plan.area, 2),
        "outline": plan.outline,
        "rooms": [{"name": r.name, "type": r.type, "polygon": [[round(x, 4), round(y, 4)] for x, y in r.polygon()],
                   "area": round(r.area, 2), "floor_color": c["floor"], "floor_texture": c["floor_texture"],
                   "wall_color": c["wall"], "wall_texture": c["wall_texture"]} for r, c in zip(plan.rooms, colours)],
        "lighting": lighting,
        "doors": [{"rooms": list(d.rooms), "center": [round(v, 4) for v in d.center], "width": round(d.width, 4),
                   "open": d.open} for d in plan.doors],
        "walls": _wall_polygons(plan),
        "objects": objects,
        "clutter": clutter,
        "counts": dict(sorted(counts.items())),
        "topdown": navgrid.topdown_transform(plan.bounds, PICTURE_RES),
    }


def _style(placements: list[Placement], rng: np.random.Generator) -> None:
    """Colours per placed piece from its materials' palettes: one asset, many looks."""
    index = assetlib.load_index()
    for p in placements:
        p.colors = tuple(tuple(c) for c in assetlib.style_colors(index[p.asset], rng))


def generate_scene(seed: int, name: str | None = None, n_rooms: int | None = None,
                   extra: dict[str, int] | None = None, max_tries: int = 30,
                   exclude_assets: tuple[str, ...] = ()) -> GeneratedScene:
    """A valid apartment for a seed; raises SceneGenerationError when none can be made.

    exclude_assets: asset (mesh) names no piece may use (`furnish.without_assets`); the apartment
    then differs from the seed's usual one."""
    if exclude_assets:
        with without_assets(exclude_assets):
            return generate_scene(seed, name, n_rooms, extra, max_tries)
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, not {seed!r}")
    name = name or f"apt_{seed:05d}"
    extra = {catalog.class_by_name(c).name: n for c, n in (extra or {}).items()}
    for cls, n in extra.items():
        if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 0:
            raise ValueError(f"extra count for {cls} must be a non-negative integer, not {n!r}")
    rng = np.random.default_rng(int(seed))
    if n_rooms is None:  # drawn once: redrawing on every retry would favour small apartments
        n_rooms = draw_room_count(rng)
    reasons = []
    for _ in range(max_tries):
        try:
            plan = generate_floorplan(rng, n_rooms)
        except FloorPlanError as err:
            raise SceneGenerationError(str(err)) from err
        colours = room_colours(plan, rng)
        try:
            placements = furnish_plan(plan, rng, extra)
        except FurnishError as err:
            reasons.append(str(err))
            continue
        _style(placements, rng)
        lighting = draw_lighting(rng)
        spec = build_spec(name, plan, placements, colours, lighting, meshdir=str(assetlib.ASSET_DIR),
                          texturedir=str(TEXTURE_DIR))
        model = spec.compile()
        data = mujoco.MjData(model)
        mujoco.mj_kinematics(model, data)
        meta = _meta(name, seed, plan, colours, lighting, placements)
        nav = navgrid.compute_navgrid(model, data, meta["bounds"], meta["rooms"])
        problems = navgrid.validate_for_robot(nav, model, data, meta["rooms"], meta["objects"], meta["doors"])
        if problems:
            reasons.append("; ".join(problems[:3]))
            continue
        return GeneratedScene(name, int(seed), spec, model, meta, nav)
    summary = "; ".join(sorted(set(reasons))[:5])
    raise SceneGenerationError(f"no valid apartment for seed {seed} after {max_tries} tries: {summary}")


def write_scene(scene: GeneratedScene, out_dir: str | os.PathLike) -> Path:
    """Write NAME.xml, NAME.json and NAME.png into out_dir; returns the XML path."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    xml = scene.spec.to_xml()
    # the asset folders relative to the written file, so that the repository can move
    for attr, folder in (("meshdir", assetlib.ASSET_DIR), ("texturedir", TEXTURE_DIR)):
        absolute = f'{attr}="{folder}'
        if absolute not in xml:
            raise SceneGenerationError(f"{attr} {folder} not found in the XML of {scene.name}")
        xml = xml.replace(absolute, f'{attr}="{os.path.relpath(folder, out.resolve())}', 1)
    (out / f"{scene.name}.xml").write_text(xml)
    (out / f"{scene.name}.json").write_text(json.dumps(scene.meta, indent=1) + "\n")
    cv2.imwrite(str(out / f"{scene.name}.png"), cv2.cvtColor(scene.picture(), cv2.COLOR_RGB2BGR))
    return out / f"{scene.name}.xml"
