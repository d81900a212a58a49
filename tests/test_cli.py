"""The `mjmultion` console command: its subcommands, each one's --help with its defaults, a clear
error for an unknown one, and the tools/ front ends reaching the same code (cheap: nothing runs)."""

from __future__ import annotations

import argparse
import importlib
import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest

from mjmultion import cli

REPO = Path(__file__).resolve().parents[1]
SCRIPT = Path(sys.executable).with_name("mjmultion")  # what `pip install -e .` puts beside the venv's python


def test_the_console_script_lists_every_subcommand_without_loading_one():
    assert SCRIPT.is_file(), f"no console script {SCRIPT}: install the package (pip install -e ., as tools/setup.sh)"
    p = subprocess.run([str(SCRIPT), "--help"], capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    assert p.stdout.startswith("usage: mjmultion SUBCOMMAND")
    for name, command in cli.COMMANDS.items():
        assert f"  {name}" in p.stdout and command.summary in p.stdout
    for job in ("demo", "rollout", "evaluate", "train", "report", "bench", "generate-scenes", "generate-episodes",
                "generate-assets", "ship-policy", "merge-evals", "plot-training", "compare", "breakdown"):
        assert job in cli.COMMANDS
    # the listing imports no subcommand (nor torch): they load when one runs
    code = ("import sys; from mjmultion import cli; cli.main(['--help']); "
            "print(sorted(m for m in sys.modules if m.startswith('mjmultion.commands') or m == 'torch'))")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60, cwd=REPO)
    assert p.returncode == 0 and p.stdout.strip().splitlines()[-1] == "[]", p.stdout + p.stderr


def _help(name: str, capsys, monkeypatch) -> tuple[str, argparse.ArgumentParser]:
    """`mjmultion NAME --help`'s text and the parser that printed it."""
    parsers = []
    real = argparse.ArgumentParser.print_help

    def spy(self, file=None):
        parsers.append(self)
        real(self, file)

    monkeypatch.setattr(argparse.ArgumentParser, "print_help", spy)
    with pytest.raises(SystemExit) as done:
        cli.main([name, "--help"])
    assert done.value.code == 0
    return capsys.readouterr().out, parsers[-1]


@pytest.mark.parametrize("name", list(cli.COMMANDS))
def test_each_subcommand_shows_its_help_with_every_default(name, capsys, monkeypatch):
    text, parser = _help(name, capsys, monkeypatch)
    assert parser.prog == f"mjmultion {name}" and text.startswith(f"usage: mjmultion {name}")
    module = importlib.import_module(f"mjmultion.commands.{cli.COMMANDS[name].module}")
    assert module.__doc__.strip().splitlines()[0] in text  # the module docstring is the description
    flat = " ".join(text.split())
    defaults = [a for a in parser._actions if a.default not in (None, False, argparse.SUPPRESS, "", [])
                and "default" not in (a.help or "")]
    for action in defaults:
        assert " ".join(f"(default: {action.default})".split()) in flat, f"{name}: {action.dest}'s default not shown"
    if name in ("evaluate", "rollout", "demo", "train", "bench", "generate-scenes"):
        assert "default" in flat, f"{name} has options with defaults: its help shows none"


def test_an_unknown_subcommand_is_a_clear_error_listing_them(capsys):
    assert cli.main(["evalute"]) == 2
    err = capsys.readouterr().err
    assert "unknown subcommand 'evalute' (did you mean evaluate?)" in err
    assert all(name in err for name in cli.COMMANDS)
    assert cli.main([]) == 2 and "usage: mjmultion SUBCOMMAND" in capsys.readouterr().err
    p = subprocess.run([str(SCRIPT), "no-such-job"], capture_output=True, text=True, timeout=60)
    assert p.returncode == 2 and "unknown subcommand 'no-such-job'" in p.stderr and "generate-scenes" in p.stderr


@pytest.mark.parametrize("name", list(cli.COMMANDS))
def test_the_tool_and_the_subcommand_reach_the_same_main(name, monkeypatch):
    command = cli.COMMANDS[name]
    spec = importlib.util.spec_from_file_location(f"tool_{command.tool}", REPO / "tools" / f"{command.tool}.py")
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    module = importlib.import_module(f"mjmultion.commands.{command.module}")
    assert tool.main is module.main
    calls = []
    monkeypatch.setattr(module, "main", lambda argv: calls.append(argv) or 7)
    assert cli.main([name, "--out", "x", "-k"]) == 7 and calls == [["--out", "x", "-k"]]
    assert cli.main([name.replace("-", "_")]) == 7 and calls[-1] == []  # tools/ spells it with underscores


def test_tools_holds_only_front_ends_of_the_subcommands():
    tools = {p.stem for p in (REPO / "tools").glob("*.py")}
    assert tools == {c.tool for c in cli.COMMANDS.values()}, "a tools/*.py that is no subcommand's front end"
    p = subprocess.run([sys.executable, str(REPO / "tools" / "ablations.py"), "--help"], capture_output=True,
                       text=True, timeout=60, cwd=REPO / "tests")  # as a script, from another directory
    assert p.returncode == 0 and p.stdout.startswith("usage: mjmultion compare"), p.stderr
