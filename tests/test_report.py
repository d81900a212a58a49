"""The evaluation report: report.html written by evaluate(), every link and picture there, and a real browser's view."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
from html.parser import HTMLParser
from pathlib import Path

import av
import cv2
import numpy as np
import pytest

from mjmultion.evaluation.evaluate import evaluate
from mjmultion.evaluation.report import GALLERY_DIR, REPORT_NAME, gallery_picks, write_report
from mjmultion.evaluation.store import read_rows
from mjmultion.scene.scene import list_scenes

BROWSERS = ("chromium-headless-shell", "chromium", "chromium-browser", "google-chrome")


@pytest.fixture(scope="module")
def report_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("report")
    evaluate(out, ["random"], ks=[2], scenes=["Alderbrook"], episodes_per_scene=3, max_steps=15,
             pair="random:random", size=(80, 60), progress=False)  # small frames: the gallery replays them
    return out


class _Links(HTMLParser):
    """Every local file the page refers to: img src, video src / poster, a href (anchors and URLs left out)."""

    def __init__(self):
        super().__init__()
        self.targets: list[tuple[str, str]] = []
        self.tags: dict[str, int] = {}

    def handle_starttag(self, tag, attrs):
        self.tags[tag] = self.tags.get(tag, 0) + 1
        for name, value in attrs:
            if (tag, name) in (("img", "src"), ("video", "src"), ("video", "poster"), ("a", "href"),
                               ("link", "href"), ("script", "src")):
                self.targets.append((tag, value))


def _parse(path: Path) -> _Links:
    p = _Links()
    p.feed(path.read_text(encoding="utf-8"))
    return p


def _check_targets(out: Path, links: _Links) -> None:
    for tag, target in links.targets:
        assert "://" not in target and not target.startswith("//"), f"{tag} refers outside the page: {target}"
        if target.startswith("#"):
            continue
        path = out / target
        assert path.is_file(), f"{tag} target missing: {target}"
        if path.suffix == ".png":
            assert cv2.imread(str(path)) is not None, f"{target} does not decode"
        elif path.suffix == ".mp4":
            with av.open(str(path)) as c:
                assert c.streams.video[0].codec_context.name == "h264"
                assert next(c.decode(video=0)).width > 0
        elif path.suffix == ".json":
            json.loads(path.read_text())


def test_evaluate_writes_a_report_with_tables_plots_and_gallery(report_dir):
    out = report_dir
    page = out / REPORT_NAME
    assert page.is_file()
    html = page.read_text(encoding="utf-8")
    links = _parse(page)
    _check_targets(out, links)
    for text in ("Table II", "Table III", "success if the episodes had been cut", "G-SPL per scene",
                 "timesteps, random vs random@random", "best:", "median:", "failed:"):
        assert text in html, text
    assert links.tags.get("svg", 0) == 3  # success curve and G-SPL bars (k = 2), paired timesteps
    assert links.tags.get("table", 0) >= 4 and links.tags.get("script", 0) == 0
    # each gallery episode was replayed into DIR/gallery and is the evaluated episode
    rows = read_rows(out)
    picks = gallery_picks(rows)
    assert set(picks) == {"random"}  # paired runs are not replayed
    shown = [img for tag, img in links.targets if tag == "img"]
    assert len(shown) == len(picks["random"]) >= 2
    assert "does not match" not in html and "replay failed" not in html
    # every card says how long its episode was stuck; 15 steps are never over STUCK_LONG: no "most stuck" card
    assert len(re.findall(r"G-SPL \d+%, stuck \d+ steps</p>", html)) == len(picks["random"])
    assert "most stuck:" not in html and "its most stuck one" in html
    for _, row in picks["random"]:
        doc = json.loads((out / GALLERY_DIR / f"random_Alderbrook_k2_ep{row['episode']}" / "metrics.json").read_text())
        assert doc["result"]["timesteps"] == int(row["timesteps"])
        assert doc["result"]["found_steps"] == json.loads(row["found_steps"])


def test_report_reuses_the_gallery_and_links_videos(report_dir, tmp_path):
    out = tmp_path / "copy"
    shutil.copytree(report_dir, out)
    pictures = sorted((out / GALLERY_DIR).glob("*/trajectory.png"))
    stamps = [p.stat().st_mtime_ns for p in pictures]
    write_report(out, quiet=True)
    assert [p.stat().st_mtime_ns for p in pictures] == stamps  # nothing replayed
    write_report(out, videos=True, quiet=True)
    links = _parse(out / REPORT_NAME)
    videos = [t for tag, t in links.targets if tag == "video" and t.endswith(".mp4")]
    assert len(videos) == len(pictures) >= 2
    _check_targets(out, links)


def _browser() -> str | None:
    return next((b for b in BROWSERS if shutil.which(b)), None)


CHECK = """<script>
window.addEventListener('load', () => {
  const imgs = Array.from(document.images);
  const broken = imgs.filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.getAttribute('src'));
  document.body.setAttribute('data-images', imgs.length);
  document.body.setAttribute('data-broken', broken.join(' ') || 'none');
  document.body.setAttribute('data-svgs', document.querySelectorAll('svg').length);
});
</script></body>"""


@pytest.mark.skipif(_browser() is None, reason="no headless Chromium here (bash tools/test.sh installs "
                                               "chromium-headless-shell when run as root)")
def test_report_renders_in_headless_chromium(report_dir, tmp_path):
    out = tmp_path / "copy"
    shutil.copytree(report_dir, out)
    # the same page plus a script that counts the images the browser could not show
    probe = out / "probe.html"
    probe.write_text((out / REPORT_NAME).read_text(encoding="utf-8").replace("</body>", CHECK), encoding="utf-8")
    cmd = [_browser(), "--headless", "--no-sandbox", "--disable-gpu", "--allow-file-access-from-files",
           "--virtual-time-budget=10000"]
    dom = subprocess.run(cmd + ["--dump-dom", probe.as_uri()], capture_output=True, text=True, timeout=120)
    assert dom.returncode == 0, dom.stderr[-2000:]
    n_images = len([t for tag, t in _parse(out / REPORT_NAME).targets if tag == "img"])
    assert f'data-images="{n_images}"' in dom.stdout and n_images >= 2
    assert 'data-broken="none"' in dom.stdout, dom.stdout[-3000:]
    assert 'data-svgs="3"' in dom.stdout
    shot = tmp_path / "shot.png"
    p = subprocess.run(cmd + ["--hide-scrollbars", "--window-size=1280,2400", f"--screenshot={shot}",
                              (out / REPORT_NAME).as_uri()], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0 and shot.is_file(), p.stderr[-2000:]
    img = cv2.imread(str(shot))
    assert img is not None and img.shape[:2] == (2400, 1280)
    assert np.std(img) > 20  # text, charts and pictures, not a blank page


@pytest.mark.parametrize("tool", ["rollout", "evaluate"])
def test_tools_help_lists_what_exists(tool, run_command):
    from mjmultion.agents import AGENTS

    p = run_command(tool, "--help")
    assert p.returncode == 0, p.stderr
    text = " ".join(p.stdout.split())
    assert f"agents: {', '.join(AGENTS)}" in text
    for scene in list_scenes("test") + list_scenes("train"):
        assert scene in text
    assert "test: k = 2 (600 steps), 3 (1000 steps), 4 (800 steps)" in text
    assert "(default: test)" in text and "(default: 160x120)" in text
