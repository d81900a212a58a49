"""The wheel installs anywhere: built from this checkout (through its sdist), installed (not
editable) into a fresh virtual environment outside the repository, it loads a shipped apartment, its
episodes, the furniture, the robot and the shipped SAM policy from where it is installed, and
caches outside ``site-packages``.

The fresh environment gets the third-party dependencies without downloading: a ``.pth`` file names
this venv's ``site-packages``. Python adds such a directory to ``sys.path`` without running the
``.pth`` files in it, so the checkout's editable finder (``__editable__.mjmultion-*.pth``) stays out
and ``import mjmultion`` can only find the wheel (checked).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import sysconfig
import tarfile
import time
import zipfile
from pathlib import Path

import pytest

pytestmark = pytest.mark.slow  # ~15 s: an sdist, a wheel and a fresh venv; run by `bash tools/test.sh -m slow` (CI)

REPO = Path(__file__).resolve().parents[1]
DATA_DIRS = ("assets", "scenes")  # setup.py's, mjmultion.paths'
MAX_WHEEL_MB = 25  # the shipped data is ~9 MB on disk, ~5.5 MB zipped
SKIPPED_PARTS = ("__pycache__",)

ROLLOUT = r"""
import json, sys
from pathlib import Path
import mjmultion
from mjmultion import paths
from mjmultion.agents import make_agent
from mjmultion.agents.learned import default_policy_path
from mjmultion.evaluation.evaluate import recorded_path
from mjmultion.runner import run_episode
from mjmultion.task.geodesics import cache_dir

