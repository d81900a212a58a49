"""The one build step pyproject.toml cannot say: the wheel carries the top-level ``assets/`` and
``scenes/`` as package data, ``mjmultion/_data/{assets,scenes}`` (read through `mjmultion.paths`).

An editable install (``pip install -e .``) copies nothing: it reads the repository's own folders.
"""

import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

ROOT = Path(__file__).resolve().parent
DATA_DIRS = ("assets", "scenes")  # mjmultion.paths.DATA_DIRS
SKIP = shutil.ignore_patterns("__pycache__", "*.pyc", ".*")


class BuildPyWithData(build_py):
    def run(self) -> None:
        if getattr(self, "editable_mode", False):
            return super().run()
        # a fresh copy every build: a module or data file removed from the source must not ship from build/
        shutil.rmtree(Path(self.build_lib) / "mjmultion", ignore_errors=True)
        super().run()
        missing = [d for d in DATA_DIRS if not (ROOT / d).is_dir()]
        if missing:
            raise SystemExit(f"cannot build mjmultion: {', '.join(missing)}/ missing beside setup.py ({ROOT})")
        data = Path(self.build_lib) / "mjmultion" / "_data"
        for name in DATA_DIRS:
            shutil.rmtree(data / name, ignore_errors=True)
            shutil.copytree(ROOT / name, data / name, ignore=SKIP)


setup(cmdclass={"build_py": BuildPyWithData})
