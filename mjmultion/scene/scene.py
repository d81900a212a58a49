"""Scenes: find, load and compile them, with clear errors for bad input.

Three kinds of reference, all taken by `load_scene` (and so by ``mjmultion.load``, the
Gymnasium environment and the tools):

- a shipped scene by name (``"Alderbrook"``, searched in the split or in every split);
- an apartment on disk by the path of its XML (``path/to/NAME.xml``, with ``NAME.json`` beside
  it, as ``tools/generate_scenes.py --out DIR`` writes them);
- a fresh apartment ``"procedural:SEED"`` (SEED >= 0), generated on first use with generator seed
  `PROCEDURAL_SEED_OFFSET` + SEED and kept in the cache (`procedural_dir`), named
  ``proc_<SEED:06d>``.

Every load cross-checks the JSON against the compiled XML (`Scene.check`): a description that
does not match its model is refused rather than trusted.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
import tempfile
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import mujoco

from mjmultion import catalog, paths
from mjmultion.scene.check import description_problems, model_mismatches

SCENES_DIR = paths.SCENES_DIR  # the repository's scenes/, or the installed package's (mjmultion.paths)
DEFAULT_CACHE = paths.DEFAULT_CACHE  # as task.geodesics; $MJMULTION_CACHE overrides both
SPLITS = ("train", "test")
PROCEDURAL_PREFIX = "procedural:"
SHOWN_PROBLEMS = 3  # mismatches named in a refusal (the rest are counted)
# Generator seed of procedural:SEED = offset + SEED: far above the shipped splits' seeds
# (scenes/manifest.json, 1000+ and 5000+; tests/test_any_scene.py checks), so a fresh apartment
# is never a shipped one.
PROCEDURAL_SEED_OFFSET = 1_000_000


class SceneError(ValueError):
    """A missing, unknown or corrupt scene."""


@dataclass
class Scene:
    name: str
    xml_path: Path
    meta: dict
    split: str | None = None  # the shipped split; None for apartments on disk and procedural ones
    ref: str = ""  # what load_scene takes to load this scene again (shipped name, procedural:SEED, XML path)

    def __post_init__(self) -> None:
        self.xml_path = Path(self.xml_path)
        if not self.ref:
            self.ref = self.name if self.split is not None else str(self.xml_path.resolve())

    @property
    def shipped(self) -> bool:
        """A shipped scene (it has episode files); otherwise episodes are drawn on the fly."""
        return self.split is not None

    @property
    def json_path(self) -> Path:
        return self.xml_path.with_suffix(".json")

    @property
    def objects(self) -> list[dict]:
        return self.meta["objects"]

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        return tuple(self.meta["bounds"])

    def classes(self) -> list[str]:
        """Classes present, in catalogue order."""
        return sorted({o["class"] for o in self.objects}, key=catalog.class_id)

    def room_classes(self) -> tuple:
        """(polygon [(x, y), ...], frozenset of the goal classes standing in it) per room, in the
        description's room order. Privileged: what a room-level prior would know."""
        held = [set() for _ in self.meta["rooms"]]
        for o in self.objects:
            held[o["room"]].add(o["class"])
        return tuple((tuple(tuple(v) for v in r["polygon"]), frozenset(h)) for r, h in zip(self.meta["rooms"], held))

    def fingerprint(self) -> str:
        """A hash of the XML and JSON bytes (an evaluation records it to refuse a changed apartment)."""
        h = hashlib.sha1(self.xml_path.read_bytes())
        h.update(self.json_path.read_bytes())
        return h.hexdigest()[:16]

    def spec(self) -> mujoco.MjSpec:
        """The parsed MJCF.

        Scene XMLs name their mesh and texture directories relative to their own directory. When
        such a directory does not resolve from where the XML now lies (a shipped scene copied
        elsewhere, a moved output directory), it is looked up as seen from the shipped scenes'
        directories, then as the shipped ``assets/<last part>`` (furniture, textures);
        when none exists the compile error names the scene file.
        """
        try:
            spec = mujoco.MjSpec.from_file(str(self.xml_path))
        except Exception as err:
            raise SceneError(f"scene {self.name!r}: cannot parse {self.xml_path}: {err}") from err
        for attr in ("meshdir", "texturedir"):
            value = getattr(spec, attr, "") or ""
            if not value or Path(value).is_absolute() or (self.xml_path.parent / value).is_dir():
                continue
            candidates = [SCENES_DIR / s / value for s in SPLITS] + [paths.ASSETS_DIR / Path(value).name]
            found = next((c.resolve() for c in candidates if c.is_dir()), None)
            if found is not None:
                setattr(spec, attr, str(found))
        return spec

    def compile_spec(self, spec: mujoco.MjSpec) -> mujoco.MjModel:
        """Compile this scene's spec (perhaps with a robot attached), errors naming the scene file."""
        try:
            return spec.compile()
        except Exception as err:
            hint = ""
            if "opening file" in str(err) or "resource not found" in str(err).lower():
                hint = (f" (meshes are read from meshdir {spec.meshdir!r}, textures from texturedir "
                        f"{spec.texturedir!r}; a scene XML names them relative to its own directory: keep it where "
                        "tools/generate_scenes.py wrote it, or regenerate it there with --out DIR)")
            raise SceneError(f"scene {self.name!r}: cannot compile {self.xml_path}: {err}{hint}") from err

    def compile(self) -> mujoco.MjModel:
        return self.compile_spec(self.spec())

    @cached_property
    def model(self) -> mujoco.MjModel:
        return self.compile()

    def check(self, model: mujoco.MjModel) -> None:
        """Cross-check the JSON against a compiled model of the XML (`check.model_mismatches`: bodies,
        classes, instances, positions, sizes and yaws, bounds; robot bodies are ignored). Raises
        SceneError naming both files and the first mismatches."""
        problems = model_mismatches(self.meta, model)
        if problems:
            shown = "; ".join(problems[:SHOWN_PROBLEMS])
            more = f" (and {len(problems) - SHOWN_PROBLEMS} more)" if len(problems) > SHOWN_PROBLEMS else ""
            raise SceneError(f"scene {self.xml_path} does not match its description {self.json_path}: "
                             f"{shown}{more}; regenerate both files (tools/generate_scenes.py)")


