"""The label algebra: sets of letters as truth tables, event sets or BDDs.

See docs/translator.md, "Labels".
"""
