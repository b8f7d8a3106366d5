"""A self-check of the translator in the manner of ltlcross (Duret-Lutz, Spot).

For a formula φ the automata of φ and of ¬φ are built from scratch, and three
independent verdicts must agree:

* the product of A(φ) and A(¬φ) is empty (no word is accepted by both);
* on random lasso words u·v^ω, A(φ) accepts exactly when the LTL evaluator
  (:func:`ltlkit.ltl.semantics.satisfies`) says φ holds, and A(¬φ) exactly when it does not;
* (with ``with_never``) the Promela never claim of A(φ), read back, accepts the same words.

:func:`crosscheck` returns the list of disagreements (empty when all agree).
"""

from __future__ import annotations

import random
from collections.abc import Sequence

from ltlkit.automata.acceptance import accepts
from ltlkit.automata.alphabet import Events, Propositional
from ltlkit.automata.compose import product
from ltlkit.automata.emptiness import accepting_lasso, is_empty
from ltlkit.ltl.formula import Formula, Not
from ltlkit.ltl.semantics import Lasso, satisfies
from ltlkit.translation.translator import translate
from tests.never_reader import read_never


def random_lasso(
    rng: random.Random, letters: int, max_prefix: int = 4, max_cycle: int = 4
) -> Lasso:
    """A random word u·v^ω with |u| <= max_prefix and 1 <= |v| <= max_cycle."""
    prefix = tuple(rng.randrange(letters) for _ in range(rng.randint(0, max_prefix)))
    cycle = tuple(rng.randrange(letters) for _ in range(rng.randint(1, max_cycle)))
    return Lasso(prefix, cycle)


def crosscheck(
    f: Formula,
    alphabet: str,
    names: Sequence[str],
    *,
    words: int = 50,
    seed: int = 0,
    kinds: Sequence[str] = ("tgba", "ba"),
    with_never: bool = False,
    symbolic_labels: bool | None = None,
) -> list[str]:
    """Disagreements between the automata of ``f`` and ``!f`` and the evaluator
    (``symbolic_labels``: force BDD labels, or truth tables, on a propositional alphabet)."""
    sigma = (
        Propositional(tuple(names), symbolic_labels=symbolic_labels)
        if alphabet == "propositional"
        else Events(tuple(names))
    )
    problems: list[str] = []
    rng = random.Random(seed)
    sample = [random_lasso(rng, sigma.num_letters) for _ in range(words)]
    for kind in kinds:
        pos = translate(
            f, alphabet=alphabet, kind=kind, events=names,  # type: ignore[arg-type]
            symbolic_labels=symbolic_labels,
        )
        neg = translate(
            Not(f), alphabet=alphabet, kind=kind, events=names,  # type: ignore[arg-type]
            symbolic_labels=symbolic_labels,
        )
        both = product(pos, neg)
        if not is_empty(both):
            w = accepting_lasso(both)
            assert w is not None
            problems.append(f"{kind}: A(φ) and A(¬φ) both accept {w.text(sigma)}")
        claims = []
        if with_never and kind == "ba":
            from ltlkit.formats.never import to_never

            claims = [read_never(to_never(pos), sigma)]
        for w in sample:
            truth = satisfies(f, w, sigma)
            if accepts(pos, w) != truth:
                problems.append(f"{kind}: A(φ) {'rejects' if truth else 'accepts'} {w.text(sigma)}")
                break
            if accepts(neg, w) == truth:
                verdict = "accepts" if truth else "rejects"
                problems.append(f"{kind}: A(¬φ) {verdict} {w.text(sigma)}")
                break
            if claims and accepts(claims[0], w) != truth:
                problems.append(f"never claim {'rejects' if truth else 'accepts'} {w.text(sigma)}")
                break
    return problems
