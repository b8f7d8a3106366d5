"""HOA text to a plain parse result: lexing, the Lark grammar, syntax errors.

The grammar is ``grammars/hoa.lark`` (LALR).  Before parsing, comments (which
nest) and automata cut short by ``--ABORT--`` are replaced by blanks, keeping
every line and column where it was, so error positions point into the
original text.  Each :class:`lark.Tree` returned is one automaton; turning it
into an :class:`~ltlkit.automata.automaton.Automaton` is the job of
:mod:`ltlkit.formats.hoa`.
"""

from __future__ import annotations

from lark import Lark, Token, Tree
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from ltlkit.errors import FormatError
from ltlkit.grammars import load

__all__ = ["parse_automata", "position", "unquote"]

_TERMINAL_NAMES = {
    "HOA": "'HOA:'",
    "STATES": "'States:'",
    "START": "'Start:'",
    "AP": "'AP:'",
    "ALIAS": "'Alias:'",
    "ACCEPTANCE": "'Acceptance:'",
    "ACCNAME": "'acc-name:'",
    "TOOL": "'tool:'",
    "NAME": "'name:'",
    "PROPERTIES": "'properties:'",
    "STATE": "'State:'",
    "HEADERNAME": "a header name",
    "BODY": "'--BODY--'",
    "END": "'--END--'",
    "TRUE": "'t'",
    "FALSE": "'f'",
    "IDENTIFIER": "an identifier",
    "ANAME": "an alias name (@name)",
    "INT": "a number",
    "STRING": "a double-quoted string",
    "AND": "'&'",
    "OR": "'|'",
    "NOT": "'!'",
    "LBRACE": "'{'",
    "RBRACE": "'}'",
    "LPAR": "'('",
    "RPAR": "')'",
    "LSQB": "'['",
    "RSQB": "']'",
    "$END": "the end of the text",
}
_HEADER_KEYWORDS = {"STATES", "START", "AP", "ALIAS", "ACCEPTANCE", "ACCNAME", "TOOL", "NAME",
                    "PROPERTIES", "HEADERNAME"}


def _lark() -> Lark:
    parser: Lark = load(
        "hoa", lexer="contextual", propagate_positions=True, maybe_placeholders=False
    )
    return parser


def position(text: str, offset: int) -> tuple[int, int]:
    """1-based (line, column) of a character offset."""
    line = text.count("\n", 0, offset) + 1
    column = offset - (text.rfind("\n", 0, offset) + 1) + 1
    return line, column


def unquote(token: str) -> str:
    """The text of a HOA string token (``\\"`` and ``\\\\`` escapes removed)."""
    body = token[1:-1]
    out: list[str] = []
    i = 0
    while i < len(body):
        ch = body[i]
        if ch == "\\" and i + 1 < len(body):
            i += 1
            ch = body[i]
        out.append(ch)
        i += 1
    return "".join(out)


def _blank(chars: list[str], start: int, stop: int) -> None:
    for i in range(start, stop):
        if chars[i] != "\n":
            chars[i] = " "


def _strip(text: str, source: str | None) -> str:
    """Blank out comments (nested) and aborted automata; positions are kept."""
    chars = list(text)
    n = len(text)
    i = 0
    automaton_start = 0  # where the automaton being read began (its 'HOA:')
    while i < n:
        ch = text[i]
        if ch == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            if j >= n:
                line, column = position(text, i)
                raise FormatError("a string opened here is never closed (a '\"' is missing)",
                                  file=source, line=line, column=column)
            i = j + 1
        elif text.startswith("/*", i):
            depth, j = 1, i + 2
            while j < n and depth:
                if text.startswith("/*", j):
                    depth, j = depth + 1, j + 2
                elif text.startswith("*/", j):
                    depth, j = depth - 1, j + 2
                else:
                    j += 1
            if depth:
                line, column = position(text, i)
                raise FormatError("a comment opened here is never closed (a '*/' is missing)",
                                  file=source, line=line, column=column)
            _blank(chars, i, j)
            i = j
        elif text.startswith("HOA:", i) and (i == 0 or not (text[i - 1].isalnum()
                                                          or text[i - 1] in "_-")):
            automaton_start = i
            i += 4
        elif text.startswith("--ABORT--", i):
            _blank(chars, automaton_start, i + len("--ABORT--"))
            i += len("--ABORT--")
            automaton_start = i
        elif text.startswith("--END--", i):
            i += len("--END--")
            automaton_start = i
        else:
            i += 1
    return "".join(chars)


def _describe(expected: set[str]) -> str:
    if "BODY" in expected and expected & _HEADER_KEYWORDS:
        return "a header item or '--BODY--'"
    if "END" in expected and "STATE" in expected:
        return "an edge, 'State:' or '--END--'" if "LSQB" in expected else "'State:' or '--END--'"
    names = sorted({_TERMINAL_NAMES.get(t, repr(t)) for t in expected})
    if len(names) > 6:
        names = names[:6] + ["..."]
    return ", ".join(names) if names else "something else"


def _syntax_error(text: str, exc: UnexpectedInput, source: str | None) -> FormatError:
    if isinstance(exc, UnexpectedToken) and exc.token.type != "$END":
        tok = exc.token
        what = f"unexpected {str(tok)[:30]!r}"
        line, column = tok.line, tok.column
        expected = _describe(set(exc.expected))
    elif isinstance(exc, UnexpectedCharacters):
        pos = exc.pos_in_stream or 0
        char = text[pos] if pos < len(text) else "?"
        what = f"unexpected character {char!r}"
        line, column = exc.line, exc.column
        expected = _describe(set(exc.allowed or ()))
    else:  # the end of the text (lark's expected set is not meaningful there)
        line, column = position(text, len(text.rstrip()))
        return FormatError("HOA syntax error: the text ends before the automaton is complete "
                           "(each automaton ends with '--END--')",
                           file=source, line=line, column=column)
    return FormatError(f"HOA syntax error: {what}; expected {expected}",
                       file=source, line=line, column=column)


def parse_automata(text: str, source: str | None = None) -> list[Tree[Token]]:
    """The parse trees of the automata in ``text`` (``automaton`` trees, in order).

    Raises
    ------
    FormatError
        With file, line and column, for any text that is not HOA syntax.
    """
    if not isinstance(text, str):
        raise FormatError("HOA input must be text (a str)", file=source)
    stripped = _strip(text, source)
    try:
        tree = _lark().parse(stripped)
    except (UnexpectedCharacters, UnexpectedToken, UnexpectedEOF) as exc:
        raise _syntax_error(stripped, exc, source) from None
    except RecursionError:
        raise FormatError("the HOA text is nested too deeply", file=source, line=1,
                          column=1) from None
    return [t for t in tree.children if isinstance(t, Tree)]
