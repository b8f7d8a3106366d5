"""ltlkit's automata checked against Spot's, formula by formula: an independent oracle.

    python bench/spot_crosscheck.py --spot DIR [--kind tgba|ba] [--events] [--sets NAME,...]
        [--limit N] [--timeout S] [--check-timeout S] [--workers K] [--list N]

``DIR`` holds Spot's ``randltl``, ``ltl2tgba`` and ``autfilt`` (a rival built on
the same machine, never a dependency).  For each set of random formulas
(:data:`SETS`: ``randltl`` of its seed, atoms and sizes, every operator) ltlkit
translates every formula in this process; Spot's ``ltl2tgba`` translates each one
in a process of its own (``-B`` for ``--kind ba``), and Spot's ``autfilt
--equivalent-to`` decides whether the two automata accept the same words.  When
Spot's translation passes ``--timeout`` seconds, its translation without
simulations (``-x simul=0``) is the reference instead; a check that passes
``--check-timeout`` seconds is counted as unchecked, never as agreeing.  With
``--events`` ltlkit translates over single events (``--alphabet events``: one
atom holds at each step), and Spot translates the formula conjoined with
``G`` of "exactly one atom holds"; ltlkit's HOA labels spell the one event out,
so the two automata are over the same words.

When the two differ, a word that one accepts and the other rejects (Spot's
``autfilt --complement`` and ``--product``, ``%w``) is judged on the formula by
Spot's ``ltlfilt --accept-word``, which says whose automaton is wrong.

Printed per set: the formulas, how many automata are equivalent to Spot's, how
many differ (each listed with its formula, the word and whose automaton is
wrong on it: ltlkit's must never be), how many were
left unchecked and why, the state totals of both tools over the formulas both
translated in time, how many of ltlkit's are above / equal to / below Spot's and
more than 2 states above, ltlkit's CPU time in process and Spot's summed over its
processes, then the ``--list`` largest excesses.  It prints; it never asserts.
See ``docs/translator.md`` ("Measuring").
"""

from __future__ import annotations

import argparse
import re
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from ltlkit.formats.hoa import to_hoa  # noqa: E402
from ltlkit.translation.translator import translate  # noqa: E402


@dataclass(frozen=True)
class RandomSet:
    """Arguments of Spot's ``randltl`` for one set of formulas."""

    name: str
    count: int
    atoms: int
    sizes: str
    seed: int


#: The sets, none of them one of the reference sets of ``bench/translate.py``.
SETS = {
    s.name: s
    for s in (
        RandomSet("4ap-15..35", 2000, 4, "15..35", 7777),
        RandomSet("6ap-20..40", 1000, 6, "20..40", 8888),
    )
}

_STATES = re.compile(r"^States: (\d+)$", re.MULTILINE)


@dataclass
class Outcome:
    """One formula's comparison."""

    formula: str
    ours: int
    spot: int | None = None  # None: no reference automaton in time
    verdict: str = "unchecked"  # equivalent, DIFFER, unchecked
    why: str = ""
    spot_seconds: float = 0.0


