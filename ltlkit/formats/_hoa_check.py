"""The HOA reader's checks on a parse tree: its header and body, checked.

Counts, indices and duplicate header items are checked here (what the grammar
cannot); labels stay unevaluated trees until :mod:`ltlkit.formats._hoa_build`
knows the alphabet.  Every problem is a :class:`~ltlkit.errors.FormatError`
naming its line and column.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from lark import Token, Tree

from ltlkit.errors import FormatError
from ltlkit.formats._hoa_syntax import unquote

__all__ = ["MAX_STATES", "STRUCTURAL_PROPERTIES", "Semantics", "Raw", "RawEdge", "RawState",
           "Reader"]

#: Largest ``States:`` (or state index + 1) the reader accepts.
MAX_STATES = 1 << 20

#: Properties that describe the file's shape; the writer recomputes them, so
#: they are not kept in :attr:`Automaton.properties`.
STRUCTURAL_PROPERTIES = frozenset({
    "trans-labels", "explicit-labels", "implicit-labels", "state-labels", "state-acc",
    "trans-acc", "univ-branch", "no-univ-branch", "deterministic", "complete",
})

Semantics = Literal["propositional", "events"] | None
_Pos = Token | Tree[Token]


@dataclass
class RawEdge:
    label: Tree[Token]
    dst: int
    marks: list[Token]


@dataclass
class RawState:
    index: int
    name: str | None
    marks: list[Token]
    edges: list[RawEdge] = field(default_factory=list)


@dataclass
class Raw:
    """The header and body of one automaton, checked for syntax-level consistency."""

    where: Tree[Token]
    num_states: int | None = None
    start: list[Token] = field(default_factory=list)
    aps: list[str] = field(default_factory=list)
    ap_line: Token | None = None
    aliases: dict[str, Tree[Token] | Token] = field(default_factory=dict)
    num_declared_sets: int = 0
    acceptance: Tree[Token] | Token | None = None
    name: str | None = None
    properties: list[Token] = field(default_factory=list)
    events: bool = False
    finite: bool = False
    states: dict[int, RawState] = field(default_factory=dict)


class Reader:
    def __init__(self, source: str | None) -> None:
        self.source = source

    def fail(self, message: str, at: _Pos | None) -> FormatError:
        line = column = None
        if isinstance(at, Token):
            line, column = at.line, at.column
        elif at is not None and not at.meta.empty:
            line, column = at.meta.line, at.meta.column
        return FormatError(message, file=self.source, line=line, column=column)

    def integer(self, tok: Token, what: str, bound: int | None = None) -> int:
        value = int(tok)
        if bound is not None and value >= bound:
            raise self.fail(f"{what} {value} is out of range (0..{bound - 1})", tok)
        return value

    # Header -----------------------------------------------------------------

    def header(self, tree: Tree[Token], raw: Raw) -> None:
        version_tree, *items = tree.children
        assert isinstance(version_tree, Tree)
        version = version_tree.children[1]
        assert isinstance(version, Token)
        if not str(version).startswith("v1"):
            raise self.fail(f"unsupported HOA version {str(version)!r} (ltlkit reads v1)", version)
        seen: dict[str, Token] = {}
        for item in items:
            assert isinstance(item, Tree)
            key = item.children[0]
            assert isinstance(key, Token)
            args = item.children[1:]
            if item.data in ("states", "ap", "acceptance", "acc_name", "tool", "name"):
                if item.data in seen:
                    first = seen[item.data]
                    raise self.fail(f"the header has a second {str(key)!r} line (the first is on "
                                    f"line {first.line}); it may appear only once", key)
                seen[item.data] = key
            getattr(self, "h_" + str(item.data))(key, args, raw)
        if "acceptance" not in seen:
            raise self.fail("the header has no 'Acceptance:' line", tree)

    def h_states(self, key: Token, args: list, raw: Raw) -> None:
        n = int(args[0])
        if n > MAX_STATES:
            raise self.fail(f"{n} states is more than the {MAX_STATES} ltlkit reads", args[0])
        raw.num_states = n

    def h_start_states(self, key: Token, args: list, raw: Raw) -> None:
        raw.start.append(self.single_state(args[0], "'Start:'"))

    def single_state(self, conj: Tree[Token], where: str) -> Token:
        ints = [c for c in conj.children if isinstance(c, Token) and c.type == "INT"]
        if len(ints) > 1:
            raise self.fail(f"a conjunction of states in {where} means universal branching "
                            "(alternating automata), which ltlkit does not support", conj)
        return ints[0]

    def state_index(self, tok: Token, raw: Raw) -> int:
        """A state number, checked against 'States:' (or ltlkit's limit)."""
        value = int(tok)
        if raw.num_states is not None and value >= raw.num_states:
            raise self.fail(f"state {value} is out of range: 'States:' says there are "
                            f"{raw.num_states}", tok)
        if value >= MAX_STATES:
            raise self.fail(f"state {value} is beyond the {MAX_STATES} states ltlkit reads", tok)
        return value

    def h_ap(self, key: Token, args: list, raw: Raw) -> None:
        count, *names = args
        if int(count) != len(names):
            raise self.fail(f"'AP:' announces {int(count)} propositions but names {len(names)}",
                            count)
        raw.aps = [unquote(n) for n in names]
        raw.ap_line = key
        seen: set[str] = set()
        for tok, ap in zip(names, raw.aps, strict=True):
            if ap in seen:
                raise self.fail(f"atomic proposition {ap!r} is listed twice in 'AP:'", tok)
            seen.add(ap)

    def h_alias(self, key: Token, args: list, raw: Raw) -> None:
        name, expr = args
        if str(name) in raw.aliases:
            raise self.fail(f"alias {str(name)} is defined twice", name)
        raw.aliases[str(name)] = expr

    def h_acceptance(self, key: Token, args: list, raw: Raw) -> None:
        raw.num_declared_sets = int(args[0])
        raw.acceptance = args[1]

    def h_acc_name(self, key: Token, args: list, raw: Raw) -> None:
        pass  # informative only: the Acceptance: line is what counts

    def h_tool(self, key: Token, args: list, raw: Raw) -> None:
        pass

    def h_name(self, key: Token, args: list, raw: Raw) -> None:
        raw.name = unquote(args[0])

    def h_properties(self, key: Token, args: list, raw: Raw) -> None:
        raw.properties.extend(args)

    def h_misc(self, key: Token, args: list, raw: Raw) -> None:
        header = str(key)[:-1]
        if header == "ltlkit-semantics":
            for value in args:
                if str(value) == "events":
                    raw.events = True
                elif str(value) == "finite":
                    raw.finite = True
                elif str(value) not in ("propositional", "omega"):
                    raise self.fail(f"unknown ltlkit-semantics value {str(value)!r} (expected "
                                    "events, propositional, finite or omega)", value)
        elif header[0].isupper():
            raise self.fail(f"unknown header {str(key)!r}: headers that start with an upper-case "
                            "letter may change the automaton's meaning, so it cannot be ignored",
                            key)

    # Body ---------------------------------------------------------------------

    def body(self, tree: Tree[Token], raw: Raw) -> None:
        for state in tree.children:
            assert isinstance(state, Tree)
            self.state(state, raw)

    def state(self, tree: Tree[Token], raw: Raw) -> None:
        parts = tree.children[1:]
        if isinstance(parts[0], Tree) and parts[0].data == "label":
            raise self.fail("state labels ('State: [label] n') are not supported; "
                            "put the labels on the edges", parts[0])
        index_tok = parts[0]
        assert isinstance(index_tok, Token)
        index = self.state_index(index_tok, raw)
        if index in raw.states:
            raise self.fail(f"state {index} is declared twice", index_tok)
        name = None
        marks: list[Token] = []
        st = RawState(index, None, marks)
        for part in parts[1:]:
            if isinstance(part, Token):
                name = unquote(part)
            elif part.data == "acc_sig":
                marks.extend(self.acc_sig(part))
            else:
                st.edges.append(self.edge(part, raw))
        st.name = name
        raw.states[index] = st

    def acc_sig(self, tree: Tree[Token]) -> list[Token]:
        return [c for c in tree.children if isinstance(c, Token) and c.type == "INT"]

    def edge(self, tree: Tree[Token], raw: Raw) -> RawEdge:
        label: Tree[Token] | None = None
        dst: int | None = None
        marks: list[Token] = []
        for part in tree.children:
            assert isinstance(part, Tree)
            if part.data == "label":
                label = part
            elif part.data == "state_conj":
                dst = self.state_index(self.single_state(part, "an edge's destination"), raw)
            else:
                marks = self.acc_sig(part)
        assert dst is not None
        if label is None:
            raise self.fail("implicit labels (edges without '[label]') are not supported; "
                            "write explicit labels", tree)
        return RawEdge(label, dst, marks)


# Labels -------------------------------------------------------------------------