env = mjmultion.load("Alderbrook", k=2, episode=0, max_steps=30)
agent = make_agent("sam", seed=0)
result, trajectory = run_episode(env, agent)
episodes = list(mjmultion.iter_episodes("test", 2, scenes=["Alderbrook"]))
print(json.dumps({
    "module": mjmultion.__file__, "installed": paths.INSTALLED, "repo_dir": str(paths.REPO_DIR),
    "data_root": str(paths.DATA_ROOT), "scene_xml": str(env.task.scene.xml_path),
    "robot_xml": str(__import__("mjmultion.robot.model", fromlist=["x"]).ROBOT_XML),
    "policy": str(agent.source.policy.path), "default_policy": str(default_policy_path("sam")),
    "recorded": recorded_path(default_policy_path("sam")), "cache": str(cache_dir()),
    "episodes": len(episodes), "timesteps": int(result.timesteps), "actions": len(trajectory.actions),
    "editable_finder_loaded": any("__editable__" in getattr(f, "__module__", "") for f in sys.meta_path),
}))
"""


def _under(path: str | Path, root: Path) -> bool:
    return Path(path).resolve().is_relative_to(root.resolve())


def _run(cmd: list[str], **kw) -> subprocess.CompletedProcess:
    done = subprocess.run(cmd, capture_output=True, text=True, **kw)
    assert done.returncode == 0, f"{' '.join(map(str, cmd))} failed:\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    return done


def _shipped_files(name: str) -> set[str]:
    root = REPO / name
    return {p.relative_to(REPO).as_posix() for p in root.rglob("*") if p.is_file()
            and not any(part in SKIPPED_PARTS or part.startswith(".") for part in p.relative_to(root).parts)}


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    """The wheel as `python -m build` makes it: an sdist of the checkout, then a wheel built from the
    unpacked sdist (so MANIFEST.in is checked too, and nothing is built inside the repository)."""
    tmp = tmp_path_factory.mktemp("build")
    sdist = _run([sys.executable, "-c", "import sys; from setuptools import build_meta as b; "
                  "print(b.build_sdist(sys.argv[1]))", str(tmp)], cwd=REPO).stdout.strip().splitlines()[-1]
    with tarfile.open(tmp / sdist) as tar:
        tar.extractall(tmp / "src", filter="data")
    (src,) = (tmp / "src").iterdir()
    _run([sys.executable, "-m", "pip", "wheel", str(src), "--no-deps", "--no-build-isolation", "--no-index",
          "-q", "-w", str(tmp / "dist")], cwd=tmp)
    (found,) = (tmp / "dist").glob("mjmultion-*.whl")
    return found


def test_wheel_holds_the_package_and_its_data_and_nothing_else(wheel):
    size_mb = wheel.stat().st_size / 2 ** 20
    assert size_mb < MAX_WHEEL_MB, f"the wheel is {size_mb:.1f} MB"
    names = set(zipfile.ZipFile(wheel).namelist())
    tops = {n.split("/")[0] for n in names}
    assert tops == {"mjmultion", "mjmultion-0.1.0.dist-info"}, tops  # no runs/, .venv, docs/, tests/, tools/
    assert not [n for n in names if "__pycache__" in n or "/." in n or n.startswith(".")]
    # every module of the package, and no stale one from an earlier build
    modules = {p.relative_to(REPO).as_posix() for p in (REPO / "mjmultion").rglob("*.py")
               if "__pycache__" not in p.parts}
    assert {n for n in names if n.endswith(".py")} == modules
    # every shipped data file, at mjmultion/_data/<its path in the repository>
    for name in DATA_DIRS:
        shipped = {f"mjmultion/_data/{f}" for f in _shipped_files(name)}
        inside = {n for n in names if n.startswith(f"mjmultion/_data/{name}/")}
        assert shipped and inside == shipped, (sorted(shipped - inside)[:5], sorted(inside - shipped)[:5])
    assert "mjmultion-0.1.0.dist-info/licenses/LICENSE" in names
    meta = zipfile.ZipFile(wheel).read("mjmultion-0.1.0.dist-info/METADATA").decode()
    assert "License-Expression: Apache-2.0" in meta and "License-File: LICENSE" in meta


def test_the_installed_wheel_loads_shipped_data_and_runs_sam_from_outside_the_repository(wheel, tmp_path):
    t0 = time.perf_counter()
    venv = tmp_path / "venv"
    _run([sys.executable, "-m", "venv", "--without-pip", str(venv)])
    python = venv / "bin" / "python"
    where = "import sysconfig; print(sysconfig.get_paths()['purelib'])"
    purelib = Path(_run([str(python), "-c", where]).stdout.strip())
    deps = {sysconfig.get_paths()["purelib"], sysconfig.get_paths()["platlib"]}
    (purelib / "_mjmultion_test_deps.pth").write_text("\n".join(sorted(deps)) + "\n")
    # the dependencies are there, the checkout's editable mjmultion is not
    probe = subprocess.run([str(python), "-c", "import mujoco, torch; import mjmultion"], cwd=tmp_path,
                           capture_output=True, text=True)
    assert "No module named 'mjmultion'" in probe.stderr, probe.stderr[-2000:]
    _run([sys.executable, "-m", "pip", "--python", str(python), "install", "--no-deps", "--no-index", "-q", str(wheel)])
    installed = purelib / "mjmultion"
    before = {p for p in installed.rglob("*") if "__pycache__" not in p.parts}

    work, cache = tmp_path / "elsewhere", tmp_path / "xdg"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "MJMULTION_CACHE", "VIRTUAL_ENV")}
    env.update(XDG_CACHE_HOME=str(cache), MUJOCO_GL=os.environ.get("MUJOCO_GL", "egl"))
    done = _run([str(python), "-c", ROLLOUT], cwd=work, env=env)
    got = json.loads(done.stdout.strip().splitlines()[-1])

    assert got["installed"] and got["repo_dir"] == "None" and not got["editable_finder_loaded"]
    for key in ("module", "data_root", "scene_xml", "robot_xml", "policy", "default_policy"):
        assert _under(got[key], installed) and not _under(got[key], REPO), (key, got[key])
    assert Path(got["policy"]).name == "sam.pt" and got["recorded"] == "assets/policies/sam.pt"
    assert got["episodes"] > 0 and 0 < got["timesteps"] <= 30 and got["actions"] == got["timesteps"]
    # caches go to the user's cache folder, nothing new is written into site-packages
    assert _under(got["cache"], cache / "mjmultion"), got["cache"]
    assert any(p.is_file() for p in (cache / "mjmultion").rglob("*")), "nothing was cached"
    # the console command the wheel installs
    assert "bench" in _run([str(venv / "bin" / "mjmultion"), "--help"], cwd=work, env=env).stdout
    after = {p for p in installed.rglob("*") if "__pycache__" not in p.parts}
    assert after == before, sorted(map(str, after - before))[:5]
    print(f"wheel install + load + 30-step SAM rollout: {time.perf_counter() - t0:.1f} s")
