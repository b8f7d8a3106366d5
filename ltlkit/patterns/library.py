"""The pattern library: the robotic mission specification patterns, and the paper's four.

The library of Menghi et al.'s 22 robotic mission specification patterns, with the
paper's four (family ``paper``, built by :mod:`ltlkit.patterns.paper`), is data:
``ltlkit/patterns/patterns.toml``, one entry per pattern with its parameters and an
LTL template in the language of :mod:`ltlkit.patterns.template`.

Examples
--------
>>> str(instantiate("sequenced_visit", l1="kitchen", l2="office"))
'F(kitchen & Foffice)'

References
----------
C. Menghi, C. Tsigkanos, P. Pelliccione, C. Ghezzi, T. Berger, "Specification
Patterns for Robotic Missions", IEEE Trans. Software Engineering, 2019.
"""

from __future__ import annotations

import difflib
import re
import tomllib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Literal

from ltlkit.errors import LtlkitError, SpecError
from ltlkit.ltl.formula import Formula
from ltlkit.ltl.parser import parse
from ltlkit.patterns.template import Template, TemplateError, compile_template

__all__ = [
    "Param",
    "Pattern",
    "load_library",
    "instantiate",
    "find",
    "FAMILIES",
]

#: The pattern families, in listing order.  ``paper`` is the seed paper's four;
#: the others are the categories of Menghi et al. (2019): core movement split into
#: coverage and surveillance, avoidance with its bounded (restricted) variants,
#: and triggers (reactions and wait).
FAMILIES: tuple[str, ...] = (
    "paper",
    "coverage",
    "surveillance",
    "avoidance",
    "bounded_avoidance",
    "trigger",
)

ParamKind = Literal["atom", "atoms", "count"]
_KINDS: tuple[str, ...] = ("atom", "atoms", "count")
_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


# The pattern library ---------------------------------------------------------------


@dataclass(frozen=True, kw_only=True)
class Param:
    """One parameter of a pattern.

    ``kind`` is ``atom`` (one atom, given as ``name=value``), ``atoms`` (a list of
    atoms given as ``name1=..., name2=...``, at least ``min`` of them; ``n`` in the
    template is their number) or ``count`` (an integer at least ``min``).
    """

    name: str
    kind: ParamKind
    min: int = 1
    description: str = ""

    def signature(self) -> str:
        """How the parameter is written: ``p``, ``l1..ln (n>=1)`` or ``n>=1``."""
        if self.kind == "atom":
            return self.name
        if self.kind == "atoms":
            return f"{self.name}1..{self.name}n (n>={self.min})"
        return f"{self.name}>={self.min}"