def list_scenes(split: str) -> list[str]:
    if split not in SPLITS:
        raise SceneError(f"unknown split {split!r}; splits are {', '.join(SPLITS)}")
    return sorted(p.stem for p in (SCENES_DIR / split).glob("*.xml"))


def _read_meta(path: Path) -> dict:
    try:
        meta = json.loads(path.read_text())
    except FileNotFoundError as err:
        raise SceneError(f"scene description {path} is missing") from err
    except (json.JSONDecodeError, UnicodeDecodeError) as err:
        raise SceneError(f"scene description {path} is corrupt: {err}") from err
    problems = description_problems(meta)
    if problems:
        more = f" (and {len(problems) - 1} more)" if len(problems) > 1 else ""
        raise SceneError(f"scene description {path} {problems[0]}{more}" if problems[0].startswith("lacks")
                         else f"scene description {path}: {problems[0]}{more}")
    return meta


# ---- procedural scenes ---------------------------------------------------------------------------------
def parse_procedural(ref: str, allow_range: bool = False) -> list[int]:
    """The seeds of ``procedural:SEED`` (or, with allow_range, ``procedural:FIRST-LAST``, inclusive)."""
    text = str(ref)[len(PROCEDURAL_PREFIX):].strip() if str(ref).startswith(PROCEDURAL_PREFIX) else None
    rule = ("SEED must be a non-negative integer (e.g. procedural:42"
            + (", or a range procedural:0-99)" if allow_range else ")"))
    if text is None:
        raise SceneError(f"{ref!r} is not a procedural scene reference: write procedural:SEED; {rule}")
    if allow_range:
        m = re.fullmatch(r"(\d+)-(\d+)", text)
        if m:
            lo, hi = int(m.group(1)), int(m.group(2))
            if hi < lo:
                raise SceneError(f"procedural range {text!r} is empty: its last seed {hi} is below its first {lo}")
            return list(range(lo, hi + 1))
    if not re.fullmatch(r"\d+", text):
        raise SceneError(f"procedural scene seed {text!r} (in {ref!r}) is not valid: {rule}")
    return [int(text)]