def _run(argv: list[str], timeout: float) -> subprocess.CompletedProcess[str] | None:
    try:
        return subprocess.run(argv, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None


def one_event(formula: str, events: list[str]) -> str:
    """``formula`` conjoined with ``G`` of "exactly one of ``events`` holds" (Spot's text)."""
    cubes = " | ".join(
        "(" + " & ".join(f'"{a}"' if a == b else f'!"{a}"' for a in events) + ")"
        for b in events
    )
    return f"({formula}) & G({cubes})"


def _aps(hoa: str) -> list[str]:
    """The atomic propositions of an HOA automaton, in order."""
    line = next(x for x in hoa.splitlines() if x.startswith("AP:"))
    return re.findall(r'"((?:[^"\\]|\\.)*)"', line)


def _spot_automaton(spot: Path, formula: str, kind: str, timeout: float) -> tuple[str, str, float]:
    """Spot's automaton (HOA text, or '' and why not) and the seconds it took."""
    kind_flag = ["-B"] if kind == "ba" else []
    start = time.perf_counter()
    done = _run([str(spot / "ltl2tgba"), *kind_flag, "-f", formula], timeout)
    if done is not None and done.returncode == 0 and done.stdout.strip():
        return done.stdout, "", time.perf_counter() - start
    plain = _run([str(spot / "ltl2tgba"), *kind_flag, "-x", "simul=0", "-f", formula], timeout)
    took = time.perf_counter() - start
    if plain is not None and plain.returncode == 0 and plain.stdout.strip():
        return plain.stdout, "Spot's default passed the timeout: checked against -x simul=0", took
    return "", "Spot gave no automaton in time", took


def _compare(
    spot: Path, folder: Path, index: int, formula: str, ours_hoa: str, kind: str,
    timeouts: tuple[float, float], events: bool,
) -> Outcome:
    ours = int(_STATES.search(ours_hoa).group(1))  # type: ignore[union-attr]
    timeout, check_timeout = timeouts
    spot_formula = one_event(formula, _aps(ours_hoa)) if events else formula
    reference, why, seconds = _spot_automaton(spot, spot_formula, kind, timeout)
    out = Outcome(formula, ours, why=why, spot_seconds=seconds)
    if not reference:
        return out
    if not why:  # else the states of Spot's default are unknown: out of the totals
        out.spot = int(_STATES.search(reference).group(1))  # type: ignore[union-attr]
    ours_file, spot_file = folder / f"{index}-ltlkit.hoa", folder / f"{index}-spot.hoa"
    ours_file.write_text(ours_hoa)
    spot_file.write_text(reference)
    check = _run(
        [str(spot / "autfilt"), str(ours_file), f"--equivalent-to={spot_file}", "--stats=%s"],
        check_timeout,
    )
    if check is None:
        out.why = "the equivalence check passed the timeout"
    elif check.returncode not in (0, 1):
        out.why = f"autfilt failed: {check.stderr.strip()[:200]}"
    elif check.stdout.strip():
        out.verdict = "equivalent"
    else:
        out.verdict = "DIFFER"
        out.why = _who_is_wrong(spot, ours_file, spot_file, spot_formula, check_timeout)
    return out


def _who_is_wrong(spot: Path, ours: Path, theirs: Path, formula: str, timeout: float) -> str:
    """A word accepted by one automaton of a disagreement and not by the other, and
    which one is wrong on it: the formula's verdict on the word is Spot's
    ``ltlfilt --accept-word``, which works on the formula, not on an automaton."""
    complement = ours.with_name(ours.stem + "-complement.hoa")
    for one, other, name, other_name in (
        (ours, theirs, "ltlkit", "Spot"),
        (theirs, ours, "Spot", "ltlkit"),
    ):
        made = _run([str(spot / "autfilt"), "--complement", str(other)], timeout)
        if made is None or made.returncode != 0:
            return "no word found (complement failed)"
        complement.write_text(made.stdout)
        found = _run(
            [str(spot / "autfilt"), str(one), f"--product={complement}", "--stats=%w"],
            timeout,
        )
        word = found.stdout.strip() if found is not None else ""
        if word:
            judged = _run(
                [str(spot / "ltlfilt"), "-f", formula, f"--accept-word={word}"], timeout
            )
            if judged is None:
                return f"{name}'s automaton alone accepts {word}; not judged in time"
            wrong = other_name if judged.stdout.strip() else name  # the formula holds?
            return f"{name}'s automaton alone accepts {word}: {wrong}'s is wrong"
    return "no word found"


def cross_check(
    spot: Path, rset: RandomSet, kind: str, limit: int | None, timeouts: tuple[float, float],
    workers: int, events: bool = False,
) -> tuple[list[Outcome], float]:
    """Every formula of ``rset`` compared; and ltlkit's CPU seconds for the translations."""
    made = subprocess.run(
        [str(spot / "randltl"), "-n", str(rset.count), str(rset.atoms),
         f"--tree-size={rset.sizes}", f"--seed={rset.seed}"],
        capture_output=True, text=True, check=True,
    )
    formulas = [line for line in made.stdout.splitlines() if line.strip()][:limit]
    start = time.process_time()
    alphabet = "events" if events else "propositional"
    ours = [
        to_hoa(translate(f, kind=kind, alphabet=alphabet))  # type: ignore[arg-type]
        for f in formulas
    ]
    cpu = time.process_time() - start
    with tempfile.TemporaryDirectory() as tmp, ThreadPoolExecutor(workers) as pool:
        outcomes = list(
            pool.map(
                lambda i: _compare(
                    spot, Path(tmp), i, formulas[i], ours[i], kind, timeouts, events
                ),
                range(len(formulas)),
            )
        )
    return outcomes, cpu


def report(name: str, outcomes: list[Outcome], cpu: float, listed: int) -> None:
    """The table of one set (see the module docstring)."""
    equivalent = sum(o.verdict == "equivalent" for o in outcomes)
    differ = [o for o in outcomes if o.verdict == "DIFFER"]
    unchecked = [o for o in outcomes if o.verdict == "unchecked"]
    sized = [o for o in outcomes if o.spot is not None]
    ours_total = sum(o.ours for o in sized)
    spot_total = sum(o.spot for o in sized)  # type: ignore[misc]
    above = sum(o.ours > o.spot for o in sized)  # type: ignore[operator]
    below = sum(o.ours < o.spot for o in sized)  # type: ignore[operator]
    over = sum(o.ours > o.spot + 2 for o in sized)  # type: ignore[operator]
    spot_seconds = sum(o.spot_seconds for o in outcomes)
    print(f"\n{name}: {len(outcomes)} formulas, {equivalent} equivalent to Spot's, "
          f"{len(differ)} differ, {len(unchecked)} unchecked")
    for o in outcomes:
        if o.why:
            print(f"  {o.verdict}: {o.why}: {o.formula}")
    print(f"  states over the {len(sized)} formulas both translated in time: ltlkit "
          f"{ours_total:,}, Spot {spot_total:,}; above / equal / below Spot's {above} / "
          f"{len(sized) - above - below} / {below}, more than 2 above {over}")
    print(f"  ltlkit {cpu:.1f} s CPU in process; Spot {spot_seconds:.1f} s over its processes "
          "(wall time, timeouts included)")
    worst = sorted(sized, key=lambda o: o.ours - o.spot, reverse=True)[:listed]  # type: ignore[operator]
    for o in worst:
        if o.ours > o.spot:  # type: ignore[operator]
            print(f"  {o.ours:>5} / {o.spot:<5} {o.formula}")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--spot", required=True, type=Path, help="folder of Spot's binaries")
    p.add_argument("--kind", choices=("tgba", "ba"), default="tgba")
    p.add_argument("--events", action="store_true", help="over single events")
    p.add_argument("--sets", default=",".join(SETS), help="comma-separated names of SETS")
    p.add_argument("--limit", type=int, default=None, help="first N formulas of each set")
    p.add_argument("--timeout", type=float, default=30.0, help="seconds per translation by Spot")
    p.add_argument("--check-timeout", type=float, default=600.0,
                   help="seconds per equivalence check (default 600)")
    p.add_argument("--workers", type=int, default=2, help="Spot processes at once")
    p.add_argument("--list", type=int, default=10, help="largest excesses listed")
    args = p.parse_args()
    for name in args.sets.split(","):
        if name not in SETS:
            p.error(f"unknown set {name!r} (sets: {', '.join(SETS)})")
    alphabet = "events" if args.events else "propositional"
    print(f"kind {args.kind}, {alphabet} alphabet; timeouts: {args.timeout:.0f} s per "
          f"translation by Spot, {args.check_timeout:.0f} s per check")
    for name in args.sets.split(","):
        outcomes, cpu = cross_check(
            args.spot, SETS[name], args.kind, args.limit, (args.timeout, args.check_timeout),
            args.workers, args.events,
        )
        report(name, outcomes, cpu, args.list)


if __name__ == "__main__":
    main()
