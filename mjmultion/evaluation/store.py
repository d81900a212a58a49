"""The output directory of an evaluation: its settings (config.json) and its rows (episodes.csv).

One row per finished episode, appended at once (flush + fsync); `ResultStore` refuses a
directory that holds a different evaluation (other settings, a foreign CSV) or other files (a
rollout's, anything without an evaluation's config.json) rather than mix them. config.json also
records the scenes without episode files (apartments on disk, procedural ones) with a fingerprint
of their files (`check_scenes`): a changed apartment is refused, not mixed in; and so are a learned
agent's policy file (`check_policies`), the file of an agent class of one's own (`check_classes`)
and the segmenter file behind predicted semantics (`check_segmenter`), by their sha256.

Semantics: a directory holds one (``Settings.semantics``: "gt", the renderer's labels, or
"predicted", a segmenter's); a config.json written before the option existed reads as "gt", and so
does a row whose ``extra`` does not name its semantics (`row_semantics`). Every row records its
semantics (and, predicted, the segmenter's sha256) in ``extra``.

One evaluation at a time: the store holds an OS lock on ``DIR/.lock`` (``flock``, released by
the kernel however the holder dies) from opening to `close`; a second run into the same
directory is refused with the holder's pid, host, start time and command.

Reading the CSV keeps every valid row once (the first of duplicates) and counts the lines it
cannot read (`damaged`): those episodes, and the rows that recorded an error, are run again by a
rerun (`retry` rewrites the CSV without them, atomically), so a damaged or errored episode is
never kept for good.
"""

from __future__ import annotations

import csv
import dataclasses
import json
import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

from mjmultion.locking import LOCK_NAME, release_lock, take_lock
from mjmultion.task.metrics import EpisodeResult

FORMAT_VERSION = 1
CSV_NAME, CONFIG_NAME, SUMMARY_NAME, TABLES_NAME = "episodes.csv", "config.json", "summary.json", "tables.md"
COLUMNS = ("agent", "k", "scene", "episode", "episode_id", "agent_seed", "success", "found", "sub_success",
           "timesteps", "path_length", "g", "g_spl", "spl", "found_order", "found_steps", "sequence", "targets",
           "d_ordered", "error", "extra")
KEY_COLUMNS = ("agent", "k", "scene", "episode")
SCENES_KEY = "scenes"  # config.json: scenes without episode files -> {name, fingerprint, episodes}
POLICIES_KEY = "policies"  # config.json: learned agents -> {path, sha256} of the policy file their rows ran
CLASSES_KEY = "classes"  # config.json: agents of one's own -> {kind, class, path, sha256} of the file their rows ran
SEGMENTER_KEY = "segmenter"  # config.json: {path, sha256} of the segmenter file behind predicted semantics
OLD_DEFAULTS = {"semantics": "gt"}  # settings a config.json written before them lacks, as they read
SEMANTICS_WORDS = {"gt": "the renderer's ground-truth labels", "predicted": "a segmenter's labels"}


class EvaluationError(ValueError):
    """Bad evaluation input (agents, scenes, k, pair) or an output directory of another evaluation."""


