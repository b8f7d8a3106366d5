"""The last pass of the HOA reader: one checked parse tree to an
:class:`~ltlkit.automata.automaton.Automaton`.

The passes are :mod:`ltlkit.formats._hoa_syntax` (text to parse trees),
:mod:`ltlkit.formats._hoa_check` (what the grammar cannot check: counts, indices,
duplicate header items) and this module, which
evaluates labels over the chosen alphabet, maps the acceptance condition to
generalized Büchi sets and decodes ltlkit's finite-word encoding (see
:mod:`ltlkit.formats.hoa`).  Every problem is a
:class:`~ltlkit.errors.FormatError` naming its line and column.
"""

from __future__ import annotations

from lark import Token, Tree

from ltlkit.automata.alphabet import Alphabet, Events, Label, Propositional
from ltlkit.automata.automaton import Automaton, Edge
from ltlkit.errors import LtlkitError
from ltlkit.formats._hoa_check import (
    MAX_STATES,
    STRUCTURAL_PROPERTIES,
    Raw,
    Reader,
    Semantics,
)
from ltlkit.formats._hoa_finite import decode_finite

__all__ = ["build", "MAX_STATES", "STRUCTURAL_PROPERTIES", "Semantics"]


class _Labels:
    """Evaluates label expressions to ltlkit labels, given each AP's label."""

    def __init__(self, reader: Reader, raw: Raw, atoms: list[Label], sigma: Alphabet) -> None:
        self.reader, self.raw, self.atoms, self.sigma = reader, raw, atoms, sigma
        self.alias_values: dict[str, Label] = {}
        self.pending: set[str] = set()

    def value(self, node: Tree[Token] | Token) -> Label:
        if isinstance(node, Token):
            raise AssertionError(node)
        data = node.data
        if data == "label":
            return self.value(node.children[0])  # type: ignore[arg-type]
        if data in ("or_", "and_"):
            sigma = self.sigma
            join = sigma.disj if data == "or_" else sigma.conj
            acc = sigma.false if data == "or_" else sigma.true
            while isinstance(node, Tree) and node.data == data:
                left, _, right = node.children
                acc = join(acc, self.value(right))  # type: ignore[arg-type]
                node = left  # type: ignore[assignment]
            return join(acc, self.value(node))
        if data == "not_":
            negations = 0
            while isinstance(node, Tree) and node.data == "not_":
                negations += 1
                node = node.children[1]  # type: ignore[assignment]
            v = self.value(node)
            return self.sigma.negate(v) if negations % 2 else v
        (tok,) = node.children
        assert isinstance(tok, Token)
        if data == "const":
            return self.sigma.true if tok == "t" else self.sigma.false
        if data == "ap_ref":
            i = self.reader.integer(tok, "atomic proposition", len(self.atoms))
            return self.atoms[i]
        assert data == "alias_ref"
        return self.alias(tok)

    def alias(self, tok: Token) -> Label:
        name = str(tok)
        if name in self.alias_values:
            return self.alias_values[name]
        if name not in self.raw.aliases:
            raise self.reader.fail(f"alias {name} is not defined (no 'Alias: {name} ...' line)",
                                   tok)
        if name in self.pending:
            raise self.reader.fail(f"alias {name} is defined in terms of itself", tok)
        self.pending.add(name)
        value = self.value(self.raw.aliases[name])
        self.pending.discard(name)
        self.alias_values[name] = value
        return value


# Acceptance ---------------------------------------------------------------------

_ACCEPTANCE_HELP = ("ltlkit reads t, f and conjunctions of Inf(i) (Büchi and generalized "
                    "Büchi acceptance)")


def _acceptance(reader: Reader, raw: Raw) -> tuple[int, dict[int, int]]:
    """(number of sets, HOA set index -> ltlkit set index)."""
    node = raw.acceptance
    assert node is not None
    sets: list[int] = []
    false = False
    stack = [node]
    while stack:
        n = stack.pop()
        assert isinstance(n, Tree)
        if n.data == "acc_and":
            stack.extend(c for c in n.children if isinstance(c, Tree))
        elif n.data == "acc_const":
            false |= n.children[0] == "f"
        elif n.data == "acc_or":
            raise reader.fail(f"unsupported acceptance: a disjunction ('|'); {_ACCEPTANCE_HELP}",
                              n)
        else:
            prim = n.children[0]
            assert isinstance(prim, Token)
            index = n.children[-1]
            assert isinstance(index, Token)
            if str(prim) not in ("Inf", "Fin"):
                raise reader.fail(f"unknown acceptance primitive {str(prim)!r} (HOA has Inf and "
                                  "Fin)", prim)
            if str(prim) == "Fin" or len(n.children) == 3:
                text = f"{prim}({'!' if len(n.children) == 3 else ''}{index})"
                raise reader.fail(f"unsupported acceptance {text}; {_ACCEPTANCE_HELP}", prim)
            sets.append(reader.integer(index, "acceptance set", raw.num_declared_sets))
    if false:
        return 1, {}  # one set that nothing visits: no run is accepting
    used = sorted(set(sets))
    return len(used), {s: i for i, s in enumerate(used)}