@dataclass(frozen=True, kw_only=True)
class Pattern:
    """A specification pattern: its name, family, parameters and LTL template."""

    name: str
    family: str
    description: str
    params: tuple[Param, ...]
    template: str
    source: str
    compiled: Template = field(repr=False, compare=False)

    @property
    def signature(self) -> str:
        """The parameters, e.g. ``l1..ln (n>=1)`` or ``l1, n>=1``."""
        return ", ".join(p.signature() for p in self.params)

    def instantiate(self, *values: object, **params: object) -> Formula:
        """The formula for the given parameters.

        ``values`` are assigned to the parameters in order, a list parameter (always
        the last) taking all that remain; ``params`` by name, a list parameter
        ``l`` either as ``l=[...]`` or as ``l1=..., l2=...``.  Count values may be
        ints or decimal strings.

        Raises
        ------
        LtlkitError
            A parameter is missing, unknown, given twice, or out of range.
        """
        atoms, lists, ints = self._bind(values, params)
        text = self.compiled.expand(atoms, lists, ints)
        try:
            return parse(text)
        except LtlkitError as exc:  # a library bug, not the user's
            raise TemplateError(f"pattern {self.name!r} expands to bad LTL: {exc}") from None

    def example(self, size: int = 3) -> Formula:
        """An instance with placeholder names (``l1, l2, ...``, ``p``), lists of ``size``."""
        values: dict[str, object] = {}
        for p in self.params:
            if p.kind == "atom":
                values[p.name] = p.name
            elif p.kind == "atoms":
                values[p.name] = [f"{p.name}{i}" for i in range(1, max(size, p.min) + 1)]
            else:
                values[p.name] = max(size, p.min)
        return self.instantiate(**values)

    # Binding ---------------------------------------------------------------------

    def _error(self, message: str) -> LtlkitError:
        return LtlkitError(f"pattern {self.name!r}: {message}")

    def _bind(
        self, values: Sequence[object], params: Mapping[str, object]
    ) -> tuple[dict[str, str], dict[str, list[str]], dict[str, int]]:
        by_name = {p.name: p for p in self.params}
        given: dict[str, object] = {}
        items: dict[str, dict[int, object]] = {}
        rest = list(values)
        for p in self.params:
            if not rest:
                break
            if p.kind == "atoms":
                single = rest[0] if len(rest) == 1 else None
                if isinstance(single, Sequence) and not isinstance(single, str):
                    given[p.name] = list(single)
                else:
                    items[p.name] = dict(enumerate(rest, start=1))
                rest = []
            else:
                given[p.name] = rest.pop(0)
        if rest:
            raise self._error(
                f"takes {len(self.params)} value(s) ({self.signature}), got {len(values)}"
            )
        for key, value in params.items():
            if key in by_name:
                if key in given or key in items:
                    raise self._error(f"parameter {key!r} is given twice")
                given[key] = value
                continue
            m = re.fullmatch(r"([A-Za-z_]\w*?)(\d+)", key)
            owner = by_name.get(m.group(1)) if m else None
            if m is None or owner is None or owner.kind != "atoms":
                raise self._error(f"no parameter {key!r}; its parameters are {self.signature}")
            if owner.name in given:
                raise self._error(f"parameter {owner.name!r} is given twice")
            index = int(m.group(2))
            if index < 1:
                raise self._error(f"{key!r}: list items are numbered from 1")
            numbered = items.setdefault(owner.name, {})
            if index in numbered:
                raise self._error(f"parameter {key!r} is given twice")
            numbered[index] = value
        for name, numbered in items.items():
            count = max(numbered)
            missing = [f"{name}{i}" for i in range(1, count + 1) if i not in numbered]
            if missing:
                raise self._error(f"{name}{count} is given but {', '.join(missing)} not")
            given[name] = [numbered[i] for i in range(1, count + 1)]

        atoms: dict[str, str] = {}
        lists: dict[str, list[str]] = {}
        ints: dict[str, int] = {}
        for p in self.params:
            if p.name not in given:
                if p.kind != "atoms":
                    raise self._error(f"needs parameter {p.signature()}")
                given[p.name] = []
            value = given[p.name]
            if p.kind == "atom":
                atoms[p.name] = self._atom(p.name, value)
            elif p.kind == "atoms":
                if isinstance(value, str) or not isinstance(value, Sequence):
                    raise self._error(f"{p.name!r} takes a list of atoms, got {value!r}")
                if len(value) < p.min:
                    raise self._error(
                        f"needs at least {p.min} atom(s) {p.name}1..{p.name}n, got {len(value)}"
                    )
                lists[p.name] = [self._atom(f"{p.name}{i}", v) for i, v in enumerate(value, 1)]
                ints["n"] = len(value)
            else:
                ints[p.name] = self._count(p, value)
        return atoms, lists, ints

    def _atom(self, key: str, value: object) -> str:
        if not isinstance(value, str) or not value.strip():
            raise self._error(f"{key!r} must be a non-empty atom name, got {value!r}")
        return value

    def _count(self, p: Param, value: object) -> int:
        number: int | None = None
        if isinstance(value, int) and not isinstance(value, bool):
            number = value
        elif isinstance(value, str) and re.fullmatch(r"\s*\d+\s*", value):
            number = int(value)
        if number is None or number < p.min:
            raise self._error(f"{p.name!r} must be an integer >= {p.min}, got {value!r}")
        return number


# Loading -----------------------------------------------------------------------------


def _library_text() -> tuple[str, str]:
    ref = resources.files("ltlkit.patterns") / "patterns.toml"
    return ref.read_text(encoding="utf-8"), "ltlkit/patterns/patterns.toml"


def _param(raw: object, where: str, file: str) -> Param:
    def error(message: str) -> SpecError:
        return SpecError(f"{where}: {message}", file=file, key="params")

    if not isinstance(raw, dict):
        raise error("a parameter must be a table")
    unknown = set(raw) - {"name", "kind", "min", "description"}
    if unknown:
        raise error(f"unknown parameter field(s) {sorted(unknown)}")
    name, kind = raw.get("name"), raw.get("kind", "atom")
    if not isinstance(name, str) or not _NAME.match(name):
        raise error(f"parameter name {name!r} is not an identifier")
    if kind not in _KINDS:
        raise error(f"parameter kind {kind!r} is not one of {_KINDS}")
    low = raw.get("min", 1)
    if not isinstance(low, int) or isinstance(low, bool) or low < 0:
        raise error("'min' must be an integer >= 0")
    return Param(name=name, kind=kind, min=low, description=str(raw.get("description", "")))