@dataclass(frozen=True)
class Settings:
    """What defines an evaluation (stored in config.json; a directory holds one evaluation)."""

    split: str = "test"
    seed: int = 0
    max_steps: int | None = None  # None: the paper's limits (600 / 1000 / 800 for k = 2 / 3 / 4)
    width: int = 160
    height: int = 120
    semantics: str = "gt"  # the labels every episode maps: "gt" (the renderer's) or "predicted" (a segmenter's)
    # The segmenter file of "predicted" (absolute path) and its sha256: config.json records them under
    # SEGMENTER_KEY, not as settings (the same file elsewhere is the same evaluation).
    segmenter_path: str | None = field(default=None, compare=False)
    segmenter_sha: str | None = field(default=None, compare=False)

    def to_config(self) -> dict:
        d = dataclasses.asdict(self)
        del d["segmenter_path"], d["segmenter_sha"]
        return {"format_version": FORMAT_VERSION, **d}

    def env_kwargs(self) -> dict:
        kw = {"width": self.width, "height": self.height, "semantics": self.semantics}
        if self.max_steps is not None:
            kw["max_steps"] = self.max_steps
        if self.semantics != "gt":
            kw["segmenter"] = self.segmenter_path
        return kw

    def row_tags(self) -> dict:
        """What every row's ``extra`` records of the labels it mapped (`row_semantics` reads it)."""
        tags = {"semantics": self.semantics}
        if self.semantics != "gt":
            tags["segmenter"] = self.segmenter_sha
        return tags

    @classmethod
    def from_config(cls, config: Mapping) -> Settings:
        """The settings a config.json holds (those it predates read as `OLD_DEFAULTS`)."""
        names = set(cls.__dataclass_fields__) - {"segmenter_path", "segmenter_sha"}
        return cls(**{k: v for k, v in {**OLD_DEFAULTS, **config}.items() if k in names})


def config_semantics(config: Mapping) -> str:
    """An evaluation config's semantics ("gt" where it predates the option)."""
    return config.get("semantics", OLD_DEFAULTS["semantics"])


def row_semantics(row: Mapping) -> tuple[str, str | None]:
    """(semantics, segmenter sha256 or None) a row recorded in its ``extra`` (older rows: ("gt", None))."""
    try:
        extra = json.loads(row.get("extra") or "{}")
    except ValueError:
        extra = {}
    if not isinstance(extra, dict):
        extra = {}
    return extra.get("semantics", OLD_DEFAULTS["semantics"]), extra.get("segmenter")


# ---- rows ------------------------------------------------------------------------------------------------
def _num(x) -> str:
    return "" if x is None else repr(float(x))


def result_row(result: EpisodeResult, agent: str, episode: int, agent_seed: int) -> dict:
    """One CSV row (all strings) of an episode result; dict / list fields JSON-encoded."""
    return {
        "agent": agent, "k": str(result.k), "scene": result.scene, "episode": str(int(episode)),
        "episode_id": str(result.episode_id), "agent_seed": str(int(agent_seed)),
        "success": str(int(bool(result.success))),
        "found": str(sum(1 for s in result.found_steps.values() if s is not None)),
        "sub_success": _num(result.sub_success), "timesteps": str(int(result.timesteps)),
        "path_length": _num(result.path_length), "g": _num(result.g), "g_spl": _num(result.g_spl),
        "spl": _num(result.spl), "found_order": json.dumps(list(result.found_order)),
        "found_steps": json.dumps(result.found_steps), "sequence": "" if result.sequence is None else
        json.dumps(list(result.sequence)), "targets": json.dumps(list(result.targets)),
        "d_ordered": _num(result.d_ordered), "error": result.error, "extra": json.dumps(result.extra, sort_keys=True),
    }


def row_result(row: Mapping) -> EpisodeResult:
    """The EpisodeResult of a CSV row (agent = the row's agent name, e.g. 'random@frontier')."""

    def num(key):
        return None if row[key] == "" else float(row[key])

    return EpisodeResult(
        agent=row["agent"], k=int(row["k"]), scene=row["scene"], episode_id=row["episode_id"],
        targets=tuple(json.loads(row["targets"])), found_steps=json.loads(row["found_steps"]),
        timesteps=int(row["timesteps"]), path_length=num("path_length"), g=num("g"),
        success=row["success"] == "1", sub_success=num("sub_success"), g_spl=num("g_spl"), spl=num("spl"),
        found_order=tuple(json.loads(row["found_order"])),
        sequence=tuple(json.loads(row["sequence"])) if row["sequence"] else None, d_ordered=num("d_ordered"),
        error=row["error"], extra=json.loads(row["extra"]) if row["extra"] else {})


def row_key(row: Mapping) -> tuple:
    return row["agent"], int(row["k"]), row["scene"], int(row["episode"])


