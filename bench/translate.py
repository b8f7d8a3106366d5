"""Benchmark of the LTL translator: automaton sizes and in-process translation times.

Families:

* ``paper``: the seed paper's four task patterns (reachability while avoiding,
  sequence, coverage, recurrence; §3.1) over n = 1..8 events, in both alphabets;
* ``dwyer``: Dwyer, Avrunin, Corbett's 55 specification patterns (ICSE 1999);
* ``eh``: Etessami & Holzmann's 12 formulas (CONCUR 2000);
* ``sb``: Somenzi & Bloem's 27 formulas (CAV 2000);
* ``menghi``: Menghi et al.'s 22 robotic mission patterns (IEEE TSE 2019) from the
  pattern library, lists of 3 locations and counts of 3, in both alphabets (the
  event alphabet has one more event, ``idle``, so that "not l1" can happen);

the classic three from ``bench/families/*.ltl``, in the propositional alphabet.

The output is made of sections (``--section NAME``, repeatable; default all), each
one function of :data:`SECTIONS`:

* ``spot``: the classic families against Spot 2.12 (``bench/reference/``): per
  family ltlkit's BA and TGBA state totals beside Spot's, how many formulas have a
  BA above / equal to / below Spot's, how many BAs are deterministic (ltlkit's and
  Spot's), and the formulas with the largest excess over Spot;
* ``random``: two sets of 1,000 random formulas against Spot 2.12
  (``bench/spot_random.py``): per set and kind (TGBA, BA) ltlkit's state total
  beside Spot's, how many formulas are above / equal to / below Spot's, how many
  more than 2 states above, and the ``--top`` worst formulas with both sizes
  (``--limit N`` for the first N formulas of each set, ``--dump FILE`` for a table
  of every formula's sizes);
* ``labels``: truth-table labels against BDD labels: microseconds per
  operation by number of atoms, the classic families translated in each backend,
  and the times of the issue's many-atom formulas;
* ``atoms``: conjunctions over disjoint atoms, 8 to 32 of them (``bench/atoms.py``):
  size, CPU time and peak memory of each TGBA and BA, one process each;
* ``tables``: for each formula of each family, TGBA states, edges and acceptance
  sets, state-based BA states and edges, and the best-of-``--repeat`` time of each
  translation in milliseconds; then the totals and medians per family, and the
  issue's targets (median under 20 ms on the classic families, every paper pattern
  with 8 events under 1 s), reported, never asserted.

Run ``python bench/translate.py`` (``--quick`` for a short run, ``--family NAME``
for one family of the tables, ``--section spot`` for the comparison only).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from spot_random import RANDOM_SETS, read_random  # noqa: E402
from spot_sizes import Compared, Reference, read_reference  # noqa: E402

from ltlkit.errors import LtlkitError  # noqa: E402
from ltlkit.ltl.formula import Formula  # noqa: E402
from ltlkit.ltl.parser import parse_many  # noqa: E402
from ltlkit.ltl.printer import to_spot  # noqa: E402
from ltlkit.patterns.library import load_library  # noqa: E402
from ltlkit.patterns.paper import coverage, reach_avoid, recurrence, sequence  # noqa: E402

FAMILY_DIR = Path(__file__).resolve().parent / "families"
CLASSIC = ("dwyer", "eh", "sb")
PAPER_PATTERNS: dict[str, Callable[[list[str]], Formula]] = {
    "reach_avoid": lambda ev: reach_avoid(ev[:-1], ev[-1]),
    "sequence": sequence,
    "coverage": coverage,
    "recurrence": recurrence,
}
TIME_TARGET_MS = 20.0
PAPER_TARGET_MS = 1000.0


@dataclass(frozen=True)
class Case:
    """One formula to translate, in one alphabet."""

    label: str
    formula: Formula
    alphabet: str
    size: int = 0  # the n of a paper pattern, 0 for the classic families
    events: tuple[str, ...] | None = None  # the alphabet's names; None: the atoms


@dataclass(frozen=True)
class Row:
    """The measurements of one case (``error`` set when the translation failed)."""

    case: Case
    tgba: tuple[int, int, int] = (0, 0, 0)
    ba: tuple[int, int] = (0, 0)
    tgba_ms: float = 0.0
    ba_ms: float = 0.0
    error: str | None = None


def paper_cases(max_n: int) -> list[Case]:
    """The seed paper's four patterns over e1..en, n = 1..max_n, in both alphabets."""
    cases = []
    for name, build in PAPER_PATTERNS.items():
        for alphabet in ("propositional", "events"):
            for n in range(1, max_n + 1):
                f = build([f"e{i}" for i in range(1, n + 1)])
                cases.append(Case(f"{name}({n})", f, alphabet, n))
    return cases


