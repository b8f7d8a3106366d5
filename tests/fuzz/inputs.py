"""Inputs for the fuzz suite and ``bench/fuzz.py``: hypothesis strategies per input
kind, the command that reads each, and the contract every answer must keep.

The contract (docs/cli.md): exit status 0, 1 or 2 and never 3 or an
exception; bad input (2) is an ``error:`` paragraph that names the file or the
command line, with no traceback.  Each kind is mostly near-valid text (a good
input, then cut, spliced or given odd values) so that the checks past the parser
are reached too.
"""

from __future__ import annotations

import contextlib
import io
import json
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from hypothesis import strategies as st

from ltlkit.cli import main

ROOT = Path(__file__).resolve().parents[2]

__all__ = ["KINDS", "Kind", "Outcome", "run_cli", "contract_broken"]

# --------------------------------------------------------------------------- running


@dataclass(frozen=True)
class Outcome:
    """What one command-line run gave."""

    status: int
    out: str
    err: str
    seconds: float  # wall time
    crash: str | None = None  # an exception that escaped main()
    cpu: float = 0.0  # CPU time of this process


def run_cli(argv: list[str]) -> Outcome:
    """``ltlkit ARGV`` in this process, standard output and error captured."""
    out, err = io.StringIO(), io.StringIO()
    start, cpu = time.perf_counter(), time.process_time()
    crash = None
    status = -1
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            status = main(argv)
    except SystemExit as exc:  # argparse: a usage error is status 2
        status = exc.code if isinstance(exc.code, int) else 2
    except BaseException as exc:  # noqa: BLE001 - the point is to catch everything
        crash = f"{type(exc).__name__}: {exc}"
    return Outcome(
        status,
        out.getvalue(),
        err.getvalue(),
        time.perf_counter() - start,
        crash,
        time.process_time() - cpu,
    )


def contract_broken(outcome: Outcome, names: tuple[str, ...]) -> str | None:
    """Why ``outcome`` breaks the contract, or None.  ``names``: what a bad-input
    message may name (the file, ``command line``)."""
    if outcome.crash is not None:
        return f"exception escaped: {outcome.crash}"
    if outcome.status not in (0, 1, 2):
        return f"exit status {outcome.status}: {outcome.err[-500:]}"
    if "Traceback" in outcome.err:
        return "a traceback on stderr"
    if outcome.status == 2:
        for line in outcome.err.splitlines():
            if ": error:" in line and not any(n in line for n in (*names, ": error: argument ")):
                return f"a message that names neither {names}: {line[:300]}"
    return None


# --------------------------------------------------------------------------- texts

#: Characters that break parsers and line counting.
ODD = ["\f", "\v", "\r", "\x85", "\u2028", "\u2029", "\x00", "\t", "\ufeff", "\udc80", "é", "\\"]


def _mutated(base: st.SearchStrategy[str], pieces: list[str]) -> st.SearchStrategy[str]:
    """``base`` texts, some cut, spliced with ``pieces`` or odd characters, or doubled."""

    @st.composite
    def build(draw: st.DrawFn) -> str:
        text = draw(base)
        for _ in range(draw(st.integers(0, 3))):
            op = draw(st.sampled_from(["insert", "delete", "cut", "double", "keep"]))
            i = draw(st.integers(0, len(text)))
            if op == "insert":
                text = text[:i] + draw(st.sampled_from(pieces + ODD)) + text[i:]
            elif op == "delete":
                j = draw(st.integers(i, min(len(text), i + 8)))
                text = text[:i] + text[j:]
            elif op == "cut":
                text = text[:i]
            elif op == "double":
                text = text + "\n" + text
        return text

    return build()


# --------------------------------------------------------------------------- formulas

ATOMS = ("a", "b", "c")
_TOKENS = [
    "&",
    "|",
    "->",
    "<->",
    "!",
    "U",
    "R",
    "W",
    "M",
    "V",
    "X",
    "F",
    "G",
    "(",
    ")",
    "xor",
    "true",
    "false",
    '"x y"',
    "□",
    "◇",
    "¬",
    "∧",
    "a",
    "b",
    "GF",
    "[]",
    "<>",
    "\n",
]


@st.composite
def _formula_text(draw: st.DrawFn) -> str:
    import random

    from ltlkit.ltl.printer import to_spot, to_unicode
    from ltlkit.ltl.randltl import random_formula

    rng = random.Random(draw(st.integers(0, 2**32)))
    f = random_formula(rng, draw(st.integers(1, 12)), ATOMS)
    return to_unicode(f) if draw(st.booleans()) else to_spot(f)


