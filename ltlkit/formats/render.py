"""Render DOT text to SVG or PNG with Graphviz's ``dot``, through the ``graphviz`` package."""

from __future__ import annotations

import subprocess

from ltlkit.errors import LtlkitError

__all__ = ["render", "RENDER_FORMATS", "MISSING_DOT"]

#: The image formats :func:`render` makes.
RENDER_FORMATS = ("svg", "png")

#: The message when Graphviz is not installed.
MISSING_DOT = ("the Graphviz program 'dot' is not installed; install it (Debian: apt-get install "
               "graphviz) or use --format dot")


def render(dot_text: str, fmt: str) -> bytes:
    """The image of ``dot_text`` in ``fmt`` (``"svg"`` or ``"png"``).

    Raises
    ------
    LtlkitError
        When ``fmt`` is not one of :data:`RENDER_FORMATS`, when the ``dot``
        program is missing (:data:`MISSING_DOT`), or when it rejects the text.
    """
    if fmt not in RENDER_FORMATS:
        raise LtlkitError(f"cannot render to {fmt!r}: the image formats are "
                          f"{', '.join(RENDER_FORMATS)}")
    import graphviz

    try:
        return graphviz.Source(dot_text).pipe(format=fmt)
    except graphviz.ExecutableNotFound:
        raise LtlkitError(MISSING_DOT) from None
    except subprocess.CalledProcessError as exc:
        detail = (exc.stderr or b"").decode("utf-8", "replace").strip().splitlines()
        reason = detail[0] if detail else f"exit status {exc.returncode}"
        raise LtlkitError(f"Graphviz's dot could not render the diagram: {reason}") from None