def procedural_name(seed: int) -> str:
    return f"proc_{int(seed):06d}"


def procedural_dir() -> Path:
    """Where procedural apartments are kept: ``$MJMULTION_CACHE`` (default `paths.DEFAULT_CACHE`: ``<repo>/.cache``
    in a checkout, the user's cache folder when installed)
    ``/procedural/v<GENERATOR_VERSION>/proc_<SEED>/proc_<SEED>.{xml,json,png}``."""
    from mjmultion.scene.generate import GENERATOR_VERSION

    root = Path(os.environ.get("MJMULTION_CACHE") or DEFAULT_CACHE)
    return root / "procedural" / f"v{GENERATOR_VERSION}"


def procedural_scene_path(seed: int) -> Path:
    """The XML of procedural:SEED, generated (and written atomically into the cache) if missing."""
    name = procedural_name(seed)
    root = procedural_dir()
    final = root / name
    xml = final / f"{name}.xml"
    if xml.is_file() and xml.with_suffix(".json").is_file():
        return xml
    from mjmultion.scene.generate import generate_scene, write_scene

    gen_seed = PROCEDURAL_SEED_OFFSET + int(seed)
    try:
        generated = generate_scene(gen_seed, name=name)
    except (RuntimeError, ValueError) as err:
        raise SceneError(f"procedural:{seed}: cannot generate an apartment (generator seed {gen_seed}): {err}") \
            from err
    root.mkdir(parents=True, exist_ok=True)
    # Written into a sibling temporary directory (the same depth, so the same relative meshdir) and
    # renamed into place in one step: a process that builds the same seed at the same time either
    # wins the rename or finds the finished files; nobody reads half-written ones.
    tmp = Path(tempfile.mkdtemp(prefix=f".{name}.", dir=root))
    try:
        os.chmod(tmp, 0o755)  # mkdtemp makes it private; the cache is shared like any build output
        write_scene(generated, tmp)
        try:
            os.replace(tmp, final)
        except OSError:
            if not xml.is_file():  # not a lost race: a real failure
                raise
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return xml


# ---- loading ---------------------------------------------------------------------------------------------
_CHECKED: set = set()  # (xml, json) file signatures already cross-checked in this process


def _signature(scene: Scene) -> tuple:
    a, b = scene.xml_path.stat(), scene.json_path.stat()
    return str(scene.xml_path.resolve()), a.st_mtime_ns, a.st_size, b.st_mtime_ns, b.st_size


def _checked(scene: Scene, check: bool) -> Scene:
    if check:
        sig = _signature(scene)
        if sig not in _CHECKED:
            scene.check(scene.model)
            _CHECKED.add(sig)
    return scene


def _looks_like_path(name) -> bool:
    text = str(name)
    return isinstance(name, os.PathLike) or text.endswith((".xml", ".json")) or "/" in text or os.sep in text


def _shipped_split(xml: Path) -> str | None:
    xml = xml.resolve()
    for s in SPLITS:
        if xml.parent == (SCENES_DIR / s).resolve():
            return s
    return None


