"""An evaluation's outputs from its rows: summary.json, tables.md and report.html (`report.write_report`:
tables, plots, a gallery of replayed episodes)."""

from __future__ import annotations

import json
import os
from collections.abc import Mapping, Sequence
from pathlib import Path

from mjmultion.evaluation import tables
from mjmultion.evaluation.report import write_report
from mjmultion.evaluation.store import CONFIG_NAME, SUMMARY_NAME, TABLES_NAME, Settings, row_result


def write_outputs(out: Path, rows: Sequence[Mapping], settings: Settings, write_tables: bool = True,
                  quiet: bool = False, gallery: bool = True) -> dict:
    """summary.json, and with ``write_tables`` tables.md and report.html (with its gallery of replayed
    episodes or not), of an evaluation's rows."""
    results = [row_result(r) for r in rows]
    summary = tables.summary(results)
    _write_json(Path(out) / SUMMARY_NAME, summary)
    if write_tables:
        run_limits = {k: settings.max_steps or _paper_limit(k) for k in sorted({r.k for r in results})}
        (Path(out) / TABLES_NAME).write_text(tables.tables_markdown(results, run_limits, read_config(out, settings)))
        write_report(out, gallery=gallery, quiet=quiet)
    return summary


def read_config(out: Path, settings: Settings | None = None) -> dict:
    """An evaluation directory's config.json (its records too: the segmenter's), with ``settings`` over it."""
    path = Path(out) / CONFIG_NAME
    config = json.loads(path.read_text()) if path.is_file() else {}
    return {**config, **(settings.to_config() if settings is not None else {})}


def _paper_limit(k: int) -> int:
    from mjmultion.task.episodes import MAX_STEPS

    return MAX_STEPS.get(k, 1000)


def _write_json(path: Path, doc) -> None:
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(json.dumps(doc, indent=2, allow_nan=False, default=_json_default) + "\n")
    os.replace(tmp, path)


def _json_default(x):
    raise TypeError(f"not JSON serialisable: {x!r}")

