"""docs/tutorial.md and the README's example session: every command runs as shown.

The tutorial's fenced blocks are taken in order: a ``toml`` block whose first line is
``# NAME`` is written to NAME; in a ``console`` block each ``$ `` line is a command and
the lines after it are its output, of which every line shown must appear (``...``
stands for lines left out); an ``sh`` block is commands only.  The commands run one by
one with bash in one temporary folder that holds a copy of ``specs/``, with the
virtual environment's ``ltlkit`` first on the PATH; each must exit with 0 (a command
that should fail shows its status with ``; echo "exit $?"``).  The README's session
runs the same way from the repository's root.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TUTORIAL = ROOT / "docs" / "tutorial.md"
FENCE = re.compile(r"^```(\w+)\n(.*?)^```$", re.M | re.S)


@dataclass
class Step:
    kind: str  # "file" or "command"
    text: str  # the file's content, or the command
    name: str = ""  # the file's name
    shown: tuple[str, ...] = ()  # output lines shown after the command


def steps(markdown: str) -> list[Step]:
    out: list[Step] = []
    for lang, body in FENCE.findall(markdown):
        if lang == "toml":
            first = body.splitlines()[0]
            if first.startswith("# "):
                out.append(Step("file", body, name=first[2:].strip()))
        elif lang in ("console", "sh"):
            for line in body.splitlines():
                if lang == "sh" or line.startswith("$ "):
                    command = line[2:] if line.startswith("$ ") else line
                    if command.strip():
                        out.append(Step("command", command))
                elif out and line.strip():
                    out[-1].shown += (line,)
    return out


def _environment() -> dict[str, str]:
    env = dict(os.environ)
    env["PATH"] = str(Path(sys.executable).parent) + os.pathsep + env.get("PATH", "")
    env["COLUMNS"] = "100"
    return env


def run_steps(found: list[Step], cwd: Path) -> None:
    env = _environment()
    for step in found:
        if step.kind == "file":
            (cwd / step.name).write_text(step.text, encoding="utf-8")
            continue
        done = subprocess.run(
            ["bash", "-c", step.text],
            cwd=cwd,
            env=env,
            capture_output=True,
            text=True,
            timeout=120,
        )
        output = done.stdout + done.stderr
        assert done.returncode == 0, f"$ {step.text}\nexit {done.returncode}\n{output}"
        got = {line.rstrip() for line in output.splitlines()}
        for line in step.shown:
            if line.strip() == "...":
                continue
            assert line.rstrip() in got, f"$ {step.text}\nmissing: {line!r}\n{output}"


def test_tutorial_has_the_steps_it_promises() -> None:
    found = steps(TUTORIAL.read_text(encoding="utf-8"))
    commands = " ".join(s.text for s in found if s.kind == "command")
    for verb in ("translate", "draw", "check", "allocate", "simulate", "plan", "compare"):
        assert f"ltlkit {verb} " in commands
    assert "--frames" in commands and "--repair" in commands
    assert [s.name for s in found if s.kind == "file"] == ["two_robots.toml"] * 2


def test_tutorial_commands_run_as_shown(tmp_path: Path) -> None:
    shutil.copytree(ROOT / "specs", tmp_path / "specs")
    run_steps(steps(TUTORIAL.read_text(encoding="utf-8")), tmp_path)


def test_readme_session_runs_as_shown() -> None:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text.split("## Example session", 1)[1].split("\n## ", 1)[0]
    found = steps(section)
    assert len([s for s in found if s.kind == "command"]) >= 4
    run_steps(found, ROOT)
