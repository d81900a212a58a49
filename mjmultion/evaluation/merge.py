"""Copy agents' rows from evaluation directories into another, which then holds them all.

A table of several evaluations' agents (a shipped set whose members were judged one at a time)
is made by copying their rows rather than running their episodes again. What the copy refuses, all
of it checked before anything is written:

- a directory that is not an evaluation (no config.json), or one whose settings (split, seed, step
  limits, frame size) differ from the others' or from the output's;
- rows of another semantics (ground truth or predicted) than the others' or the output's, or of
  predicted semantics from another segmenter file (its sha256);
- an agent with no rows in the directory named for it;
- a learned agent whose policy file (sha256, as config.json records it) is not the one the output's
  rows of that name, or another source's, ran; the same for an agent class of one's own (its file's sha256);
- a paired agent ``B@A`` without ``A``'s rows (its sequences were A's found orders) from the same
  policy in the output, copied beside it or already there;
- a row for an episode the output already holds with other values (an identical one is kept once);
- an apartment (a scene without episode files) whose files differ from those the output ran.

Rows that recorded an error are not copied (a rerun of the evaluation would run them again).
"""

from __future__ import annotations

import json
import shutil
from collections.abc import Sequence
from pathlib import Path

from mjmultion.evaluation.outputs import write_outputs
from mjmultion.evaluation.store import (
    CLASSES_KEY,
    CONFIG_NAME,
    POLICIES_KEY,
    SCENES_KEY,
    SEGMENTER_KEY,
    EvaluationError,
    ResultStore,
    Settings,
    row_key,
    row_semantics,
)


def _settings(directory: Path) -> tuple[Settings, dict]:
    path = Path(directory) / CONFIG_NAME
    if not path.is_file():
        raise EvaluationError(f"{directory} is not an evaluation directory: it has no {CONFIG_NAME}")
    config = json.loads(path.read_text())
    return Settings.from_config(config), config


def _segmenter_sha(config: dict) -> str | None:
    record = config.get(SEGMENTER_KEY)
    return record.get("sha256") if isinstance(record, dict) else None


def merge(out: Path, sources: Sequence[tuple[Path, Sequence[str]]], write_tables: bool = True,
          gallery: bool = True, quiet: bool = True) -> dict:
    """Copy the rows of ``agents`` from each ``(directory, agents)`` into ``out`` (created if need be),
    then rewrite its summary.json, tables.md and report.html (``gallery``: with its replayed episodes);
    returns {agent: rows added}, and under "kept" the rows the output held already and under
    "errors" the error rows not copied."""
    if not sources:
        raise EvaluationError("nothing to copy: name at least one DIR:AGENT")
    settings, first = _settings(sources[0][0])
    segmenter = first.get(SEGMENTER_KEY)
    rows, policies, classes, scenes, skipped = {}, {}, {}, {}, 0
    for directory, agents in sources:
        have, config = _settings(directory)
        if have.semantics != settings.semantics:
            raise EvaluationError(f"{directory} holds rows of {have.semantics} semantics, {sources[0][0]} of "
                                  f"{settings.semantics}: rows of the two are never one table's")
        if _segmenter_sha(config) != _segmenter_sha(first):
            raise EvaluationError(f"{directory} ran the segmenter with sha256 {_segmenter_sha(config)}, "
                                  f"{sources[0][0]} the one with sha256 {_segmenter_sha(first)}: their rows are "
                                  "not the same segmenter's")
        if have != settings:
            raise EvaluationError(f"{directory} holds an evaluation with other settings ({have}) than "
                                  f"{sources[0][0]} ({settings}): their rows are not one table's")
        source = ResultStore(Path(directory), have)  # its lock: not while an evaluation writes into it
        try:
            source_rows = list(source.rows)
        finally:
            source.close()
        names = sorted({r["agent"] for r in source_rows})
        recorded, own = config.get(POLICIES_KEY, {}), config.get(CLASSES_KEY, {})
        for agent in agents:
            if agent not in names:
                raise EvaluationError(f"{directory} has no rows of agent {agent!r}; "
                                      f"it has {', '.join(names) or 'none'}")
            for name in filter(None, agent.partition("@")[::2]):  # B@A: B's policy and A's
                if name in recorded:
                    _agree(policies, name, recorded[name], directory, "sha256", "policy")
                if name in own:
                    _agree(classes, name, own[name], directory, "sha256", "agent class")
            for row in source_rows:
                if row["agent"] != agent:
                    continue
                if row_semantics(row)[0] != settings.semantics:
                    raise EvaluationError(f"{directory} holds a row of {row_semantics(row)[0]} semantics for "
                                          f"{row_key(row)} in an evaluation of {settings.semantics} semantics; it "
                                          "is not copied")
                if row["error"]:
                    skipped += 1
                    continue
                key = row_key(row)
                if key in rows and rows[key][0] != row:
                    raise EvaluationError(f"{directory} and {rows[key][1]} hold different rows for {key}")
                rows[key] = (row, directory)
        for name, record in config.get(SCENES_KEY, {}).items():
            _agree(scenes, name, record, directory, "fingerprint", "scene")
    created = not Path(out).exists()
    store = ResultStore(Path(out), settings)  # refuses an output of other settings (semantics included)
    try:
        if store.config_path.exists() and _segmenter_sha(json.loads(store.config_path.read_text())) != \
                _segmenter_sha(first):
            have = _segmenter_sha(json.loads(store.config_path.read_text()))
            raise EvaluationError(f"{out} holds rows of the segmenter with sha256 {have}, {sources[0][0]} of the "
                                  f"one with sha256 {_segmenter_sha(first)}: their rows are not the same "
                                  "segmenter's")
        store.check_scenes(scenes)
        store.check_policies(policies)
        store.check_classes(classes)
        present = {r["agent"] for r in store.rows} | {key[0] for key in rows}
        for agent in {key[0] for key in rows}:
            leader = agent.partition("@")[2]
            if leader and leader not in present:
                raise EvaluationError(f"{agent}'s sequences are {leader}'s found orders: copy {leader}'s rows "
                                      f"beside it (or into {out} first)")
        for key, (row, directory) in rows.items():
            old = store.get(key)
            if old is not None and old != row:
                raise EvaluationError(f"{out} already holds another row for {key} than {directory}'s")
        store.open(scenes, policies, classes, segmenter)
        added, kept = {}, 0
        for key, (row, _) in rows.items():
            if store.get(key) is None:
                store.append(row)
                added[key[0]] = added.get(key[0], 0) + 1
            else:
                kept += 1
    except BaseException as err:
        store.close()
        if created and isinstance(err, EvaluationError):  # refused before a row was written: no directory left
            shutil.rmtree(out)
        raise
    try:
        write_outputs(Path(out), store.rows, settings, write_tables, quiet=quiet, gallery=gallery)
    finally:
        store.close()
    return {**added, "kept": kept, "errors": skipped}


def _agree(records: dict, name: str, record: dict, directory: Path, field: str, what: str) -> None:
    """Add a policy's (or scene's) record, refusing one whose sha256 (fingerprint) differs from another source's."""
    old = records.get(name)
    if old is not None and old.get(field) != record.get(field):
        raise EvaluationError(f"{directory} ran {what} {name} with {field} {record.get(field)}, another source "
                              f"with {old.get(field)}: their rows are not the same {what}'s")
    records[name] = dict(record)
