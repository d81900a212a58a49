"""Checkpoints of the supervised trainings (the segmenter's, the map prior's), shared by both.

A run directory holds ``checkpoint.pt`` (written atomically: a temporary file, then a rename) and
the one before it, ``checkpoint.prev.pt``: `load_checkpoint` resumes from the newest that loads,
says which when the newest was damaged, and refuses one made with another recipe.
"""

from __future__ import annotations

import os
from pathlib import Path

CHECKPOINT, PREVIOUS = "checkpoint.pt", "checkpoint.prev.pt"


def has_checkpoint(out: Path) -> bool:
    return (Path(out) / CHECKPOINT).exists() or (Path(out) / PREVIOUS).exists()


def save_checkpoint(out: Path, recipe: dict, net, opt, sched, gen, state: dict) -> None:
    """The networks, optimiser, schedule, generator and the run's state; the last one kept as previous."""
    import torch

    out = Path(out)
    newest, previous, tmp = out / CHECKPOINT, out / PREVIOUS, out / (CHECKPOINT + ".tmp")
    torch.save({"net": net.state_dict(), "opt": opt.state_dict(), "sched": sched.state_dict(),
                "gen": gen.get_state(), "state": state, "recipe": recipe}, tmp)
    if newest.exists():
        os.replace(newest, previous)
    os.replace(tmp, newest)


def load_checkpoint(out: Path, recipe: dict, net, opt, sched, gen) -> dict:
    """Restore the newest checkpoint that loads into net, opt, sched and gen; its run state.

    RuntimeError: one made with another recipe, or none that can be read."""
    import torch

    out, problems = Path(out), []
    for path in (out / CHECKPOINT, out / PREVIOUS):
        if not path.exists():
            continue
        try:
            ck = torch.load(path, map_location="cpu", weights_only=True)
            if ck["recipe"] != recipe:
                raise ValueError(f"it was trained with another recipe ({ck['recipe']}); resume with the "
                                 "same options")
            net.load_state_dict(ck["net"])
            opt.load_state_dict(ck["opt"])
            sched.load_state_dict(ck["sched"])
            gen.set_state(ck["gen"])
        except ValueError as err:
            raise RuntimeError(f"cannot resume from {path}: {err}") from None
        except Exception as err:  # noqa: BLE001 - a damaged file: try the previous one
            problems.append(f"{path.name}: {type(err).__name__}: {err}")
            continue
        if problems:
            print(f"resuming from {path.name} ({'; '.join(problems)})")
        return ck["state"]
    raise RuntimeError(f"no checkpoint in {out} can be read ({'; '.join(problems)})")


def locked_run(out: Path, run):
    """``run()`` while holding the run directory's lock (`mjmultion.locking`): one training per directory."""
    from mjmultion.locking import release_lock, take_lock

    def busy(holder):
        return RuntimeError(f"{out} is in use by another training ({holder}); stop it or give another --out")

    def unwritable(err):
        return RuntimeError(f"cannot write into {out}: {err}")

    fd = take_lock(Path(out), busy, unwritable)
    try:
        return run()
    finally:
        release_lock(fd)
