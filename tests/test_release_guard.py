"""The release commands refuse to write into an installed package's data (site-packages).

The installed data is played by a temporary folder (paths.DATA_ROOT), so that a command that failed
to refuse would write there, never into the repository's shipped files."""

from __future__ import annotations

import json
import shutil

import pytest

from mjmultion import paths
from mjmultion.agents import learned
from mjmultion.commands import generate_assets, generate_episodes, generate_scenes, ship_policy

REFUSED = "error: .* is the installed package's data .* give an output folder of your own"


@pytest.fixture
def data(monkeypatch, tmp_path):
    """An installed package whose data root is tmp_path/data."""
    root = tmp_path / "data"
    monkeypatch.setattr(paths, "INSTALLED", True)
    monkeypatch.setattr(paths, "DATA_ROOT", root)
    monkeypatch.setattr(generate_scenes, "SCENES_DIR", root / "scenes")
    monkeypatch.setattr(generate_scenes, "MANIFEST", root / "scenes" / "manifest.json")
    monkeypatch.setattr(learned, "POLICY_DIR", root / "assets" / "policies")
    monkeypatch.setattr(learned, "PREVIOUS_DIR", root / "assets" / "policies" / "previous")
    return root


def test_generate_episodes_and_assets_refuse_the_installed_data(data):
    with pytest.raises(SystemExit, match="generate-episodes: " + REFUSED):
        generate_episodes.main(["--out", str(data / "scenes" / "episodes")])
    with pytest.raises(SystemExit, match="generate-assets: " + REFUSED):
        generate_assets.main(["--out", str(data / "assets" / "furniture"), "--textures", str(data / "t")])
    assert not data.exists(), "nothing was written"


@pytest.mark.parametrize("argv", [["--split", "test"], ["--make-manifest"]])
def test_generate_scenes_refuses_to_rewrite_the_installed_scenes(data, argv):
    with pytest.raises(SystemExit, match="generate-scenes: " + REFUSED):
        generate_scenes.main(argv)
    assert not data.exists()


def test_ship_policy_refuses_the_installed_data(data, tmp_path):
    run = tmp_path / "run"
    run.mkdir()
    shutil.copyfile(paths.POLICIES_DIR / "sam.pt", run / "policy.pt")
    (run / "config.json").write_text(json.dumps(json.loads((paths.POLICIES_DIR / "sam.json").read_text())["config"]))
    with pytest.raises(SystemExit, match="ship-policy: " + REFUSED):
        ship_policy.main([str(run)])
    assert not data.exists()


def test_an_output_folder_of_ones_own_is_allowed_when_installed(data, tmp_path):
    paths.check_writable(tmp_path / "episodes", "generate-episodes")  # no error


def test_a_checkout_may_rewrite_its_shipped_data():
    assert not paths.INSTALLED
    paths.check_writable(paths.EPISODES_DIR, "generate-episodes")  # no error