def menghi_cases() -> list[Case]:
    """Menghi et al.'s 22 patterns with 3 locations (counts of 3), in both alphabets."""
    cases: list[Case] = []
    for alphabet in ("propositional", "events"):
        for p in load_library().values():
            if p.family == "paper":
                continue
            f = p.example(3)
            events = (*f.atoms(), "idle") if alphabet == "events" else None
            cases.append(Case(p.name[:16], f, alphabet, 3, events))
    return cases


def family_cases(family: str, limit: int | None) -> list[Case]:
    """The formulas of ``bench/families/<family>.ltl`` (a bad line is reported, skipped)."""
    path = FAMILY_DIR / f"{family}.ltl"
    cases: list[Case] = []
    for line, result in parse_many(path.read_text(encoding="utf-8"), source=str(path)):
        if isinstance(result, Formula):
            cases.append(Case(f"{family}#{len(cases) + 1}", result, "propositional"))
        else:
            print(f"warning: {path.name}:{line} does not parse: {result}", file=sys.stderr)
    return cases[:limit] if limit else cases


def best_time(run: Callable[[], object], repeat: int) -> tuple[object, float]:
    """The result of ``run()`` and its best wall-clock time over ``repeat`` runs, in ms."""
    best = float("inf")
    result: object = None
    for _ in range(repeat):
        start = time.perf_counter()
        result = run()
        best = min(best, (time.perf_counter() - start) * 1000.0)
    return result, best


def measure(case: Case, translate: Callable[..., object], repeat: int) -> Row:
    """Translate ``case`` to a TGBA and to a BA, timing each."""
    try:
        tgba, tgba_ms = best_time(
            lambda: translate(
                case.formula, alphabet=case.alphabet, kind="tgba", events=case.events
            ),
            repeat,
        )
        ba, ba_ms = best_time(
            lambda: translate(case.formula, alphabet=case.alphabet, kind="ba", events=case.events),
            repeat,
        )
    except (LtlkitError, RecursionError, MemoryError) as exc:
        return Row(case, error=f"{type(exc).__name__}: {exc}".splitlines()[0])
    return Row(
        case,
        tgba=(tgba.num_states, len(tgba.edges), tgba.num_sets),  # type: ignore[attr-defined]
        ba=(ba.num_states, len(ba.edges)),  # type: ignore[attr-defined]
        tgba_ms=tgba_ms,
        ba_ms=ba_ms,
    )


def _short(text: str, width: int) -> str:
    return text if len(text) <= width else text[: width - 1] + "…"


def print_table(title: str, rows: Sequence[Row], width: int) -> None:
    """One family: a line per formula, then totals and medians."""
    print(f"\n== {title} ({len(rows)} formulas)")
    head = f"{'case':<16} {'formula':<{width}} {'alph':<5} {'TGBA st':>7} {'edges':>6} "
    head += f"{'sets':>4} {'BA st':>6} {'edges':>6} {'tgba ms':>8} {'ba ms':>8}"
    print(head)
    print("-" * len(head))
    for r in rows:
        text = _short(to_spot(r.case.formula), width)
        alph = "prop" if r.case.alphabet == "propositional" else "ev"
        line = f"{r.case.label:<16} {text:<{width}} {alph:<5} "
        if r.error:
            print(line + f"error: {_short(r.error, 60)}")
            continue
        line += f"{r.tgba[0]:>7} {r.tgba[1]:>6} {r.tgba[2]:>4} {r.ba[0]:>6} {r.ba[1]:>6} "
        print(line + f"{r.tgba_ms:>8.2f} {r.ba_ms:>8.2f}")
    good = [r for r in rows if not r.error]
    print("-" * len(head))
    if not good:
        print("no translation succeeded")
        return
    totals = [sum(r.tgba[i] for r in good) for i in range(3)] + [
        sum(r.ba[i] for r in good) for i in range(2)
    ]
    t_ms = [r.tgba_ms for r in good]
    b_ms = [r.ba_ms for r in good]
    print(
        f"{'total':<16} {'':<{width}} {'':<5} {totals[0]:>7} {totals[1]:>6} {totals[2]:>4} "
        f"{totals[3]:>6} {totals[4]:>6} {sum(t_ms):>8.1f} {sum(b_ms):>8.1f}"
    )
    med = [statistics.median(r.tgba[i] for r in good) for i in range(3)]
    med += [statistics.median(r.ba[i] for r in good) for i in range(2)]
    print(
        f"{'median':<16} {'':<{width}} {'':<5} {med[0]:>7g} {med[1]:>6g} {med[2]:>4g} "
        f"{med[3]:>6g} {med[4]:>6g} {statistics.median(t_ms):>8.2f} "
        f"{statistics.median(b_ms):>8.2f}"
    )
    failed = len(rows) - len(good)
    if failed:
        print(f"{failed} translation(s) failed")


