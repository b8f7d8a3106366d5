"""Parse and translate import only what they use; the parsers are
built once, from a cache that is rebuilt when stale."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
HEAVY = (
    "networkx", "numpy", "scipy", "matplotlib", "pymunk", "graphviz", "sim", "reputation", "dd",
)

_PROBE = """
import json, sys
{setup}
print(json.dumps(sorted({{m.split('.')[0] for m in sys.modules}})))
"""


def _loaded(setup: str, cache: Path) -> set[str]:
    env = {**os.environ, "LTLKIT_CACHE_DIR": str(cache)}
    proc = subprocess.run(
        [sys.executable, "-c", _PROBE.format(setup=setup)],
        capture_output=True,
        text=True,
        cwd=ROOT,
        env=env,
        check=True,
    )
    return set(json.loads(proc.stdout.splitlines()[-1]))


@pytest.mark.parametrize(
    "setup",
    [
        "import ltlkit",
        "from ltlkit.cli import main; main(['translate', 'G(a -> XF(b & Fc))', '--type', 'ba'])",
        "from ltlkit.cli import main; main(['translate', 'GFa & GFb', '--format', 'never'])",
        "from ltlkit.cli import main; main(['parse', '--simplify', 'G(a U b)'])",
        "from ltlkit.cli import main\ntry:\n    main(['--help'])\nexcept SystemExit:\n    pass",
    ],
)
def test_no_heavy_module_on_the_parse_and_translate_path(setup: str, tmp_path: Path) -> None:
    loaded = _loaded(setup, tmp_path)
    assert "ltlkit" in loaded
    assert loaded.isdisjoint(HEAVY), sorted(loaded & set(HEAVY))


def test_help_does_not_even_import_lark(tmp_path: Path) -> None:
    setup = "from ltlkit.cli import main\ntry:\n    main(['--help'])\nexcept SystemExit:\n    pass"
    assert "lark" not in _loaded(setup, tmp_path)


def test_a_stale_parser_cache_is_rebuilt(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from ltlkit import grammars

    monkeypatch.setenv("LTLKIT_CACHE_DIR", str(tmp_path))
    path = grammars.cache_file("ltl")
    assert path is not None and path.parent == tmp_path
    path.write_bytes(b"0" * 64 + b"\nnot a parser\n")  # a cache of another grammar version
    grammars.load.cache_clear()
    try:
        parser = grammars.load("ltl", lexer="basic", maybe_placeholders=False)
        assert parser.parse("a U b").data == "until"
        digest = path.read_bytes().split(b"\n", 1)[0]
        assert digest != b"0" * 64 and len(digest) == 64  # rewritten for this grammar
        written = path.stat().st_mtime_ns
        grammars.load.cache_clear()
        again = grammars.load("ltl", lexer="basic", maybe_placeholders=False)
        assert again.parse("a U b") == parser.parse("a U b")
        assert path.stat().st_mtime_ns == written  # read back, not rebuilt
    finally:
        grammars.load.cache_clear()


def test_no_cache_folder_still_parses(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from ltlkit import grammars

    monkeypatch.setenv("LTLKIT_CACHE_DIR", "")
    grammars.load.cache_clear()
    try:
        assert grammars.cache_file("ltl") is None
        assert grammars.load("ltl", lexer="basic").parse("<> a").data == "eventually"
    finally:
        grammars.load.cache_clear()


def test_the_lazy_formats_package_exports_functions() -> None:
    import ltlkit.formats.render  # noqa: F401 - importing the module must not shadow the function
    from ltlkit import formats

    assert callable(formats.render) and formats.render.__module__ == "ltlkit.formats.render"
    assert callable(formats.to_hoa) and callable(formats.from_hoa)
    assert set(formats.__all__) <= set(dir(formats))
