"""The translator's old module path, kept while ``ltlkit/cli/translate.py`` and
``tests/fuzz/inputs.py`` still import it: see :mod:`ltlkit.translation.translator`."""

from ltlkit.translation.translator import MAX_STATES, translate

__all__ = ["translate", "MAX_STATES"]