def print_targets(results: dict[str, list[Row]], max_n: int) -> None:
    """The issue's targets, as measured (not asserted)."""
    print("\n== targets (reported, not asserted)")
    classic = [r for fam in CLASSIC for r in results.get(fam, []) if not r.error]
    if classic:
        med = statistics.median(r.tgba_ms for r in classic)
        med_ba = statistics.median(r.ba_ms for r in classic)
        verdict = "met" if med < TIME_TARGET_MS else "NOT met"
        print(
            f"median translation time on the classic families ({len(classic)} formulas): "
            f"TGBA {med:.2f} ms, BA {med_ba:.2f} ms (target < {TIME_TARGET_MS:g} ms: {verdict})"
        )
    paper = [r for r in results.get("paper", []) if r.case.size == max_n]
    if paper:
        if any(r.error for r in paper):
            print(f"paper patterns with {max_n} events: some failed")
        worst = max(paper, key=lambda r: max(r.tgba_ms, r.ba_ms))
        slowest = max(worst.tgba_ms, worst.ba_ms)
        verdict = "met" if slowest < PAPER_TARGET_MS and max_n == 8 else (
            "NOT met" if slowest >= PAPER_TARGET_MS else "n/a (run without --quick)")
        print(
            f"slowest paper pattern with {max_n} events: {worst.case.label} "
            f"({worst.case.alphabet}) {slowest:.1f} ms (target at n = 8: < "
            f"{PAPER_TARGET_MS:g} ms: {verdict})"
        )
    sizes = {"GFa & GFb": "1-state TGBA, 3-state BA", "F(a & F(b & Fc))": "4 states",
             "Fa & Fb & Fc": "8 states"}
    print("reference sizes from the issue (state-based BA unless said):")
    from ltlkit.ltl.parser import parse

    for text, want in sizes.items():
        row = measure(Case(text, parse(text), "propositional"), _translator(), 1)
        got = "error" if row.error else f"TGBA {row.tgba[0]} states, BA {row.ba[0]} states"
        print(f"  {text:<18} want {want:<26} got {got}")


def _translator() -> Callable[..., object]:
    try:
        from ltlkit.translation.translator import translate
    except ImportError as exc:
        print(
            f"bench/translate.py: cannot import ltlkit.translation.translator.translate ({exc}); "
            "the translator is not installed in this tree yet",
            file=sys.stderr,
        )
        raise SystemExit(2) from None
    return translate


def compare_family(family: str, refs: Sequence[Reference]) -> list[Compared]:
    """Translate every formula of ``family`` to a TGBA and a BA, beside its reference row."""
    translate = _translator()
    cases = family_cases(family, None)
    if len(cases) != len(refs):
        raise SystemExit(
            f"bench/translate.py: {family} has {len(cases)} formulas, the reference {len(refs)}"
        )
    out = []
    for case, ref in zip(cases, refs, strict=True):
        tgba = translate(case.formula, kind="tgba")
        ba = translate(case.formula, kind="ba")
        out.append(
            Compared(
                family, case.formula, ref, ba.num_states,  # type: ignore[attr-defined]
                ba.is_deterministic, tgba.num_states, tgba.num_sets,  # type: ignore[attr-defined]
            )
        )
    return out