def _marks(reader: Reader, raw: Raw, toks: list[Token], set_map: dict[int, int]) -> int:
    marks = 0
    for tok in toks:
        s = reader.integer(tok, "acceptance set", raw.num_declared_sets)
        if s in set_map:
            marks |= 1 << set_map[s]
    return marks


# Assembly -----------------------------------------------------------------------


def _alphabet(reader: Reader, raw: Raw, names: list[str], events: bool) -> Alphabet:
    try:
        return Events(tuple(names)) if events else Propositional(tuple(names))
    except (LtlkitError, ValueError) as exc:
        message = str(exc)
        if events and not names:
            message = "an event automaton needs at least one atomic proposition (event)"
        raise reader.fail(message, raw.ap_line or raw.where) from None


def _atom_labels(alphabet: Alphabet) -> list[Label]:
    return [alphabet.atom(name) for name in alphabet.names]


def build(tree: Tree[Token], *, source: str | None, semantics: Semantics) -> Automaton:
    """The automaton of one ``automaton`` parse tree (see the module doc)."""
    try:
        return _build(tree, source, semantics)
    except RecursionError:
        raise Reader(source).fail("a label of this automaton is nested too deeply",
                                   tree) from None


def _build(tree: Tree[Token], source: str | None, semantics: Semantics) -> Automaton:
    reader = Reader(source)
    raw = Raw(where=tree)
    header, _, body, _ = tree.children
    assert isinstance(header, Tree) and isinstance(body, Tree)
    reader.header(header, raw)
    initial = tuple(reader.state_index(tok, raw) for tok in raw.start)
    reader.body(body, raw)
    events = raw.events if semantics is None else semantics == "events"

    n = raw.num_states
    if n is None:
        used = [*initial, *raw.states, *(e.dst for s in raw.states.values() for e in s.edges)]
        n = max(used, default=-1) + 1

    num_sets, set_map = _acceptance(reader, raw)
    if raw.finite:
        if not raw.aps:
            raise reader.fail("a finite-word automaton needs its 'alive' proposition, the last "
                              "one in 'AP:'", tree)
        names = raw.aps[:-1]
    else:
        names = raw.aps
    alphabet = _alphabet(reader, raw, names, events)
    atoms = _atom_labels(alphabet)  # for events, the event itself: its singleton valuation

    state_marks = [0] * n
    state_names: list[str | None] = [None] * n
    edges: list[Edge] = []
    dead: list[Edge] = []  # finite encoding: the edges on letters where 'alive' is false
    sigma = alphabet
    alive_true = _Labels(reader, raw, atoms + [sigma.true], sigma) if raw.finite else None
    alive_false = _Labels(reader, raw, atoms + [sigma.false], sigma) if raw.finite else None
    plain = _Labels(reader, raw, atoms, sigma)
    for q in sorted(raw.states):
        st = raw.states[q]
        state_marks[q] = _marks(reader, raw, st.marks, set_map)
        state_names[q] = st.name
        for e in st.edges:
            marks = _marks(reader, raw, e.marks, set_map)
            if alive_true is not None and alive_false is not None:
                live, gone = alive_true.value(e.label), alive_false.value(e.label)
                if not sigma.is_false(gone):
                    dead.append(Edge(q, gone, e.dst, marks))
            else:
                live = plain.value(e.label)
            if not sigma.is_false(live):
                edges.append(Edge(q, live, e.dst, marks))

    names_out = None
    if any(s is not None for s in state_names):
        names_out = tuple(s if s is not None else str(q) for q, s in enumerate(state_names))
    properties = frozenset(str(p) for p in raw.properties) - STRUCTURAL_PROPERTIES
    try:
        if raw.finite:
            aut = decode_finite(alphabet, n, initial, edges, dead, state_marks,
                                 num_sets, names_out)
        else:
            aut = Automaton(alphabet=alphabet, num_states=n, initial=initial,
                            edges=tuple(edges), num_sets=num_sets,
                            state_marks=tuple(state_marks), state_names=names_out)
    except LtlkitError as exc:  # pragma: no cover - the checks above should prevent it
        raise reader.fail(str(exc), tree) from None
    aut = aut.replace(name=raw.name, properties=properties)
    _check_claims(reader, raw, aut, any(e.marks for e in edges + dead))
    return aut


def _check_claims(reader: Reader, raw: Raw, aut: Automaton, edge_marks: bool) -> None:
    """The file's 'deterministic', 'complete' and 'state-acc' claims must hold."""
    for tok in raw.properties:
        prop = str(tok)
        if prop == "deterministic" and not aut.is_deterministic:
            raise reader.fail("the file claims the automaton is deterministic, but it is not "
                              "(two edges of one state share a letter, or several initial "
                              "states)", tok)
        if prop == "complete" and not aut.is_complete:
            raise reader.fail("the file claims the automaton is complete, but some state lacks "
                              "an edge for some letter", tok)
        if prop == "state-acc" and edge_marks:
            raise reader.fail("the file claims state-based acceptance ('state-acc'), but some "
                              "edge carries acceptance marks", tok)
