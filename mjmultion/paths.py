"""Where the package's data and caches live, in a source checkout and in an installed wheel.

The shipped data (``assets/``: furniture, textures, the robot, ``assets/policies/``; ``scenes/``:
the apartments and their episodes) sits at the top level of the repository. The wheel carries
the same two folders as package data, ``mjmultion/_data/{assets,scenes}`` (``setup.py`` copies
them in at build time), so that the scenes' relative ``meshdir="../../assets/furniture"`` resolves
in both layouts. `DATA_ROOT` is the folder that holds them:

- installed (``pip install .`` or the wheel): the package's ``_data`` folder, found through
  ``importlib.resources``;
- a checkout (``pip install -e .``, or ``mjmultion`` imported from the repository): the repository.

Caches are written outside the package: ``$MJMULTION_CACHE`` when set, else the repository's
``.cache/`` in a checkout, else the user's cache folder (``$XDG_CACHE_HOME/mjmultion``, default
``~/.cache/mjmultion``), never ``site-packages``.
"""

from __future__ import annotations

import hashlib
import os
from importlib import resources
from pathlib import Path

DATA_NAME = "_data"  # the package data folder of an installed wheel (setup.py writes it)
DATA_DIRS = ("assets", "scenes")


def _installed_root() -> Path | None:
    """The wheel's ``mjmultion/_data`` folder, when this package has one on the file system."""
    data = resources.files("mjmultion") / DATA_NAME
    root = Path(str(data))  # MuJoCo and the loaders need real files, not a zip member
    return root if all((root / d).is_dir() for d in DATA_DIRS) else None


def _checkout_root() -> Path | None:
    """The repository this package was imported from, when it is a source checkout."""
    repo = Path(__file__).resolve().parents[1]
    return repo if (repo / "pyproject.toml").is_file() and all((repo / d).is_dir() for d in DATA_DIRS) else None


_INSTALLED = _installed_root()
REPO_DIR: Path | None = None if _INSTALLED is not None else _checkout_root()  # None when installed
if _INSTALLED is None and REPO_DIR is None:
    raise ImportError(f"mjmultion's data (assets/, scenes/) was found neither in the package "
                      f"({Path(__file__).resolve().parent / DATA_NAME}) nor beside it in a checkout "
                      f"({Path(__file__).resolve().parents[1]}): reinstall the package (pip install .) "
                      "or run it from a complete clone of the repository")
INSTALLED = _INSTALLED is not None
DATA_ROOT: Path = _INSTALLED if _INSTALLED is not None else REPO_DIR  # holds assets/ and scenes/

ASSETS_DIR = DATA_ROOT / "assets"
SCENES_DIR = DATA_ROOT / "scenes"
FURNITURE_DIR = ASSETS_DIR / "furniture"
TEXTURES_DIR = ASSETS_DIR / "textures"
ROBOT_DIR = ASSETS_DIR / "robot"
POLICIES_DIR = ASSETS_DIR / "policies"
EPISODES_DIR = SCENES_DIR / "episodes"


def _user_cache() -> Path:
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "mjmultion"


# The cache when $MJMULTION_CACHE is unset: the repository's .cache/ in a checkout, else the user's.
DEFAULT_CACHE = REPO_DIR / ".cache" if REPO_DIR is not None else _user_cache()


def cache_root() -> Path:
    """The cache folder now: ``$MJMULTION_CACHE`` (read at every call, so tests can point it
    elsewhere), else `DEFAULT_CACHE`."""
    return Path(os.environ.get("MJMULTION_CACHE") or DEFAULT_CACHE)


def data_relative(path: str | os.PathLike) -> str:
    """A path as a record names it: relative to `DATA_ROOT` when it lies inside it (``assets/policies/
    sam.pt`` both in a checkout and installed, so another clone or install names the same file),
    else the path as given."""
    try:
        return Path(path).resolve().relative_to(DATA_ROOT.resolve()).as_posix()
    except ValueError:
        return str(path)


def check_writable(path: str | os.PathLike, command: str) -> None:
    """Refuse to write into an installed package's data (site-packages): the release commands
    (ship-policy, generate-scenes --split, generate-episodes, generate-assets) rewrite the shipped
    files of a source checkout, and an installed copy is replaced by the next install. It ends the
    command (SystemExit, with the reason as its one line on stderr)."""
    if not INSTALLED:
        return
    try:
        Path(path).resolve().relative_to(DATA_ROOT.resolve())
    except ValueError:
        return
    raise SystemExit(f"mjmultion {command}: error: {path} is the installed package's data ({DATA_ROOT}), not a "
                     f"source checkout's: give an output folder of your own (--out), or run it from a clone of "
                     f"the repository (pip install -e .)")


def file_sha(path: str | os.PathLike) -> str:
    """The first 16 hex digits of a file's sha256: how an evaluation's config.json records the files
    its rows ran (policies, agent classes of one's own) and how a replaced shipped policy is named."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()[:16]