def section_spot(args: argparse.Namespace) -> None:
    """The classic families against Spot 2.12: totals, above/equal/below, determinism."""
    refs = read_reference()
    rows: list[Compared] = []
    print("\n== sizes against Spot 2.12 (ltl2tgba -B for the BA, ltl2tgba for the TGBA)")
    head = (
        f"{'family':<8} {'n':>3} {'BA':>5} {'Spot':>5} {'TGBA':>5} {'Spot':>5} "
        f"{'above':>5} {'equal':>5} {'below':>5} {'>+1':>4} {'det':>4} {'Spot':>5}"
    )
    print(head)
    print("-" * len(head))

    def line(name: str, group: Sequence[Compared]) -> None:
        ba = sum(c.ba_states for c in group)
        tgba = sum(c.tgba_states for c in group)
        above = sum(c.excess[0] > 0 for c in group)
        equal = sum(c.excess[0] == 0 for c in group)
        below = sum(c.excess[0] < 0 for c in group)
        over1 = sum(c.excess[0] > 1 for c in group)
        det = sum(c.ba_deterministic for c in group)
        print(
            f"{name:<8} {len(group):>3} {ba:>5} {sum(c.ref.ba_states for c in group):>5} "
            f"{tgba:>5} {sum(c.ref.tgba_states for c in group):>5} {above:>5} {equal:>5} "
            f"{below:>5} {over1:>4} {det:>4} {sum(c.ref.ba_deterministic for c in group):>5}"
        )

    for family in CLASSIC:
        group = compare_family(family, refs[family])
        rows += group
        line(family, group)
    print("-" * len(head))
    line("total", rows)
    print("(BA, TGBA: states; above/equal/below: formulas whose BA has more/as many/fewer "
          "states than Spot's; >+1: more than one state above; det: deterministic BAs)")
    worst = sorted(rows, key=lambda c: (-c.excess[0], -c.excess[1]))[: args.top]
    print(f"\n{len(worst)} largest excesses over Spot (BA states, then TGBA states)")
    head = f"{'family':<6} {'BA':>7} {'TGBA':>7} {'sets':>5} {'det':>5}  formula"
    print(head)
    print("-" * len(head))
    for c in worst:
        det = ("y" if c.ba_deterministic else "n") + "/" + ("y" if c.ref.ba_deterministic else "n")
        print(
            f"{c.family:<6} {c.ba_states:>3}/{c.ref.ba_states:<3} "
            f"{c.tgba_states:>3}/{c.ref.tgba_states:<3} {c.tgba_sets:>2}/{c.ref.tgba_sets:<2} "
            f"{det:>5}  {_short(to_spot(c.formula), args.width + 30)}"
        )
    print("(ltlkit/Spot)")


def section_random(args: argparse.Namespace) -> None:
    """Two sets of random formulas against Spot 2.12: totals, above/equal/below, worst."""
    from ltlkit.ltl.parser import parse

    translate = _translator()
    dump = open(args.dump, "w", encoding="utf-8") if args.dump else None  # noqa: SIM115
    print("\n== random formulas against Spot 2.12 (ltl2tgba, ltl2tgba -B)")
    for name, path in RANDOM_SETS.items():
        refs = read_random(path)[: args.limit]
        rows = []
        started = time.process_time()
        for ref in refs:
            formula = parse(ref.formula)
            tgba = translate(formula, kind="tgba")
            ba = translate(formula, kind="ba")
            rows.append((ref, tgba.num_states, ba.num_states))  # type: ignore[attr-defined]
            if dump:
                dump.write(
                    f"{name}\t{ref.formula}\t{rows[-1][1]}\t{ref.tgba_states}\t"
                    f"{rows[-1][2]}\t{ref.ba_states}\n"
                )
        cpu = time.process_time() - started
        print(f"\n{name}: {len(rows)} formulas ({path.name}), {cpu:.1f} s CPU")
        head = (f"{'kind':<5} {'ltlkit':>7} {'Spot':>7} {'above':>6} {'equal':>6} "
                f"{'below':>6} {'>+2':>5}")
        print(head)
        print("-" * len(head))
        for kind, col in (("TGBA", 1), ("BA", 2)):
            diff = [r[col] - (r[0].tgba_states if col == 1 else r[0].ba_states) for r in rows]
            mine = sum(r[col] for r in rows)
            print(
                f"{kind:<5} {mine:>7,} {mine - sum(diff):>7,} {sum(d > 0 for d in diff):>6} "
                f"{sum(d == 0 for d in diff):>6} {sum(d < 0 for d in diff):>6} "
                f"{sum(d > 2 for d in diff):>5}"
            )
        worst = sorted(
            rows, key=lambda r: (-(r[1] - r[0].tgba_states), -(r[2] - r[0].ba_states))
        )[: args.top]
        print(f"{len(worst)} worst formulas (TGBA states, then BA states; ltlkit/Spot)")
        for ref, tgba_states, ba_states in worst:
            print(
                f"  TGBA {tgba_states:>3}/{ref.tgba_states:<3} BA {ba_states:>3}/"
                f"{ref.ba_states:<3} {_short(ref.formula, args.width + 40)}"
            )
    if dump:
        dump.close()