def _pattern(raw: object, number: int, file: str) -> Pattern:
    where = f"pattern #{number}"
    if not isinstance(raw, dict):
        raise SpecError(f"{where} is not a table", file=file)
    required = ("name", "family", "description", "params", "template", "source")
    for key in required:
        if key not in raw:
            raise SpecError(f"{where} has no {key!r}", file=file, key=key)
    unknown = set(raw) - set(required)
    if unknown:
        raise SpecError(f"{where} has unknown field(s) {sorted(unknown)}", file=file)
    name = raw["name"]
    if not isinstance(name, str) or not _NAME.match(name):
        raise SpecError(f"{where}: name {name!r} is not an identifier", file=file, key="name")
    where = f"pattern {name!r}"
    if raw["family"] not in FAMILIES:
        raise SpecError(f"{where}: family {raw['family']!r} is not one of {FAMILIES}",
                        file=file, key="family")
    if not isinstance(raw["params"], list):
        raise SpecError(f"{where}: 'params' must be an array of tables", file=file, key="params")
    params = tuple(_param(p, where, file) for p in raw["params"])
    names = [p.name for p in params]
    lists = {p.name for p in params if p.kind == "atoms"}
    if len(set(names)) != len(names):
        raise SpecError(f"{where}: duplicate parameter names", file=file, key="params")
    if len(lists) > 1 or any(p.kind == "atoms" for p in params[:-1]):
        raise SpecError(f"{where}: at most one list parameter, and it must come last",
                        file=file, key="params")
    ints = {p.name for p in params if p.kind == "count"} | ({"n"} if lists else set())
    if lists and "n" in names:
        raise SpecError(f"{where}: 'n' is the length of the list; name the count otherwise",
                        file=file, key="params")
    for p in params:
        for other in lists:
            if p.kind != "atoms" and re.fullmatch(re.escape(other) + r"\d+", p.name):
                raise SpecError(f"{where}: {p.name!r} clashes with the items of {other!r}",
                                file=file, key="params")
    try:
        compiled = compile_template(
            str(raw["template"]),
            atoms={p.name for p in params if p.kind == "atom"},
            lists=lists,
            ints=ints,
        )
    except TemplateError as exc:
        raise SpecError(f"{where}: {exc.message}", file=file, key="template") from None
    return Pattern(
        name=name,
        family=raw["family"],
        description=str(raw["description"]),
        params=params,
        template=str(raw["template"]),
        source=str(raw["source"]),
        compiled=compiled,
    )


def load_library(path: str | Path | None = None) -> dict[str, Pattern]:
    """The pattern library, by name, in the file's order.

    Parameters
    ----------
    path:
        A TOML file in the library's format; by default the packaged
        ``ltlkit/patterns/patterns.toml``.

    Raises
    ------
    SpecError
        The file is not valid TOML or an entry is malformed (names the entry and key).
    """
    if path is None:
        text, file = _library_text()
    else:
        file = str(path)
        try:
            text = Path(path).read_text(encoding="utf-8")
        except OSError as exc:
            raise SpecError(f"cannot read the pattern library: {exc.strerror}", file=file) from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise SpecError(f"not valid TOML: {exc}", file=file) from None
    entries = data.get("pattern")
    if not isinstance(entries, list):
        raise SpecError("the library needs [[pattern]] entries", file=file, key="pattern")
    library: dict[str, Pattern] = {}
    for number, raw in enumerate(entries, start=1):
        pattern = _pattern(raw, number, file)
        if pattern.name in library:
            raise SpecError(f"pattern {pattern.name!r} is defined twice", file=file, key="name")
        library[pattern.name] = pattern
    return library


def find(library: Mapping[str, Pattern], name: str) -> Pattern:
    """The pattern called ``name``; an error that suggests close names otherwise."""
    try:
        return library[name]
    except KeyError:
        pass
    close = difflib.get_close_matches(name, list(library), n=3, cutoff=0.6)
    hint = f"; did you mean {' or '.join(repr(c) for c in close)}?" if close else ""
    raise LtlkitError(f"no pattern named {name!r}{hint}")


def instantiate(pattern_name: str, *values: object, **params: object) -> Formula:
    """Instantiate a library pattern by name; see :meth:`Pattern.instantiate`.

    >>> str(instantiate("global_avoidance", l1="door"))
    'G!door'
    """
    return find(load_library(), pattern_name).instantiate(*values, **params)