FORMULAS = st.one_of(
    _mutated(_formula_text(), _TOKENS),
    st.lists(st.sampled_from(_TOKENS + ODD + [" "]), max_size=30).map("".join),
)

# --------------------------------------------------------------------------- HOA


@st.composite
def _hoa_text(draw: st.DrawFn) -> str:
    from ltlkit.formats import to_hoa
    from ltlkit.translation.translator import translate

    text = draw(_formula_text())
    try:
        aut = translate(text, alphabet="events", events=list(ATOMS), max_states=200)
    except Exception:  # noqa: BLE001 - a formula the translator refuses: use a fixed one
        aut = translate("a U b", alphabet="events", events=list(ATOMS))
    return to_hoa(aut)


_HOA_PIECES = [
    "HOA: v1",
    "States: 9",
    "Start: 7",
    'AP: 2 "a" "b"',
    "--BODY--",
    "--END--",
    "State: 0",
    "[0&!1] 1",
    "[t] 0 {0}",
    "Acceptance: 1 Inf(0)",
    "/* ",
    "*/",
    '"',
    "--ABORT--",
    "Alias: @x 0",
    "[@x] 0",
    "{",
    "}",
    "-1",
    "99999999999999999999",
]
HOA = _mutated(_hoa_text(), _HOA_PIECES)

# --------------------------------------------------------------------------- TOML specs

SPEC_BASE = (ROOT / "tests" / "fuzz" / "tiny.toml").read_text(encoding="utf-8")
_TOML_VALUES = [
    "0",
    "-1",
    "1e400",
    "nan",
    "inf",
    "true",
    '""',
    '"x"',
    "[]",
    "[[]]",
    "{}",
    '[1, "a"]',
    "5",
    "0.000001",
    "1e9",
    '"R1 on D1"',
    '["R1 to D1", 3]',
    "{ a = 1 }",
    "2026-12-16",
    '"\\u00e9"',
]
_TOML_PIECES = [
    "\n[task]\n",
    "\n[[robots]]\n",
    "\n[[boxes]]\n",
    "\n[simulation]\n",
    "=",
    "[",
    "]",
    '"',
    "'",
    "#",
    '\nname = "R1"\n',
    '\nformula = "G"\n',
    "\nevents = 5\n",
]


@st.composite
def _spec_text(draw: st.DrawFn) -> str:
    lines = SPEC_BASE.split("\n")
    for _ in range(draw(st.integers(0, 3))):
        k = draw(st.integers(0, len(lines) - 1))
        if "=" in lines[k]:
            key = lines[k].split("=", 1)[0]
            lines[k] = key + "= " + draw(st.sampled_from(_TOML_VALUES))
    return "\n".join(lines)


SPECS = _mutated(_spec_text(), _TOML_PIECES)

# --------------------------------------------------------------------------- JSON tasks

_JSON_ATOM = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-5, 5),
    st.floats(allow_nan=True),
    st.sampled_from(["q0", "q1", "a", "b", "", "R1"]),
)


def _json_nest(inner: st.SearchStrategy[object]) -> st.SearchStrategy[object]:
    return st.one_of(
        st.lists(inner, max_size=4),
        st.dictionaries(st.sampled_from(["a", "q0", "x"]), inner, max_size=3),
    )


_JSON_VALUE = st.recursive(_JSON_ATOM, _json_nest, max_leaves=8)
_GOOD_TASK = {
    "name": "t",
    "events": ["a", "b"],
    "states": ["q0", "q1"],
    "initial": "q0",
    "transitions": [["q0", "a", "q1"], ["q1", "b", "q0"]],
    "marked": ["q0"],
    "local_event_sets": [["a"], ["b"]],
    "agents": ["R1", "R2"],
}


@st.composite
def _json_text(draw: st.DrawFn) -> str:
    doc: dict[str, object] = dict(_GOOD_TASK)
    for key in draw(st.lists(st.sampled_from([*_GOOD_TASK, "extra"]), max_size=3)):
        if draw(st.booleans()):
            doc[key] = draw(_JSON_VALUE)
        else:
            doc.pop(key, None)
    return json.dumps(doc)


JSON_TASKS = _mutated(_json_text(), ["{", "}", "[", "]", ",", ":", '"', "1e999", "[" * 50])

# --------------------------------------------------------------------------- simulate

