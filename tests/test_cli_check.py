"""The check and draw verbs on task files: verdicts, JSON schema, exit statuses, repair."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from ltlkit.cli import main

SPECS = Path(__file__).resolve().parent.parent / "specs"


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_box_pushing_is_decomposable_into_three_subtasks(capsys) -> None:  # type: ignore[no-untyped-def]
    code, out, _ = run(capsys, "check", str(SPECS / "box_pushing.toml"))
    assert code == 0
    assert out.splitlines()[0].startswith("box-pushing: decomposable")
    assert out.count("subtask R") == 3


def test_json_report_schema(capsys) -> None:  # type: ignore[no-untyped-def]
    code, out, _ = run(capsys, "check", str(SPECS / "exclusive_push.toml"), "--format", "json")
    assert code == 1
    doc = json.loads(out)
    assert doc["decomposable"] is False and doc["bisimilar"] is False
    assert set(doc["conditions"]) == {"DC1", "DC2", "DC3", "DC4"}
    assert doc["conditions"]["DC1"]["holds"] is False
    assert doc["conditions"]["DC1"]["witness"]["state"] == "q0"
    assert doc["marking"]["holds"] is False
    assert doc["distinguishing_string"] == ["D1 to 3"]
    assert [s["states"] for s in doc["subtasks"]] == [3, 3]
    assert all({"events", "states", "transitions"} <= set(s) for s in doc["subtasks"])


def test_repair_proposes_one_verified_addition(capsys) -> None:  # type: ignore[no-untyped-def]
    code, out, _ = run(capsys, "check", str(SPECS / "exclusive_push.toml"), "--repair",
                       "--format", "json")
    assert code == 1  # the task as given is still not decomposable
    repair = json.loads(out)["repair"]
    assert repair["verified"] is True and len(repair["additions"]) == 1


def test_many_files_one_line_each_and_a_summary(capsys) -> None:  # type: ignore[no-untyped-def]
    files = [str(SPECS / "box_pushing.toml"), str(SPECS / "exclusive_push.toml"),
             str(SPECS / "tasks" / "merged_quotient_counterexample.json")]
    code, out, _ = run(capsys, "check", *files)
    lines = out.strip().splitlines()
    assert code == 1 and len(lines) == 4
    assert lines[-1] == "2 of 3 missions decomposable, 1 not"


def test_json_and_hoa_inputs(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    hoa = tmp_path / "task.hoa"
    code, _, _ = run(capsys, "translate", "F a", "--alphabet", "events", "--events", "a,b",
                     "--type", "ba", "-o", str(hoa))
    assert code == 0
    code, _, err = run(capsys, "check", str(hoa))
    assert code == 2 and "--robot-events" in err
    code, out, _ = run(capsys, "check", str(hoa), "--robot-events", "a", "--robot-events", "b")
    assert code == 0 and "decomposable" in out and "marking" in out


def test_bad_task_files_are_clear_errors(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    bad = tmp_path / "bad.json"
    bad.write_text('{"initial": "q0", "transitions": [["q0", "a"]], "local_event_sets": [["a"]]}')
    code, _, err = run(capsys, "check", str(bad))
    assert code == 2 and "transitions[0]" in err and "Traceback" not in err
    broken = tmp_path / "broken.json"
    broken.write_text('{"initial": "q0",\n "transitions": [}')
    code, _, err = run(capsys, "check", str(broken))
    assert code == 2 and f"{broken}:2:" in err
    orphan = tmp_path / "orphan.json"
    orphan.write_text(json.dumps({"initial": "q0", "transitions": [["q0", "a", "q0"],
                                  ["q0", "b", "q0"]], "local_event_sets": [["a"]]}))
    code, _, err = run(capsys, "check", str(orphan))
    assert code == 2 and "'b'" in err and "no local event set" in err
    spec = tmp_path / "spec.toml"
    spec.write_text('name = "x"\n[[robots]]\nname = "R1"\nthrust = 1.0\nevents = ["a"]\n'
                    '[task]\nformula = "F (a"\n')
    code, _, err = run(capsys, "check", str(spec))
    assert code == 2 and "syntax error" in err and f"{spec}:7:" in err


def test_draw_a_task_highlights_the_witness(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    spec = str(SPECS / "exclusive_push.toml")
    code, out, _ = run(capsys, "draw", spec, "--output-dir", str(tmp_path))
    assert code == 0 and "NOT decomposable" in out
    names = sorted(p.name for p in tmp_path.glob("*.dot"))
    assert names == ["exclusive_push-P1.dot", "exclusive_push-P2.dot",
                     "exclusive_push-composition.dot", "exclusive_push-task.dot"]
    assert "red" in (tmp_path / "exclusive_push-task.dot").read_text(encoding="utf-8")
    assert "red" in (tmp_path / "exclusive_push-composition.dot").read_text(encoding="utf-8")
    assert len(list(tmp_path.glob("*.svg"))) == (4 if shutil.which("dot") else 0)


def test_a_global_planning_task_is_checked_group_by_group(capsys) -> None:  # type: ignore[no-untyped-def]
    # The warehouse binds its events to places; its task splits into three groups, the
    # rendezvous group of two robots among them, and each group is checked on its own.
    assert main(["check", str(SPECS / "warehouse.toml")]) == 0
    out = capsys.readouterr().out
    assert "(R3, R4): decomposable into 2 subtasks" in out
    assert "(R1): decomposable into 1 subtask" in out
    assert main(["check", str(SPECS / "warehouse.toml"), "--format", "json"]) == 0
    docs = json.loads(capsys.readouterr().out)
    assert {d["group"] for d in docs} == {"(R1)", "(R2)", "(R3, R4)"}
    assert all(d["decomposable"] for d in docs)