def pair_sequence(a_row: Mapping) -> tuple[str, ...]:
    """The order A found the classes in, then the classes A did not find in the episode's target order."""
    order = list(json.loads(a_row["found_order"]))
    return tuple(order + [c for c in json.loads(a_row["targets"]) if c not in order])


# ---- the output directory ---------------------------------------------------------------------------------
class ResultStore:
    """``episodes.csv`` + ``config.json`` of one evaluation; rows appended durably, one at a time.

    Creating a store takes the directory's lock (refused while another evaluation holds it);
    `close` releases it. ``damaged``: lines of the CSV that could not be read (or repeated a row).
    """

    def __init__(self, out: Path, settings: Settings):
        self.out, self.settings = Path(out), settings
        self.csv_path, self.config_path = self.out / CSV_NAME, self.out / CONFIG_NAME
        self.rows: list[dict] = []
        self.index: dict = {}
        self.damaged = 0
        self.damaged_keys: set = set()  # the keys that damaged lines still show (their first columns)
        self._file = None
        self._lock = None
        self._check_directory()
        self._take_lock()
        try:
            self._check()
        except BaseException:
            self.close()
            raise

    def _check_directory(self) -> None:
        if self.out.exists() and not self.out.is_dir():
            raise EvaluationError(f"output {self.out} exists and is not a directory")
        if self.out.is_dir() and not self.config_path.exists():
            others = sorted(p.name for p in self.out.iterdir() if p.name != LOCK_NAME)
            if others and others != [CSV_NAME]:  # a CSV alone: refused below, with its own message
                shown = ", ".join(others[:5]) + (f" and {len(others) - 5} more" if len(others) > 5 else "")
                raise EvaluationError(f"output directory {self.out} holds other files ({shown}) and no "
                                      f"evaluation ({CONFIG_NAME}): use a new or empty directory")

    def _take_lock(self) -> None:
        self._lock = take_lock(
            self.out, busy=lambda holder: EvaluationError(f"{self.out} is in use by another evaluation ({holder}); "
                                                          "wait for it to finish or use another output directory"),
            unwritable=lambda err: EvaluationError(f"cannot write into the output directory {self.out}: {err}"))

    def _check(self) -> None:
        want = self.settings.to_config()
        if self.config_path.exists():
            try:
                have = json.loads(self.config_path.read_text())
            except (OSError, json.JSONDecodeError, UnicodeDecodeError) as err:
                raise EvaluationError(f"{self.config_path} is unreadable ({err}); "
                                      "use another output directory") from err
            if not isinstance(have, dict):
                raise EvaluationError(f"{self.config_path} is not an evaluation config; use another output directory")
            have = {**OLD_DEFAULTS, **have}
            if have.get("semantics") != want["semantics"]:
                raise EvaluationError(f"{self.out} holds an evaluation with {have.get('semantics')} semantics "
                                      f"({SEMANTICS_WORDS.get(have.get('semantics'), '?')}); this run asks for "
                                      f"{want['semantics']}: rows of the two are never mixed, use another output "
                                      "directory")
            diff = [f"{k}: {have.get(k)!r} there, {v!r} here" for k, v in want.items() if have.get(k) != v]
            if diff:
                raise EvaluationError(f"{self.out} holds a different evaluation ({'; '.join(diff)}); "
                                      "use another output directory (or the same settings)")
        elif self.csv_path.exists() and self.csv_path.stat().st_size > 0:
            raise EvaluationError(f"{self.csv_path} exists but {self.config_path} does not: it is not this "
                                  "evaluation's; use another output directory")
        if self.csv_path.exists():
            self.rows = self._read()
            self.index = {row_key(r): r for r in self.rows}

    def _read(self) -> list[dict]:
        raw = self.csv_path.read_bytes()
        if raw and not raw.endswith(b"\n"):  # an interrupted write: drop the partial last line
            raw = raw[:raw.rfind(b"\n") + 1]
            with open(self.csv_path, "r+b") as f:
                f.truncate(len(raw))
        text = raw.decode("utf-8", errors="replace")
        if not text.strip():
            return []
        reader = csv.DictReader(text.splitlines())
        if tuple(reader.fieldnames or ()) != COLUMNS:
            raise EvaluationError(f"{self.csv_path} has columns {reader.fieldnames}, not this tool's "
                                  f"({', '.join(COLUMNS)}); use another output directory")
        rows, seen = [], set()
        for row in reader:
            key = _valid_key(row)
            if key is None or key in seen:
                self.damaged += 1  # its episode is run again
                try:
                    self.damaged_keys.add(row_key(row))
                except (ValueError, KeyError, TypeError):
                    pass
                continue
            seen.add(key)
            rows.append(dict(row))
        return rows

    def retry(self, keys) -> None:
        """Forget the rows of these keys and the damaged lines: rewrite the CSV (atomically) without them."""
        keys = set(keys)
        if not keys and not self.damaged:
            return
        self.rows = [r for r in self.rows if row_key(r) not in keys]
        self.index = {row_key(r): r for r in self.rows}
        tmp = self.csv_path.with_suffix(".csv.tmp")
        with open(tmp, "w", newline="", encoding="utf-8") as f:
            writer = csv.DictWriter(f, fieldnames=COLUMNS, lineterminator="\n")
            writer.writeheader()
            writer.writerows(self.rows)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, self.csv_path)
        self.damaged, self.damaged_keys = 0, set()

    def _recorded(self, key: str) -> dict:
        """config.json's records under `key` (SCENES_KEY, POLICIES_KEY)."""
        if not self.config_path.exists():
            return {}
        records = json.loads(self.config_path.read_text()).get(key, {})
        return records if isinstance(records, dict) else {}

    def _changed(self, key: str, field: str, records: Mapping[str, Mapping]):
        """The first (name, old record, new record) whose `field` differs from what this directory ran."""
        have = self._recorded(key)
        for name, rec in records.items():
            old = have.get(name)
            if isinstance(old, Mapping) and old.get(field) != rec.get(field):
                return name, old, rec
        return None

    def check_scenes(self, records: Mapping[str, Mapping]) -> None:
        """Refuse scenes (without episode files) whose files changed since this directory ran them."""
        changed = self._changed(SCENES_KEY, "fingerprint", records)
        if changed:
            ref, old, rec = changed
            raise EvaluationError(f"{self.out} ran scene {ref} from other files (fingerprint "
                                  f"{old.get('fingerprint')!r} there, {rec.get('fingerprint')!r} now): the "
                                  "apartment changed; use another output directory")

    def check_policies(self, records: Mapping[str, Mapping]) -> None:
        """Refuse a learned agent whose policy file is not the one this directory's rows ran."""
        changed = self._changed(POLICIES_KEY, "sha256", records)
        if changed:
            name, old, rec = changed
            raise EvaluationError(f"{self.out} ran agent {name} with policy {old.get('path')} (sha256 "
                                  f"{old.get('sha256')}); {rec.get('path')} is another policy (sha256 "
                                  f"{rec.get('sha256')}): use another output directory")

    def check_classes(self, records: Mapping[str, Mapping]) -> None:
        """Refuse an agent of one's own whose file is not the one this directory's rows ran (its sha256)."""
        changed = self._changed(CLASSES_KEY, "sha256", records)
        if changed:
            name, old, rec = changed
            raise EvaluationError(f"{self.out} ran agent {name} from {old.get('path')} (sha256 "
                                  f"{old.get('sha256')}); {rec.get('path')} now has sha256 {rec.get('sha256')}: the "
                                  "file changed, and rows of two versions would mix; use another output directory "
                                  "(or another name: NAME=FILE.py:CLASS)")

    def check_segmenter(self, record: Mapping | None) -> None:
        """Refuse a segmenter file that is not the one this directory's rows ran (its sha256)."""
        if record is None:
            return
        if not self.config_path.exists():
            old = None
        else:
            old = json.loads(self.config_path.read_text()).get(SEGMENTER_KEY)
        if isinstance(old, Mapping) and old.get("sha256") != record.get("sha256") and \
                old.get("path") == record.get("path"):
            raise EvaluationError(f"{self.out} ran predicted semantics with the segmenter {old.get('path')} (sha256 "
                                  f"{old.get('sha256')}), and that file changed since (sha256 {record.get('sha256')} "
                                  "now): rows of two segmenters would mix; use another output directory")
        if isinstance(old, Mapping) and old.get("sha256") != record.get("sha256"):
            raise EvaluationError(f"{self.out} ran predicted semantics with the segmenter {old.get('path')} (sha256 "
                                  f"{old.get('sha256')}); {record.get('path')} is another segmenter (sha256 "
                                  f"{record.get('sha256')}): rows of two segmenters would mix; use another output "
                                  "directory")
        for row in self.rows:
            sem, sha = row_semantics(row)
            if sem == "predicted" and sha is not None and sha != record.get("sha256"):
                raise EvaluationError(f"{self.csv_path} holds rows of the segmenter with sha256 {sha}, not "
                                      f"{record.get('path')} (sha256 {record.get('sha256')}); use another output "
                                      "directory")

    def open(self, scenes: Mapping[str, Mapping] | None = None, policies: Mapping[str, Mapping] | None = None,
             classes: Mapping[str, Mapping] | None = None, segmenter: Mapping | None = None) -> None:
        """Write config.json (with the records of the scenes without episode files, of the learned
        agents' policy files, of the files of agent classes of one's own and of the segmenter file)
        and open the CSV."""
        self.out.mkdir(parents=True, exist_ok=True)
        config = self.settings.to_config()
        if self.config_path.exists():
            config = {**json.loads(self.config_path.read_text()), **config}
        if segmenter is not None:
            config[SEGMENTER_KEY] = dict(segmenter)
        for key, new in ((SCENES_KEY, scenes), (POLICIES_KEY, policies), (CLASSES_KEY, classes)):
            records = {**self._recorded(key), **{k: dict(v) for k, v in (new or {}).items()}}
            if records:
                config[key] = dict(sorted(records.items()))
        tmp = self.config_path.with_suffix(".json.tmp")
        tmp.write_text(json.dumps(config, indent=2) + "\n")
        os.replace(tmp, self.config_path)
        new = not self.csv_path.exists() or self.csv_path.stat().st_size == 0
        self._file = open(self.csv_path, "a", newline="", encoding="utf-8")
        self._writer = csv.DictWriter(self._file, fieldnames=COLUMNS, lineterminator="\n")
        if new:
            self._writer.writeheader()
            self._sync()

    def _sync(self) -> None:
        self._file.flush()
        os.fsync(self._file.fileno())

    def keys(self) -> set:
        return set(self.index)

    def get(self, key) -> dict | None:
        return self.index.get(key)

    def append(self, row: dict) -> None:
        self._writer.writerow(row)
        self._sync()
        self.rows.append(dict(row))
        self.index[row_key(row)] = self.rows[-1]

    def close(self) -> None:
        """Close the CSV and release the directory's lock."""
        if self._file is not None:
            self._file.close()
            self._file = None
        release_lock(self._lock)
        self._lock = None


def _valid_key(row: Mapping) -> tuple | None:
    """The key of a CSV row that reads back completely (every column, numbers, JSON); None if damaged."""
    if None in row or any(v is None for v in row.values()):
        return None
    try:
        key = row_key(row)
        row_result(row)
    except (ValueError, KeyError, TypeError, AttributeError):  # json.JSONDecodeError is a ValueError
        return None
    if row["success"] not in ("0", "1"):
        return None
    return key


def read_rows(out: Path) -> list[dict]:
    """The rows of an evaluation directory's CSV (as strings)."""
    path = Path(out) / CSV_NAME
    with open(path, newline="", encoding="utf-8") as f:
        return [dict(r) for r in csv.DictReader(f)]


