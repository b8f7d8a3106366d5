"""Run the rival planner P_MAS_TG (Meng Guo's, Python 3 fork) on a workspace and a formula.

For side-by-side figures only: P_MAS_TG is not a dependency of ltlkit and none of its
code is here.  It is found through two environment variables, and this script skips
with a message when they are unset or wrong:

- ``PMAS_TG_DIR``: a checkout of P_MAS_TG (the folder holding the ``P_MAS_TG`` package);
- ``LTL2BA``: the ltl2ba binary (Gastin & Oddoux's C tool), a path or a name on PATH;
- ``PMAS_TG_PYTHON`` (optional): the Python that has P_MAS_TG's dependencies
  (networkx, ply); by default the one running this script.

What is run: P_MAS_TG's ``MotionFts`` with the workspace's regions (labelled by their
atom sets) and moves (both ways, at the given costs, not P_MAS_TG's distance + 0.001),
a free stay at every region when ``stay`` (what its ``add_un_edges`` adds), an empty
action model, then ``ltl_planner`` (ltl2ba's Büchi automaton of the task), the full
product and ``dijkstra_plan_networkX(product, beta)``: what ``ltl_planner.optimal(beta,
'static')`` does, without its prints.  Without stays, the product's stay steps (which
P_MAS_TG's ``MotActModel`` always adds) are removed before the search.  P_MAS_TG runs in
a subprocess, killed at the timeout.

The result is the lasso ``prefix · suffix^ω`` of region names: ``prefix`` is P_MAS_TG's
prefix without its last region (the accepting one, which is the suffix's first);
``prefix_cost`` counts the steps up to the suffix's first region, ``suffix_cost`` the
suffix's steps and the step back to its first region, ``cost = prefix_cost + β ·
suffix_cost`` (P_MAS_TG's ``precost``, ``sufcost`` and ``totalcost``, as ltlkit's plans
count them).  ``seconds`` is P_MAS_TG's time from the call of ltl2ba to the end of the
search, measured inside the subprocess (its start and imports excluded).

Formulas are given in Spot's syntax (``G``, ``F``, ``X``, ``U``, ``R``, ``W``, ``M``,
``&``, ``|``, ``!``, ``->``, ``<->``, ``xor``) and written in ltl2ba's (``[]``, ``<>``,
``X``, ``U``, ``V``, ``&&``, ``||``, ``!``, ``->``, ``<->``); ``W``, ``M`` and ``xor``,
which ltl2ba lacks, are expanded; atoms that ltl2ba or P_MAS_TG cannot read (not
``[a-z][a-z0-9_]*``) are renamed.

    python bench/pmas_tg.py                      # one demo case
    python bench/pmas_tg.py --cases cases.json --out results.json [--timeout 60]

``--cases`` re-runs every case of a JSON file ``{"cases": [{"id", "regions", "edges",
"start", "stay", "beta", "formulas"}]}`` (regions ``[name, [x, y], [atoms]]``, edges
``[a, b, cost]``) and writes the results beside the cases.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any, NamedTuple

__all__ = [
    "PmasResult",
    "RivalUnavailable",
    "unavailable_reason",
    "to_ltl2ba",
    "run_pmas_tg",
    "plan_with_pmas_tg",
    "main",
]


class PmasResult(NamedTuple):
    """P_MAS_TG's plan (see the module doc); with no accepting run, empty lists and
    infinite costs."""

    prefix: list[str]
    suffix: list[str]
    prefix_cost: float
    suffix_cost: float
    cost: float
    seconds: float


class RivalUnavailable(RuntimeError):
    """P_MAS_TG or ltl2ba cannot be found or started; the message says why."""


# Where the rival is ----------------------------------------------------------------


def unavailable_reason() -> str | None:
    """Why P_MAS_TG cannot be run here, or None when it looks runnable."""
    pmas = os.environ.get("PMAS_TG_DIR")
    if not pmas:
        return "PMAS_TG_DIR is not set (a checkout of P_MAS_TG, the folder of its package)"
    if not (Path(pmas) / "P_MAS_TG" / "planner.py").is_file():
        return f"PMAS_TG_DIR={pmas} has no P_MAS_TG/planner.py"
    ltl2ba = os.environ.get("LTL2BA")
    if not ltl2ba:
        return "LTL2BA is not set (the ltl2ba binary)"
    if shutil.which(ltl2ba) is None:
        return f"LTL2BA={ltl2ba} is not an executable file"
    python = os.environ.get("PMAS_TG_PYTHON")
    if python and shutil.which(python) is None:
        return f"PMAS_TG_PYTHON={python} is not an executable file"
    return None


# Spot syntax -> ltl2ba syntax --------------------------------------------------------

_TOKEN = re.compile(
    r"""\s*(?:
      (?P<op><-->|<->|<=>|-->|->|=>|&&|\|\||/\\|\\/|\[\]|<>|[()&|!~^¬∧∨→↔◇□○⊕⊤⊥])
    | (?P<word>[A-Za-z_][A-Za-z0-9_]*)
    | (?P<num>[01])(?![A-Za-z0-9_])
    | (?P<string>"(?:[^"\\\n]|\\.)*")
    )""",
    re.VERBOSE,
)
_CANON = {
    "<=>": "<->", "<-->": "<->", "↔": "<->", "-->": "->", "=>": "->", "→": "->",
    "&&": "&", "/\\": "&", "∧": "&", "||": "|", "\\/": "|", "∨": "|",
    "~": "!", "¬": "!", "^": "xor", "⊕": "xor", "[]": "G", "□": "G", "<>": "F", "◇": "F",
    "○": "X", "V": "R", "⊤": "true", "⊥": "false",
}  # fmt: skip
_BINARY = {"U", "R", "W", "M"}
_SAFE_ATOM = re.compile(r"[a-z][a-z0-9_]*\Z")


def _tokens(text: str) -> list[tuple[str, str]]:
    """(kind, value) pairs: kind "op" (canonical spelling) or "atom"."""
    out: list[tuple[str, str]] = []
    pos = 0
    text = text.rstrip()
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if m is None or m.end() == pos:
            raise ValueError(f"cannot read the formula at {text[pos:]!r}")
        pos = m.end()
        if m.group("op"):
            op = m.group("op")
            out.append(("op", _CANON.get(op, op)))
        elif m.group("num"):
            out.append(("op", "true" if m.group("num") == "1" else "false"))
        elif m.group("string"):
            out.append(("atom", json.loads(m.group("string"))))
        else:
            word = m.group("word")
            split = re.fullmatch(r"([FGX]+)([a-z][A-Za-z0-9_]*)?", word)
            if word in ("true", "false", "xor", "U", "R", "W", "M", "V"):
                out.append(("op", _CANON.get(word, word)))
            elif split:  # GF, XXF, GFa, Xp1: prefix operators (as Spot splits them)
                out.extend(("op", c) for c in split.group(1))
                if split.group(2):
                    out.append(("atom", split.group(2)))
            else:
                out.append(("atom", word))
    return out


class _Parser:
    """Spot's precedence, lowest first: -> <-> (right), |, xor, &, U R W M (right),
    then the prefix operators ! F G X."""

    def __init__(self, text: str) -> None:
        self.toks = _tokens(text)
        self.i = 0

    def peek(self) -> str | None:
        if self.i < len(self.toks) and self.toks[self.i][0] == "op":
            return self.toks[self.i][1]
        return None

    def take(self) -> tuple[str, str]:
        if self.i >= len(self.toks):
            raise ValueError("the formula ends too early")
        self.i += 1
        return self.toks[self.i - 1]

    def parse(self) -> tuple:
        f = self.formula()
        if self.i != len(self.toks):
            raise ValueError(f"unexpected {self.toks[self.i][1]!r} in the formula")
        return f

    def formula(self) -> tuple:
        left = self.nary("|")
        if self.peek() in ("->", "<->"):
            op = self.take()[1]
            return (op, left, self.formula())
        return left

    def nary(self, op: str) -> tuple:
        lower = {"|": lambda: self.nary("xor"), "xor": lambda: self.nary("&"), "&": self.binary}
        parts = [lower[op]()]
        while self.peek() == op:
            self.take()
            parts.append(lower[op]())
        return parts[0] if len(parts) == 1 else (op, *parts)

    def binary(self) -> tuple:
        left = self.unary()
        if self.peek() in _BINARY:
            op = self.take()[1]
            return (op, left, self.binary())
        return left

    def unary(self) -> tuple:
        kind, value = self.take()
        if kind == "atom":
            return ("atom", value)
        if value in ("!", "F", "G", "X"):
            return (value, self.unary())
        if value in ("true", "false"):
            return (value,)
        if value == "(":
            f = self.formula()
            if self.take() != ("op", ")"):
                raise ValueError("a parenthesis is not closed in the formula")
            return f
        raise ValueError(f"unexpected {value!r} in the formula")


def to_ltl2ba(formula: str, atoms: Iterable[str] = ()) -> tuple[str, dict[str, str]]:
    """``formula`` (Spot's syntax) in ltl2ba's, with the renaming of its atoms (and of
    ``atoms``, the workspace's) to names that ltl2ba and P_MAS_TG read.

    >>> to_ltl2ba("GF p1 & G !p4")
    ('([] (<> p1)) && ([] (! p4))', {'p1': 'p1', 'p4': 'p4'})
    >>> to_ltl2ba("F(a & F b) | (a W B)")
    ('(<> (a && (<> b))) || ((a U ap0) || ([] a))', {'a': 'a', 'b': 'b', 'B': 'ap0'})
    """
    tree = _Parser(formula).parse()
    names: dict[str, str] = {}

    def collect(t: tuple) -> None:
        if t[0] == "atom":
            names.setdefault(t[1], t[1])
        else:
            for sub in t[1:]:
                collect(sub)

    collect(tree)
    for a in atoms:
        names.setdefault(a, a)
    used = {a for a in names if _SAFE_ATOM.match(a) and a not in ("true", "false")}
    k = 0
    for a in names:
        if a not in used:
            while f"ap{k}" in used or f"ap{k}" in names:
                k += 1
            names[a] = f"ap{k}"
            used.add(names[a])

    def show(t: tuple) -> str:
        head = t[0]
        if head == "atom":
            return names[t[1]]
        if head in ("true", "false"):
            return head
        if head in ("!", "F", "G", "X"):
            return {"!": "!", "F": "<>", "G": "[]", "X": "X"}[head] + " " + par(t[1])
        if head in ("&", "|"):
            return (" && " if head == "&" else " || ").join(par(s) for s in t[1:])
        if head == "xor":  # a xor b = !(a <-> b), left to right
            out = t[1]
            for s in t[2:]:
                out = ("!", ("<->", out, s))
            return show(out)
        a, b = t[1], t[2]
        if head == "W":  # a W b = (a U b) | G a
            return show(("|", ("U", a, b), ("G", a)))
        if head == "M":  # a M b = b U (a & b)
            return show(("U", b, ("&", a, b)))
        return f"{par(a)} {'V' if head == 'R' else head} {par(b)}"

    def par(t: tuple) -> str:
        return show(t) if _atomic(t) else f"({show(t)})"

    return show(tree), names


def _atomic(t: tuple) -> bool:
    return t[0] in ("atom", "true", "false")


# Running P_MAS_TG -------------------------------------------------------------------


def _regions(regions: Sequence[Any]) -> list[tuple[str, tuple[float, float], list[str]]]:
    out = []
    for r in regions:
        if isinstance(r, dict):
            name, pos, atoms = r["name"], r.get("position", (0.0, 0.0)), r.get("atoms", ())
        else:
            name, pos, atoms = r
        out.append((str(name), (float(pos[0]), float(pos[1])), [str(a) for a in atoms]))
    return out


def run_pmas_tg(
    regions: Sequence[Any],
    edges: Sequence[Sequence[Any]],
    formula: str,
    start: str,
    *,
    beta: float = 1.0,
    stay: bool = True,
    timeout: float = 60.0,
) -> dict[str, Any] | None:
    """Everything P_MAS_TG reports for one case (the fields of :class:`PmasResult` plus
    its raw prefix and suffix, the ltl2ba formula, the sizes of the Büchi automaton and
    of the product, the search's own time and the subprocess's wall time), or None on
    timeout.  Raises :class:`RivalUnavailable` when the rival cannot be run."""
    reason = unavailable_reason()
    if reason:
        raise RivalUnavailable(reason)
    regs = _regions(regions)
    all_atoms = sorted({a for _, _, atoms in regs for a in atoms})
    text, names = to_ltl2ba(formula, all_atoms)
    request = {
        "pmas_dir": os.environ["PMAS_TG_DIR"],
        "ltl2ba": os.path.abspath(shutil.which(os.environ["LTL2BA"]) or ""),
        "regions": [[n, list(p), sorted({names[a] for a in atoms})] for n, p, atoms in regs],
        "edges": [[str(a), str(b), float(c)] for a, b, c in edges],
        "formula": text,
        "start": str(start),
        "beta": float(beta),
        "stay": bool(stay),
    }
    python = os.environ.get("PMAS_TG_PYTHON") or sys.executable
    t0 = time.perf_counter()
    proc = subprocess.Popen(
        [python, os.path.abspath(__file__), "--worker"],
        stdin=subprocess.PIPE,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,  # so that a timeout ends ltl2ba too
        # P_MAS_TG breaks ties by the order of sets of region names: fix it
        env={**os.environ, "PYTHONHASHSEED": "0"},
    )
    try:
        out, err = proc.communicate(json.dumps(request), timeout=timeout)
    except subprocess.TimeoutExpired:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except (AttributeError, ProcessLookupError):
            proc.kill()
        proc.communicate()
        return None
    wall = time.perf_counter() - t0
    lines = [ln for ln in out.splitlines() if ln.startswith("PMAS_TG_RESULT ")]
    if proc.returncode == 3:
        raise RivalUnavailable(err.strip().splitlines()[-1] if err.strip() else "P_MAS_TG failed")
    if proc.returncode != 0 or not lines:
        tail = "\n".join(err.strip().splitlines()[-8:])
        raise RuntimeError(f"P_MAS_TG failed (exit {proc.returncode}):\n{tail}")
    result = json.loads(lines[-1][len("PMAS_TG_RESULT ") :])
    result.update(formula_ltl2ba=text, atoms=names, wall_seconds=wall)
    for key in ("prefix_cost", "suffix_cost", "cost"):
        if result[key] is None:
            result[key] = math.inf
    return result


def plan_with_pmas_tg(
    regions: Sequence[Any],
    edges: Sequence[Sequence[Any]],
    formula: str,
    start: str,
    beta: float = 1.0,
    stay: bool = True,
    timeout: float = 60.0,
) -> PmasResult | None:
    """P_MAS_TG's plan for a robot at ``start`` (see the module doc), or None on timeout.

    ``regions``: ``(name, (x, y), atoms)`` triples (or dicts with those keys);
    ``edges``: ``(a, b, cost)``, undirected; ``formula`` in Spot's syntax."""
    r = run_pmas_tg(regions, edges, formula, start, beta=beta, stay=stay, timeout=timeout)
    if r is None:
        return None
    return PmasResult(
        r["prefix"], r["suffix"], r["prefix_cost"], r["suffix_cost"], r["cost"], r["seconds"]
    )


def _worker() -> int:
    """The subprocess: read a request on stdin, run P_MAS_TG, print one result line."""
    import contextlib
    import io

    req = json.load(sys.stdin)
    sys.path.insert(0, req["pmas_dir"])
    try:
        import P_MAS_TG.buchi as pm_buchi
        from P_MAS_TG.discrete_plan import dijkstra_plan_networkX
        from P_MAS_TG.planner import ltl_planner
        from P_MAS_TG.ts import ActionModel, MotActModel, MotionFts
    except ImportError as e:
        print(f"P_MAS_TG cannot be imported with {sys.executable}: {e}", file=sys.stderr)
        return 3

    def run_ltl2ba(formula: str) -> str:  # the binary of $LTL2BA, not one beside P_MAS_TG
        return subprocess.check_output([req["ltl2ba"], "-f", formula]).decode("ascii")

    pm_buchi.run_ltl2ba = run_ltl2ba
    stay = req["stay"]
    motion = MotionFts({n: set(atoms) for n, _, atoms in req["regions"]}, [], "workspace")
    for n, pos, _ in req["regions"]:
        motion.nodes[n]["position"] = tuple(pos)
    for a, b, c in req["edges"]:
        for u, v in ((a, b), (b, a)):
            if not motion.has_edge(u, v) or c < motion[u][v]["weight"]:
                motion.add_edge(u, v, weight=c)
    loops = {n for n in motion.nodes if motion.has_edge(n, n)}
    if stay:
        for n in list(motion.nodes):
            motion.add_edge(n, n, weight=0)  # as MotionFts.add_un_edges does
    motion.graph["initial"] = {req["start"]}
    model = MotActModel(motion, ActionModel({}))
    with contextlib.redirect_stdout(io.StringIO()):  # P_MAS_TG prints as it goes
        t0 = time.perf_counter()
        planner = ltl_planner(model, req["formula"], None)
        product = planner.product
        product.graph["ts"].build_full()
        product.build_full()
        if not stay:  # MotActModel adds a free stay at every region: take those out
            product.remove_edges_from(
                [(x, y) for x, y in product.edges if x[0] == y[0] and x[0][0] not in loops]
            )
        run, search_seconds = dijkstra_plan_networkX(product, req["beta"])
        seconds = time.perf_counter() - t0
    sizes = {
        "buchi_states": product.graph["buchi"].number_of_nodes(),
        "product_states": product.number_of_nodes(),
        "product_edges": product.number_of_edges(),
    }
    res: dict[str, Any]
    if run is None:
        res = dict(prefix=[], suffix=[], prefix_cost=None, suffix_cost=None, cost=None)
        res.update(raw_prefix=[], raw_suffix=[], search_seconds=None)
    else:
        line = [ts[0] for ts in run.line]
        loop = [ts[0] for ts in run.loop]
        suffix = loop[:1] if len(run.suffix) == 2 and run.suffix[0] == run.suffix[1] else loop
        res = dict(
            prefix=line[:-1],
            suffix=suffix,
            prefix_cost=run.precost,
            suffix_cost=run.sufcost,
            cost=run.totalcost,
            raw_prefix=line,
            raw_suffix=loop,
            search_seconds=search_seconds,
        )
    res.update(sizes, seconds=seconds)
    print("PMAS_TG_RESULT " + json.dumps(res))
    return 0


# Command line -----------------------------------------------------------------------

#: The demo: a 2 × 3 grid of rooms, unit moves, p1 at a1, p2 at b3.
DEMO_REGIONS = [
    ("a1", (0.0, 0.0), ["p1"]),
    ("a2", (1.0, 0.0), []),
    ("a3", (2.0, 0.0), ["p3"]),
    ("b1", (0.0, 1.0), []),
    ("b2", (1.0, 1.0), ["p3"]),
    ("b3", (2.0, 1.0), ["p2"]),
]
DEMO_EDGES = [
    ("a1", "a2", 1.0), ("a2", "a3", 1.0), ("b1", "b2", 1.0), ("b2", "b3", 1.0),
    ("a1", "b1", 1.0), ("a2", "b2", 1.0), ("a3", "b3", 1.0),
]  # fmt: skip


def _run_cases(path: str, out: str | None, timeout: float) -> int:
    data = json.loads(Path(path).read_text())
    results = []
    for case in data["cases"]:
        for formula in case.get("formulas") or [case["formula"]]:
            r = run_pmas_tg(
                case["regions"],
                case["edges"],
                formula,
                case["start"],
                beta=case.get("beta", 1.0),
                stay=case.get("stay", True),
                timeout=timeout,
            )
            row = {"case": case.get("id"), "formula": formula, "timeout": r is None}
            if r is not None:
                row.update({k: (None if v == math.inf else v) for k, v in r.items()})
                row["status"] = "plan" if r["suffix"] else "no plan"
            else:
                row["status"] = f"timeout ({timeout:g} s)"
            results.append(row)
            cost = row.get("cost")
            print(
                f"{row['case']!s:>8}  {formula:<28} {row['status']:<14}"
                + (f" cost {cost:9.3f}  {row['seconds']:7.3f} s" if cost is not None else "")
            )
    if out:
        Path(out).write_text(json.dumps({**data, "results": results}, indent=1) + "\n")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    args = list(sys.argv[1:] if argv is None else argv)
    if args == ["--worker"]:
        return _worker()
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cases", help="a JSON file of cases to run (see the module doc)")
    ap.add_argument("--out", help="where to write the cases with their results (JSON)")
    ap.add_argument("--timeout", type=float, default=60.0, help="seconds per run (60)")
    ns = ap.parse_args(args)
    reason = unavailable_reason()
    if reason:
        print(f"skipped: P_MAS_TG is not available: {reason}")
        return 0
    try:
        if ns.cases:
            return _run_cases(ns.cases, ns.out, ns.timeout)
        formula = "GF p1 & GF p2"
        r = plan_with_pmas_tg(DEMO_REGIONS, DEMO_EDGES, formula, "b1", timeout=ns.timeout)
    except RivalUnavailable as e:
        print(f"skipped: P_MAS_TG cannot run: {e}")
        return 0
    print(f"P_MAS_TG on the 2 x 3 demo grid, from b1, task {formula!r}, beta 1:")
    if r is None:
        print(f"  timed out after {ns.timeout:g} s")
    else:
        print(f"  prefix {' '.join(r.prefix) or '(empty)'}  suffix {' '.join(r.suffix)}")
        print(
            f"  prefix cost {r.prefix_cost:g}, suffix cost {r.suffix_cost:g}, "
            f"cost {r.cost:g}, {r.seconds:.3f} s"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
