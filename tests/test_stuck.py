"""Stuck episodes (metrics.stuck_steps in each row's extra): counted in tables.md, shown in the report's gallery.

Real rows: a robot that only turns stays where it started, so its stuck stretch is its whole episode;
evaluated once just over STUCK_LONG steps and once at it. The earlier shipped evaluation's rows
(docs/research/eval_old_navigator) were written before stuck_steps was recorded: they count as not
measured, never as 0.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from mjmultion.evaluation.evaluate import evaluate
from mjmultion.evaluation.report import _card, gallery_picks, run_limits
from mjmultion.evaluation.store import read_rows, row_result
from mjmultion.evaluation.tables import DASH, semantics_line, table_stuck, tables_markdown
from mjmultion.task.metrics import STUCK_LONG

OLD_EVAL = Path(__file__).resolve().parents[1] / "docs" / "research" / "eval_old_navigator"


class SpinAgent:
    """Turns left at every step: never leaves the spot it started on."""

    name = "spin"
    privileged = False

    def __init__(self, seed=0):
        pass

    def reset(self, info, timestep, truth=None):
        pass

    def act(self, timestep):
        return 2  # turn left

    def finish(self, timestep):
        pass


def spin_factory(seed):
    return SpinAgent(seed)


def _evaluate(out, max_steps):
    evaluate(out, ["spin"], ks=[2], scenes=["Alderbrook"], episodes_per_scene=1, max_steps=max_steps,
             size=(80, 60), agent_factories={"spin": spin_factory}, progress=False, write_tables=False)
    return read_rows(out)


@pytest.fixture(scope="module")
def spun(tmp_path_factory):
    """Rows of the spinner just over STUCK_LONG steps, and at exactly STUCK_LONG."""
    over = _evaluate(tmp_path_factory.mktemp("over"), STUCK_LONG + 1)
    at = _evaluate(tmp_path_factory.mktemp("at"), STUCK_LONG)
    return over, at


@pytest.fixture(scope="module")
def old_rows():
    rows = read_rows(OLD_EVAL)
    assert rows and not any("stuck_steps" in json.loads(r["extra"] or "{}") for r in rows)
    return rows


def _stuck_table(results) -> dict[tuple[str, str], list[str]]:
    lines = table_stuck(results)
    cells = [[c.strip() for c in line.strip("|").split("|")] for line in lines[2:]]
    return {(c[0], c[1]): c[2:] for c in cells}


def _stuck_section(md: str) -> str:
    """From its heading to the next one."""
    start = md.index("## Stuck episodes\n")
    return md[start:md.index("\n## ", start) + 1]


def test_every_row_records_its_stuck_stretch(spun):
    over, at = spun
    assert [json.loads(r["extra"])["stuck_steps"] for r in over] == [STUCK_LONG + 1]
    assert [json.loads(r["extra"])["stuck_steps"] for r in at] == [STUCK_LONG]


def test_tables_count_stuck_episodes_of_those_that_recorded_it(spun, old_rows):
    over, at = spun
    old = [row_result(r) for r in old_rows]
    table = _stuck_table(old + [row_result(r) for r in over])
    assert table[("spin", "2-ON")] == ["1 / 1", str(STUCK_LONG + 1)]
    assert table[("random", "2-ON")] == [DASH, DASH]  # old rows: not measured, not 0
    assert table[("sam", "3-ON")] == [DASH, DASH]
    # one group with old rows and new ones: only the new ones count, in the count and its denominator
    mixed = [r for r in old if r.agent == "random" and r.k == 2]
    mixed += [row_result({**r, "agent": "random"}) for r in over + at]
    assert _stuck_table(mixed)[("random", "2-ON")] == ["1 / 2", str(STUCK_LONG + 1)]
    # at STUCK_LONG exactly: measured, not counted
    assert _stuck_table([row_result(r) for r in at])[("spin", "2-ON")] == ["0 / 1", str(STUCK_LONG)]


def test_tables_markdown_has_the_stuck_section_and_keeps_the_others(spun, old_rows):
    over, _ = spun
    old = [row_result(r) for r in old_rows]
    config = json.loads((OLD_EVAL / "config.json").read_text())
    limits = run_limits(config, {r.k for r in old})
    md_old = tables_markdown(old, limits, config)
    section = _stuck_section(md_old)
    # the shipped tables.md is the rest byte for byte (it was written by the same tables before this one
    # and before the semantics line, which an old config.json gives as ground truth)
    gt_line = semantics_line(config) + "\n\n"
    assert "ground truth" in gt_line and gt_line in md_old
    assert md_old.replace(section, "").replace(gt_line, "") == (OLD_EVAL / "tables.md").read_text().replace(section, "")
    assert "0.5 m" in section and f"over {STUCK_LONG} steps" in section
    assert f"| sam | 3-ON | {DASH} | {DASH} |" in section
    md = tables_markdown(old + [row_result(r) for r in over], limits, config)
    assert f"| spin | 2-ON | 1 / 1 | {STUCK_LONG + 1} |" in _stuck_section(md)


def test_gallery_shows_the_most_stuck_episode_only_over_the_threshold(spun, old_rows):
    over, at = spun
    picks = gallery_picks(over + at)  # two rows of one agent: 101 and 100 steps stuck
    labels = {label: row for label, row in picks["spin"]}
    assert any("most stuck" in label for label in labels)
    most = next(row for label, row in labels.items() if "most stuck" in label)
    assert json.loads(most["extra"])["stuck_steps"] == STUCK_LONG + 1
    # at the threshold, and where nothing recorded it: best / median / failed only, as before
    assert not any("most stuck" in label for label, _ in gallery_picks(at)["spin"])
    old_picks = gallery_picks(old_rows)
    assert set(old_picks) == {"random", "frontier", "oracle", "sam", "msemexp", "psm"}
    assert not any("most stuck" in label for chosen in old_picks.values() for label, _ in chosen)


def test_cards_say_how_long_the_episode_was_stuck(spun, old_rows, tmp_path):
    over, _ = spun
    card = _card(tmp_path, "most stuck", over[0], {}, None, "not replayed")
    assert f"G-SPL 0%, stuck {STUCK_LONG + 1} steps</p>" in card
    assert "stuck" not in _card(tmp_path, "best", old_rows[0], {}, None, "not replayed")  # not measured