def section_tables(args: argparse.Namespace) -> None:
    """Per-formula sizes and translation times of every family, and the time targets."""
    translate = _translator()
    families = args.family or ["paper", *CLASSIC, "menghi"]
    repeat = 1 if args.quick else max(1, args.repeat)
    max_n = 4 if args.quick else 8
    limit = 10 if args.quick else None
    results: dict[str, list[Row]] = {}
    for family in families:
        if family == "paper":
            cases = paper_cases(max_n)
        elif family == "menghi":
            cases = menghi_cases()
        else:
            cases = family_cases(family, limit)
        results[family] = [measure(c, translate, repeat) for c in cases]
        title = {
            "paper": f"seed paper's task patterns, n = 1..{max_n}, both alphabets",
            "dwyer": "Dwyer et al. specification patterns",
            "eh": "Etessami & Holzmann",
            "sb": "Somenzi & Bloem",
            "menghi": "Menghi et al. mission patterns, 3 locations, both alphabets",
        }[family]
        print_table(title, results[family], args.width)
    print_targets(results, max_n)
    print(f"(best of {repeat})")


def section_startup(args: argparse.Namespace) -> None:
    """Startup of the command and throughput of one ``translate -F`` process
    (``bench/startup.py``; targets 0.25 s and 5 s per 1,000 formulas)."""
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    import startup

    print()
    startup.report(runs=5 if args.quick else 21, count=200 if args.quick else 1000)


def _per_op_us(run: Callable[[], object], number: int) -> float:
    """Best of 3 of the mean time of ``run`` in microseconds."""
    import timeit

    return min(timeit.repeat(run, number=number, repeat=3)) / number * 1e6


