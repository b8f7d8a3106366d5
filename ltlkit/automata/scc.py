"""Strongly connected components of an automaton's graph, without networkx.

Tarjan's algorithm (R. Tarjan, *Depth-first search and linear graph algorithms*,
SIAM J. Comput. 1972), iterative so that long chains need no recursion.  The
translator needs SCCs on every formula; importing networkx for them would cost
more than the translation itself (see ``docs/cli.md``, startup).
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence

__all__ = ["strongly_connected_components"]


def strongly_connected_components(successors: Sequence[Sequence[int]]) -> list[list[int]]:
    """The SCCs of the graph on ``0..n-1`` with ``successors[q]`` the targets of ``q``.

    Components come in reverse topological order (a component before those that
    reach it), as Tarjan's algorithm finds them.

    >>> strongly_connected_components([[1], [0, 2], []])
    [[2], [1, 0]]
    """
    n = len(successors)
    index = [-1] * n
    low = [0] * n
    on_stack = [False] * n
    stack: list[int] = []
    out: list[list[int]] = []
    counter = 0
    for root in range(n):
        if index[root] >= 0:
            continue
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on_stack[root] = True
        work: list[tuple[int, Iterator[int]]] = [(root, iter(successors[root]))]
        while work:
            q, it = work[-1]
            for r in it:  # resumes where this state's successors were left
                if index[r] < 0:
                    index[r] = low[r] = counter
                    counter += 1
                    stack.append(r)
                    on_stack[r] = True
                    work.append((r, iter(successors[r])))
                    break
                if on_stack[r] and index[r] < low[q]:
                    low[q] = index[r]
            else:
                work.pop()
                if work:
                    p = work[-1][0]
                    if low[q] < low[p]:
                        low[p] = low[q]
                if low[q] == index[q]:
                    comp: list[int] = []
                    while True:
                        r = stack.pop()
                        on_stack[r] = False
                        comp.append(r)
                        if r == q:
                            break
                    out.append(comp)
    return out