_SIM_KEYS = [
    "dt",
    "iterations",
    "max_time",
    "robot_radius",
    "robot_mass",
    "box_size",
    "box_mass",
    "approach",
    "lane",
    "lanes",
    "accel_time",
    "no_load",
    "stall_time",
    "progress",
    "wait_limit",
    "placement",
    "opening",
    "failures",
    "max_attempts",
    "bogus",
]
_SIM_VALUES = st.one_of(
    st.floats(0.005, 0.5),
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(-3, 100),
    st.booleans(),
    st.sampled_from(['"plan"', '"spec"', '"x"', "[]"]),
)


@st.composite
def _sim_table(draw: st.DrawFn) -> str:
    table = {k: draw(_SIM_VALUES) for k in draw(st.lists(st.sampled_from(_SIM_KEYS), max_size=4))}
    table.setdefault("max_time", 30.0)  # a valid table still runs quickly
    body = []
    for key, value in table.items():
        text = value if isinstance(value, str) else json.dumps(value)
        text = {"NaN": "nan", "Infinity": "inf", "-Infinity": "-inf"}.get(text, text)
        body.append(f"{key} = {text}")
    base = SPEC_BASE.split("[simulation]")[0]
    return base + "[simulation]\n" + "\n".join(body) + "\n"


SIM_SPECS = _sim_table()

# --------------------------------------------------------------------------- kinds


@dataclass(frozen=True)
class Kind:
    """One input kind: its strategy, the file suffix (None: a command-line value) and
    the commands that read it (``{}`` is the file or the value)."""

    name: str
    strategy: st.SearchStrategy[str]
    suffix: str | None
    commands: tuple[tuple[str, ...], ...]


KINDS: tuple[Kind, ...] = (
    Kind(
        "formula",
        FORMULAS,
        None,
        (
            ("parse", "--formula={}"),
            ("translate", "--formula={}", "--stats", "%s", "--max-states", "500"),
            ("translate", "-F", "{file}", "--max-states", "500", "--stats", "%s"),
            (
                "translate",
                "--formula={}",
                "--alphabet",
                "events",
                "--events",
                "a,b,c,d",
                "--type",
                "ba",
                "--format",
                "never",
                "--max-states",
                "500",
            ),
        ),
    ),
    Kind(
        "hoa",
        HOA,
        ".hoa",
        (
            ("check", "{}", "--robot-events", "a,b", "--robot-events", "b,c"),
            (
                "check", "{}", "--robot-events", "a,b,c", "--projection", "nondeterministic",
                "--repair",
            ),
        ),
    ),
    Kind(
        "toml",
        SPECS,
        ".toml",
        (("check", "{}"), ("allocate", "{}", "--db", "{dir}/ledger.sqlite", "--create-db")),
    ),
    Kind(
        "json",
        JSON_TASKS,
        ".json",
        (
            ("check", "{}", "--format", "json"),
            ("draw", "{}", "--output-dir", "{dir}/out", "--dot-only"),
        ),
    ),
    Kind("simulate", SIM_SPECS, ".toml", (("simulate", "{}", "--no-failures"),)),
)


def run_kind(kind: Kind, text: str, folder: Path) -> list[tuple[list[str], Outcome, str | None]]:
    """Every command of ``kind`` on ``text``: (argv, outcome, contract broken or None)."""
    results = []
    path = folder / f"input{kind.suffix or '.ltl'}"
    try:
        path.write_text(text, encoding="utf-8", errors="surrogateescape")
    except (UnicodeEncodeError, ValueError):
        path.write_bytes(text.encode("utf-8", "replace"))
    for command in kind.commands:
        uses_file = kind.suffix is not None or "{file}" in command
        value = str(path) if uses_file else text
        argv = [
            c.replace("{file}", str(path)).replace("{dir}", str(folder)).replace("{}", value)
            for c in command
        ]
        outcome = run_cli(argv)
        names = (str(path), "command line")
        results.append((argv, outcome, contract_broken(outcome, names)))
    return results


def check_text(
    kind: Kind,
    text: str,
    folder: Path,
    record: Callable[..., None] | None = None,
) -> None:
    """Run ``text`` through ``kind``'s commands; raise AssertionError if one breaks the
    contract (``record(kind, argv, outcome)`` is told of every run)."""
    for argv, outcome, broken in run_kind(kind, text, folder):
        if record is not None:
            record(kind, argv, outcome)
        assert broken is None, f"{broken}\n  argv: {argv!r}"
