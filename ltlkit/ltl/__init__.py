"""LTL formulas: syntax tree, parser, printers, simplification, implication, lasso semantics."""