def _label_ops(k: int, symbolic: bool, number: int) -> tuple[float, float, float]:
    """µs per conjunction, per implication test and per cover (ISOP) of labels of a few
    literals over ``k`` atoms, in one backend."""
    from ltlkit.automata.alphabet import Propositional

    sigma = Propositional(tuple(f"p{i}" for i in range(k)), symbolic_labels=symbolic)
    a, b, c = sigma.atom("p0"), sigma.atom(f"p{k - 1}"), sigma.atom(f"p{k // 2}")
    x = sigma.disj(sigma.diff(a, b), c)
    y = sigma.disj(b, sigma.conj(c, a))
    return (
        _per_op_us(lambda: sigma.conj(x, y), number),
        _per_op_us(lambda: sigma.implies(x, y), number),
        _per_op_us(lambda: sigma.cubes(sigma.xor(x, y)), max(1, number // 100)),
    )


def section_labels(args: argparse.Namespace) -> None:
    """Truth tables against BDDs: the cost of label operations per
    number of atoms, the translation of the classic families in each backend, and the
    issue's three formulas (target: 1 s each, as a TGBA and as a BA)."""
    from ltlkit.automata.alphabet import MAX_TABLE_ATOMS, TABLE_ATOMS
    from ltlkit.translation.translator import translate

    number = 2000 if args.quick else 20000
    print("\n== labels: truth tables (int, 2**k bits) against BDDs (dd, pure Python)")
    head = (f"{'atoms':>5} {'and':>8} {'implies':>8} {'cover':>8}   "
            f"{'and':>8} {'implies':>8} {'cover':>8}")
    print(f"{'':>5} {'truth tables, µs':^26}   {'BDDs, µs':^26}")
    print(head)
    print("-" * len(head))
    for k in (4, 8, 12, 14, 16, 20, 30, 500):
        cells = []
        for symbolic in (False, True):
            if not symbolic and k > MAX_TABLE_ATOMS:
                cells.append(f"{'-':>8} {'-':>8} {'-':>8}")
                continue
            op_and, op_imp, op_cover = _label_ops(k, symbolic, number)
            cells.append(f"{op_and:8.3f} {op_imp:8.3f} {op_cover:8.1f}")
        print(f"{k:>5} {cells[0]}   {cells[1]}")
    print(f"(default: truth tables up to {TABLE_ATOMS} atoms, BDDs above; tables can be "
          f"forced up to {MAX_TABLE_ATOMS})")

    print("\ntranslating the classic families (TGBA and BA of each formula), one backend each,")
    print("after one warm-up run of each (the simplifier's caches filled)")
    formulas = [c.formula for f in CLASSIC for c in family_cases(f, 10 if args.quick else None)]

    def families(symbolic: bool) -> int:
        states = 0
        for f in formulas:
            for kind in ("tgba", "ba"):
                aut = translate(f, kind=kind, symbolic_labels=symbolic)
                states += aut.num_states
        return states

    for symbolic in (False, True):
        families(symbolic)
    for symbolic in (False, True):
        states, ms = best_time(lambda symbolic=symbolic: families(symbolic), 1 if args.quick else 3)
        name = "BDDs" if symbolic else "truth tables"
        print(f"  {name:<13} {ms / 1000:7.2f} s  ({states} states in all)")

    print("\nmany atoms: best of 3, in process (the CLI adds its start-up, ~0.2 s)")
    head = f"{'formula':<34} {'atoms':>5} {'TGBA':>10} {'s':>7} {'BA':>10} {'s':>7}"
    print(head)
    print("-" * len(head))
    cases = [
        ("GFp0 & … & GFp11", " & ".join(f"GFp{i}" for i in range(12))),
        ("GFp0 & … & GFp29", " & ".join(f"GFp{i}" for i in range(30))),
        ("p0 | … | p29", " | ".join(f"p{i}" for i in range(30))),
        ("p0 & … & p499", " & ".join(f"p{i}" for i in range(500))),
    ]
    for label, text in cases:
        cells = []
        atoms = 0
        for kind in ("tgba", "ba"):
            def run(kind: str = kind, text: str = text) -> object:
                return translate(text, kind=kind)  # type: ignore[arg-type]

            try:
                aut, ms = best_time(run, 1 if args.quick else 3)
            except LtlkitError as exc:
                cells.append(f"{'error':>10} {str(exc)[:7]:>7}")
                continue
            atoms = len(aut.alphabet.names)  # type: ignore[attr-defined]
            size = f"{aut.num_states}st/{len(aut.edges)}e"  # type: ignore[attr-defined]
            cells.append(f"{size:>10} {ms / 1000:7.3f}")
        print(f"{label:<34} {atoms:>5} {cells[0]} {cells[1]}")


def section_atoms(args: argparse.Namespace) -> None:
    """Conjunctions over disjoint atoms, 8 to 32 of them (``bench/atoms.py``): states,
    edges, CPU time and peak memory of each TGBA and BA, one process each."""
    from atoms import report

    report([8, 16, 24] if args.quick else [8, 12, 16, 20, 24, 32], ["tgba", "ba"])


#: The sections of the report, in the order they are printed.
SECTIONS: dict[str, Callable[[argparse.Namespace], None]] = {
    "spot": section_spot,
    "random": section_random,
    "startup": section_startup,
    "tables": section_tables,
    "labels": section_labels,
    "atoms": section_atoms,
}


def main(argv: Sequence[str] | None = None) -> int:
    """Run the benchmark and print the sections."""
    parser = argparse.ArgumentParser(
        description="Translate the benchmark families; compare with Spot; print sizes and times."
    )
    parser.add_argument(
        "--section", action="append", choices=tuple(SECTIONS),
        help="only this section (repeatable; default: all)",
    )
    parser.add_argument(
        "--family", action="append", choices=("paper", *CLASSIC, "menghi"),
        help="only this family in the tables (repeatable; default: all)",
    )
    parser.add_argument("--quick", action="store_true",
                        help="tables: n = 1..4 events, the first 10 formulas of each family, "
                             "one run each")
    parser.add_argument("--repeat", type=int, default=3, help="best of this many runs (default 3)")
    parser.add_argument("--width", type=int, default=44, help="formula column width")
    parser.add_argument("--top", type=int, default=10,
                        help="how many of the largest excesses over Spot to list (default 10)")
    parser.add_argument("--limit", type=int, default=None,
                        help="random: only the first N formulas of each set")
    parser.add_argument("--dump", default=None,
                        help="random: write every formula's sizes (TSV) to this file")
    args = parser.parse_args(argv)
    started = time.perf_counter()
    for name in args.section or SECTIONS:
        SECTIONS[name](args)
    print(f"\nwhole run {time.perf_counter() - started:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
