"""No traceback, nothing lost, messages name the culprit."""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from ltlkit.cli import build_parser, main

ROOT = Path(__file__).resolve().parent.parent
TASK = {
    "initial": "q0",
    "transitions": [["q0", "a", "q1"]],
    "local_event_sets": [["a"]],
}


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def _parsers(p: argparse.ArgumentParser, name: str = "ltlkit"):  # type: ignore[no-untyped-def]
    yield name, p
    for action in p._actions:
        if isinstance(action, argparse._SubParsersAction):
            for verb, child in action.choices.items():
                yield from _parsers(child, f"{name} {verb}")


def test_every_help_states_the_four_exit_statuses() -> None:
    names = []
    for name, p in _parsers(build_parser()):
        text = " ".join(p.format_help().split())
        names.append(name)
        for part in ("0 ok", "1 checked and does not hold", "2 bad input", "3 internal error"):
            assert part in text, (name, part)
        assert "--debug" in text, name
    assert "ltlkit translate" in names and "ltlkit patterns instantiate" in names


def test_version(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as info:
        main(["--version"])
    assert info.value.code == 0
    assert capsys.readouterr().out.startswith("ltlkit ")


def test_an_unexpected_exception_is_an_internal_error_exit_3(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    import ltlkit.cli.parse as verb

    def boom(args: argparse.Namespace) -> int:
        raise KeyError("surprise")

    real = verb.register

    def register(sub):  # type: ignore[no-untyped-def]
        real(sub)
        sub.choices["parse"].set_defaults(func=boom)

    monkeypatch.setattr(verb, "register", register)
    code, out, err = run(capsys, "parse", "a")
    assert code == 3 and out == ""
    assert "ltlkit parse: internal error: KeyError" in err and "please report it" in err
    assert "Traceback" not in err
    code, _, err = run(capsys, "parse", "a", "--debug")
    assert code == 3 and "Traceback (most recent call last)" in err and "boom" in err


def test_duplicate_events_on_the_command_line(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(capsys, "translate", "a", "--events", "a,a")
    assert code == 2 and out == ""
    assert "command line: --events names 'a' twice" in err


def test_a_byte_that_is_not_utf8_keeps_the_old_output(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "out.hoa"
    out.write_text("old\n", encoding="utf-8")
    code, _, err = run(capsys, "translate", '"x\udc80"', "-o", str(out))
    assert code == 2
    assert "command line:1:3: the formula holds a byte that is not UTF-8 text (0x80)" in err
    assert out.read_text(encoding="utf-8") == "old\n"
    code, _, _ = run(capsys, "translate", "a", "-o", str(out))
    assert code == 0 and out.read_text(encoding="utf-8").startswith("HOA: v1")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.hoa"]  # no temporary left


@pytest.mark.skipif(not Path("/dev/full").exists(), reason="needs /dev/full")
def test_a_failed_write_is_exit_2_never_success(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, err = run(capsys, "translate", "a", "-o", "/dev/full")
    assert code == 2 and out == ""
    assert "/dev/full: cannot write the output: No space left on device" in err


def test_stdout_full_is_exit_2() -> None:
    with open("/dev/full", "w") as full:
        proc = subprocess.run(
            [sys.executable, "-m", "ltlkit", "translate", "a"],
            stdout=full,
            stderr=subprocess.PIPE,
            text=True,
            cwd=ROOT,
        )
    assert proc.returncode == 2
    assert "cannot write the output" in proc.stderr and "Traceback" not in proc.stderr


def test_bad_input_with_stderr_closed_is_still_exit_2() -> None:
    r, w = os.pipe()
    os.close(r)  # the reader is gone: every write to stderr fails with EPIPE
    proc = subprocess.run(
        [sys.executable, "-m", "ltlkit", "translate", "a &"], stderr=w, cwd=ROOT
    )
    os.close(w)
    assert proc.returncode == 2


@pytest.mark.parametrize(
    ("text", "where"),
    [
        ("(a &\fb", "1:7"),
        ("(a &\vb", "1:5"),
        ("a\r& &", "1:5"),
        ("a \x85 b", "1:3"),
        ("a \u2028 b", "1:3"),
        ("a\n& &", "2:3"),
    ],
)
def test_line_and_column_agree_with_the_caret(
    text: str, where: str, capsys: pytest.CaptureFixture[str]
) -> None:
    code, _, err = run(capsys, "parse", text)
    assert code == 2
    assert f"command line:{where}:" in err
    line, column = map(int, where.split(":"))
    quoted, caret = err.rstrip("\n").split("\n")[-2:]
    assert caret.index("^") - 2 == column - 1  # two spaces of indentation
    assert len(quoted) - 2 == len(text.split("\n")[line - 1])


def test_formula_files_name_the_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    blank = tmp_path / "blank.ltl"
    blank.write_text("\n# nothing\n", encoding="utf-8")
    code, _, err = run(capsys, "translate", "-F", str(blank))
    assert code == 2 and f"{blank}: the file holds no formula" in err
    latin = tmp_path / "latin.ltl"
    latin.write_bytes(b"a\nF \xe9t\xe9\n")
    code, _, err = run(capsys, "translate", "-F", str(latin))
    assert code == 2 and f"{latin}:2:3: the formula file is not UTF-8 text (byte 0xe9)" in err


def test_long_flat_conjunction_and_deep_nesting(capsys: pytest.CaptureFixture[str]) -> None:
    from ltlkit.ltl.parser import MAX_DEPTH, parse

    assert len(parse(" & ".join(f"p{i}" for i in range(500))).args) == 500
    code, _, err = run(capsys, "parse", " U ".join(["a", "b"] * MAX_DEPTH))
    assert code == 2 and f"more than {MAX_DEPTH}" in err and "recursion" not in err
    code, _, err = run(capsys, "parse", "a U " * 300_000 + "b")  # 1.2 MB
    assert code == 2 and "characters long, more than 100,000" in err


@pytest.mark.parametrize(
    ("change", "key", "message"),
    [
        ({"marked": [[]]}, "marked[0]", "is not a state"),
        ({"name": 1}, "name", "name must be a non-empty string"),
        ({"agents": [3]}, "agents[0]", "non-empty string"),
    ],
)
def test_json_task_values_of_the_wrong_type(
    change: dict[str, object],
    key: str,
    message: str,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
) -> None:
    path = tmp_path / "t.json"
    path.write_text(json.dumps({**TASK, **change}, indent=1), encoding="utf-8")
    for verb in ("check", "draw"):
        extra = ["--output-dir", str(tmp_path / "d")] if verb == "draw" else []
        code, _, err = run(capsys, verb, str(path), *extra)
        assert code == 2, err
        assert f"{path}:" in err and f"(key '{key}')" in err and message in err


@pytest.mark.parametrize("value", ["5", '"R1 on D1"', '[1, "a"]'])
def test_toml_task_events_must_be_a_list_of_names(
    value: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    text = (ROOT / "specs" / "box_pushing.toml").read_text(encoding="utf-8")
    head, sep, tail = text.partition("[task]\n")
    assert sep
    path = tmp_path / "m.toml"
    path.write_text(head + sep + f"events = {value}\n" + tail, encoding="utf-8")
    code, _, err = run(capsys, "check", str(path))
    assert code == 2
    line = (head + sep).count("\n") + 1
    assert f"{path}:{line}: task.events must be a list of event names" in err


@pytest.mark.parametrize(
    "argv",
    [
        ["parse", "G(a & a)"],
        ["patterns", "list"],
        ["patterns", "instantiate", "coverage", "a", "b"],
        ["check", str(ROOT / "specs" / "box_pushing.toml")],
    ],
)
def test_every_printing_verb_takes_o(
    argv: list[str], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(argv) == 0
    printed = capsys.readouterr().out
    out = tmp_path / "sub" / "out.txt"
    assert main([*argv, "-o", str(out)]) == 0
    assert capsys.readouterr().out == ""
    assert out.read_text(encoding="utf-8") == printed


def test_o_is_untouched_when_the_verb_fails(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "out.txt"
    out.write_text("kept\n", encoding="utf-8")
    assert main(["check", str(tmp_path / "missing.json"), "-o", str(out)]) == 2
    assert out.read_text(encoding="utf-8") == "kept\n"


def test_reputation_o_and_plot(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    spec = tmp_path / "m.toml"
    spec.write_text((ROOT / "specs" / "box_pushing.toml").read_text(encoding="utf-8"))
    out, plot = tmp_path / "r.txt", tmp_path / "curves.svg"
    assert main(["reputation", str(spec), "-o", str(out), "--plot", str(plot)]) == 0
    assert capsys.readouterr().out == ""
    assert f"attenuation curves written to {plot}" in out.read_text(encoding="utf-8")
    assert plot.read_bytes().startswith(b"<?xml")
    assert sorted(p.name for p in tmp_path.iterdir() if p.name.startswith(".")) == []
    if Path("/dev/full").exists():
        assert main(["reputation", str(spec), "--plot", "/dev/full"]) == 2
        out_, err = capsys.readouterr()
        assert "written" not in out_
        assert "/dev/full: cannot write the plot: No space left on device" in err


def test_an_unknown_method_on_the_command_line_blames_the_command_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    spec = tmp_path / "m.toml"
    spec.write_text((ROOT / "specs" / "box_pushing.toml").read_text(encoding="utf-8"))
    for verb in ("allocate", "simulate"):
        assert main([verb, str(spec), "--method", "bogus"]) == 2
        err = capsys.readouterr().err
        assert "command line: --method: unknown allocation method 'bogus'" in err
        assert "allocation.method" not in err


def test_toml_error_at_the_end_of_the_file_has_a_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    spec = tmp_path / "m.toml"
    spec.write_text('name = "x"\ndescription = "abc', encoding="utf-8")
    assert main(["check", str(spec)]) == 2
    assert f"{spec}:2:19: TOML syntax error: Unterminated string at the end of the file" in (
        capsys.readouterr().err
    )


def test_deeply_nested_json_names_the_file(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "t.json"
    path.write_text("[" * 100_000 + "]" * 100_000, encoding="utf-8")
    assert main(["check", str(path)]) == 2
    err = capsys.readouterr().err
    assert f"{path}:" in err and "nested too deeply" in err


def test_max_states_names_the_formula_the_limit_and_the_option(
    capsys: pytest.CaptureFixture[str],
) -> None:
    code, out, err = run(
        capsys, "translate", "G(a -> X(b U c)) & G(b -> XF(a & c))", "--max-states", "2"
    )
    assert code == 2 and out == ""
    assert "command line: the automaton of G(" in err
    assert "exceeds 2 states" in err and "(--max-states, now 2)" in err
    code, _, _ = run(capsys, "translate", "G(a -> X(b U c))", "--max-states", "100")
    assert code == 0


def test_progress_is_drawn_only_on_a_terminal(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    import io

    path = tmp_path / "f.ltl"
    path.write_text("Fa\nGb\nF(a & Gb)\n", encoding="utf-8")
    assert main(["translate", "-F", str(path), "--stats", "%s"]) == 0
    assert capsys.readouterr().err == ""  # captured stderr is no terminal

    class Terminal(io.StringIO):
        def isatty(self) -> bool:
            return True

    terminal = Terminal()
    monkeypatch.setattr(sys, "stderr", terminal)
    assert main(["translate", "-F", str(path), "--stats", "%s"]) == 0
    assert "translate |" + "#" * 28 + "| 3/3 100%" in terminal.getvalue()
    assert terminal.getvalue().endswith("\r\x1b[K")  # the line is cleared at the end


def test_later_stages_name_the_spec(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    spec = tmp_path / "x.toml"
    spec.write_text((ROOT / "specs" / "exclusive_push.toml").read_text(encoding="utf-8"))
    assert main(["simulate", str(spec)]) == 2
    assert f"{spec}: the task of mission" in capsys.readouterr().err
    seven = tmp_path / "g.toml"
    seven.write_text((ROOT / "specs" / "seven_robots.toml").read_text(encoding="utf-8"))
    db = str(tmp_path / "l.sqlite")
    assert main(["reputation", str(seven), "--db", db, "--create-db"]) == 0
    capsys.readouterr()
    seven.write_text(seven.read_text(encoding="utf-8").replace('group = "G"', 'group = "H"', 1))
    assert main(["reputation", str(seven), "--db", db]) == 2
    assert f"{seven}: robot 'R1' is in group 'G' in the ledger" in capsys.readouterr().err


def test_standard_input_is_named(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    import io

    monkeypatch.setattr(sys, "stdin", io.StringIO("F a\na U\n"))
    code, out, err = run(capsys, "translate", "-F", "-", "--stats", "%s")
    assert code == 2 and out.split() == ["2"]
    assert "standard input:2:4: syntax error" in err


def test_every_verb_takes_o_and_seed_defaults_to_0() -> None:
    leaves = 0
    for name, p in _parsers(build_parser()):
        if any(isinstance(a, argparse._SubParsersAction) for a in p._actions):
            continue
        options = {s: a for a in p._actions for s in a.option_strings}
        assert "-o" in options and "--output" in options, name
        if "--seed" in options:
            assert "default 0" in (options["--seed"].help or ""), name
        if "--methods" in options:
            assert "--method" in options, name
        leaves += 1
    assert leaves >= 11


def test_a_formula_with_too_many_edges_is_a_limit_not_a_hang(
    capsys: pytest.CaptureFixture[str],
) -> None:
    """Fp0 & … & Fp13 has 2^14 states and 3^14 edges: refused by the edge bound (which
    --max-states scales), with the formula, the bounds and the option named."""
    formula = " & ".join(f"Fp{i}" for i in range(14))
    code, out, err = run(capsys, "translate", formula)
    assert code == 2 and out == ""
    assert "more edges than" in err and "from one state" in err and "--max-states" in err
    assert "Fp13" in err
