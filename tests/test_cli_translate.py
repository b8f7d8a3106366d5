"""The parse, translate and draw verbs: outputs, exit statuses, bad input."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from ltlkit.automata.acceptance import accepts
from ltlkit.cli import main
from ltlkit.formats import from_hoa
from ltlkit.ltl.semantics import Lasso


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_translate_writes_hoa_that_reads_back(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "translate", "GFa & GFb", "--type", "ba")
    assert code == 0
    aut = from_hoa(out)
    assert aut.num_states == 3 and aut.num_sets == 1 and aut.is_state_based
    a, b, both, none = 1, 2, 3, 0  # letters are valuations of (a, b)
    assert accepts(aut, Lasso((), (a, b)))
    assert not accepts(aut, Lasso((both,), (a, none)))


def test_formula_file_with_a_bad_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "f.ltl"
    path.write_text("GFa\n# a comment\na U\nF b\n", encoding="utf-8")
    code, out, err = run(capsys, "translate", "-F", str(path), "--stats", "%s")
    assert code == 2
    assert out.split() == ["1", "2"]  # the two good formulas are still translated
    assert f"{path}:3:4: syntax error" in err
    assert err.count("ltlkit translate: error") == 1


def test_never_claim_implies_a_state_based_automaton(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "translate", "F a", "--format", "never")
    assert code == 0
    assert out.startswith("never { /* Fa */") and "accept_all" in out


def test_events_alphabet_and_unknown_atom(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(
        capsys, "translate", "F x", "--alphabet", "events", "--events", "x,y", "--format", "text"
    )
    assert code == 0 and "events alphabet x, y" in out and "y -> 0" in out
    code, _, err = run(capsys, "translate", "F z", "--alphabet", "events", "--events", "x,y")
    assert code == 2 and "'z'" in err and "Traceback" not in err


def test_binary_formats_need_an_output(capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = run(capsys, "translate", "F a", "--format", "png")
    assert code == 2 and "-o" in err


def test_parse_prints_normalised_nnf_and_tree(capsys: pytest.CaptureFixture[str]) -> None:
    assert run(capsys, "parse", "□(a → ◇b)")[1] == "G(a -> Fb)\n"
    assert run(capsys, "parse", "!(a U b)", "--nnf")[1] == "!a R !b\n"
    assert run(capsys, "parse", "F F a", "--simplify", "--unicode")[1] == "◇a\n"
    assert run(capsys, "parse", "a U b", "--tree")[1] == "U\n  a\n  b\n"
    code, _, err = run(capsys, "parse", "a &&& b")
    assert code == 2 and "1:" in err


def test_draw_writes_one_diagram_per_formula(tmp_path: Path, capsys: pytest.CaptureFixture[str]):
    spec = Path(__file__).resolve().parent.parent / "specs" / "paper_patterns.ltl"
    code, out, _ = run(capsys, "draw", str(spec), "--alphabet", "events", "--output-dir",
                         str(tmp_path))
    assert code == 0
    dots = sorted(tmp_path.glob("*.dot"))
    assert len(dots) == 4 and len(out.strip().splitlines()) >= 4
    assert all(d.read_text(encoding="utf-8").startswith("digraph") for d in dots)
    svgs = list(tmp_path.glob("*.svg"))
    assert len(svgs) == (4 if shutil.which("dot") else 0)


@pytest.mark.parametrize("verb", ["parse", "translate", "draw", "patterns"])
def test_every_verb_documents_its_exit_statuses(
    verb: str, capsys: pytest.CaptureFixture[str]
) -> None:
    with pytest.raises(SystemExit) as info:
        main([verb, "--help"])
    assert info.value.code == 0
    assert "exit status: 0" in capsys.readouterr().out


def test_no_formula_is_bad_input(capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = run(capsys, "translate")
    assert code == 2 and "no formula" in err


def test_deeply_nested_formula_is_bad_input_not_a_crash(capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = run(capsys, "translate", "X" * 3000 + " a", "--stats")
    assert code == 2 and "nested too deeply" in err and "Traceback" not in err
