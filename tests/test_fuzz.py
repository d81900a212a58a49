"""`mjmultion fuzz`: agents on fresh procedural apartments, each stuck episode listed with its replay."""

from __future__ import annotations

import json
import shlex

from mjmultion.evaluation.store import read_rows


def test_fuzz_lists_each_stuck_episode_with_the_command_that_replays_it(tmp_path, run_command):
    out = tmp_path / "fuzz"
    # the random agent turns on the spot often enough to stay within 0.5 m for 10 of 40 steps
    ran = run_command("fuzz", "--out", out, "--agents", "random", "--seeds", "7000000-7000000", "--k", "2",
                      "--episodes-per-scene", "2", "--workers", "1", "--max-steps", "40", "--stuck-limit", "10",
                      "--size", "80x60", "--no-progress", "--no-gallery")
    rows = read_rows(out)
    assert len(rows) == 2 and {r["scene"] for r in rows} == {"procedural:7000000"}
    listed = [line for line in (out / "stuck.md").read_text().splitlines() if line.startswith("| random |")]
    stuck = [r for r in rows if json.loads(r["extra"])["stuck_steps"] > 10]
    assert listed and len(listed) == len(stuck) and ran.returncode == 1
    assert "stuck.md" in ran.stdout
    assert (out / "report.html").is_file() and not (out / "gallery").exists()  # --no-gallery: no replays
    command = listed[0].split("`")[1]  # the listed command replays that episode exactly
    assert shlex.split(command)[:2] == ["mjmultion", "rollout"]
    replay = run_command("rollout", *shlex.split(command)[2:], "--no-video", "--out", tmp_path / "replay")
    assert replay.returncode == 0
    doc = json.loads((tmp_path / "replay" / "metrics.json").read_text())
    row = next(r for r in rows if f"--scene {r['scene']} " in command and f"--episode {r['episode']} " in command)
    assert doc["result"]["extra"]["stuck_steps"] == json.loads(row["extra"])["stuck_steps"]
    assert doc["result"]["timesteps"] == int(row["timesteps"])


def test_fuzz_refuses_bad_seeds_and_limits(tmp_path, run_command):
    ran = run_command("fuzz", "--out", tmp_path / "f", "--seeds", "12-x")
    assert ran.returncode == 2 and "--seeds must be FIRST-LAST" in ran.stderr
    ran = run_command("fuzz", "--out", tmp_path / "f", "--stuck-limit", "-1")
    assert ran.returncode == 2 and "--stuck-limit must be >= 0" in ran.stderr
    assert not (tmp_path / "f").exists()