def _path_scene(path: Path) -> Scene:
    if path.is_dir():
        raise SceneError(f"{path} is a directory: give one apartment's NAME.xml (tools/evaluate.py --scenes "
                         "takes a directory of apartments)")
    if path.suffix == ".json":
        path = path.with_suffix(".xml")
    if not path.exists():
        raise SceneError(f"scene file {path} does not exist")
    if path.suffix != ".xml":
        raise SceneError(f"scene file {path} is not an apartment's MJCF NAME.xml")
    json_path = path.with_suffix(".json")
    if not json_path.is_file():
        raise SceneError(f"scene file {path} has no description {json_path} beside it: an apartment is NAME.xml "
                         "with NAME.json (tools/generate_scenes.py --out DIR writes both)")
    split = _shipped_split(path)
    if split is not None:  # the shipped file itself: the shipped scene, with its episodes
        return Scene(path.stem, path, _read_meta(json_path), split)
    return Scene(path.stem, path, _read_meta(json_path))


def apartment_files(directory: str | os.PathLike) -> list[Path]:
    """Every NAME.xml of a directory with its NAME.json, sorted; SceneError when there is none."""
    d = Path(directory)
    if not d.exists():
        raise SceneError(f"scene directory {d} does not exist")
    if not d.is_dir():
        raise SceneError(f"{d} is not a directory")
    xmls = sorted(d.glob("*.xml"))
    pairs = [x for x in xmls if x.with_suffix(".json").is_file()]
    if not pairs:
        lonely = f" ({len(xmls)} XML file(s) without their JSON)" if xmls else ""
        raise SceneError(f"directory {d} holds no apartments: none of its NAME.xml files has its NAME.json beside "
                         f"it{lonely}; write some with tools/generate_scenes.py --out {d}")
    return pairs


def is_shipped_ref(ref: str) -> bool:
    """A reference that names a shipped scene (not procedural:SEED, not a path); no I/O."""
    text = str(ref)
    return not text.startswith(PROCEDURAL_PREFIX) and not _looks_like_path(ref)


def scene_name(ref: str) -> str:
    """The name a scene reference loads as (procedural:42 -> proc_000042, a path -> its stem), no I/O."""
    text = str(ref)
    if text.startswith(PROCEDURAL_PREFIX):
        return procedural_name(parse_procedural(text)[0])
    return Path(text).stem if _looks_like_path(ref) else text


def load_scene(name: str | os.PathLike, split: str | None = None, check: bool = True) -> Scene:
    """A scene by name (searched in the split, or in every split), by the path of its XML, or
    ``procedural:SEED``. ``split`` only narrows the search for names. With check (the default)
    the JSON is cross-checked against the compiled XML (once per file version and process)."""
    if not isinstance(name, (str, os.PathLike)) or not str(name):
        raise SceneError(f"scene must be a shipped scene's name, the path of an apartment's NAME.xml or "
                         f"procedural:SEED, not {name!r}")
    text = str(name)
    if text.startswith(PROCEDURAL_PREFIX):
        seed = parse_procedural(text)[0]
        xml = procedural_scene_path(seed)
        return _checked(Scene(xml.stem, xml, _read_meta(xml.with_suffix(".json")), None, f"procedural:{seed}"), check)
    if _looks_like_path(name):
        return _checked(_path_scene(Path(name)), check)
    splits = SPLITS if split is None else (split,)
    for s in splits:
        if s not in SPLITS:
            raise SceneError(f"unknown split {s!r}; splits are {', '.join(SPLITS)}")
        xml = SCENES_DIR / s / f"{name}.xml"
        if xml.is_file():
            return _checked(Scene(text, xml, _read_meta(xml.with_suffix(".json")), s), check)
    if text and Path(text).exists():  # a bare relative path such as "apartment" (a directory) or "apt.XML"
        return _checked(_path_scene(Path(text)), check)
    known = {s: list_scenes(s) for s in splits}
    listing = "; ".join(f"{s}: {', '.join(v) or '(none)'}" for s, v in known.items())
    raise SceneError(f"unknown scene {name!r}; known scenes are {listing} (or give the path of an apartment's "
                     "NAME.xml, or procedural:SEED)")
