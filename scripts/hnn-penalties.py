#!/usr/bin/env python3
"""Recomputes the path penalties of §4.6.1 from a policy file that
`fgcontrol-cli run SETUP.xml --export-policy DIR` wrote, without FGControl.

usage: scripts/hnn-penalties.py DIR/NAME-world-0000.json [...]

For each file prints the world's mean path penalty over all pairs (inf when
some destination is not reached with certainty). Standard library only:
eq. 4.15 is solved by Gaussian elimination with partial pivoting.
"""
import json
import math
import sys
from collections import deque


def distances_to(nxt, j):
    n = len(nxt)
    back = [[] for _ in range(n)]
    for i, row in enumerate(nxt):
        for to in row:
            back[to].append(i)
    d = [-1] * n
    d[j] = 0
    queue = deque([j])
    while queue:
        at = queue.popleft()
        for p in back[at]:
            if d[p] < 0:
                d[p] = d[at] + 1
                queue.append(p)
    return d


def reaching(gamma, seeds):
    n = len(gamma)
    marked = list(seeds)
    queue = deque(i for i in range(n) if marked[i])
    while queue:
        to = queue.popleft()
        for frm in range(n):
            if not marked[frm] and gamma[frm][to] > 0:
                marked[frm] = True
                queue.append(frm)
    return marked


def solve(a, b):
    n = len(b)
    m = [row[:] + [b[i]] for i, row in enumerate(a)]
    for c in range(n):
        p = max(range(c, n), key=lambda r: abs(m[r][c]))
        m[c], m[p] = m[p], m[c]
        for r in range(c + 1, n):
            f = m[r][c] / m[c][c]
            if f:
                for k in range(c, n + 1):
                    m[r][k] -= f * m[c][k]
    x = [0.0] * n
    for r in range(n - 1, -1, -1):
        x[r] = (m[r][n] - sum(m[r][k] * x[k] for k in range(r + 1, n))) / m[r][r]
    return x


def mean_penalty(doc):
    nxt, noise, policy = doc["next"], doc["noise"], doc["policy"]
    n, k = len(nxt), len(nxt[0])
    total, pairs = 0.0, 0
    for j in range(n):
        gamma = [[0.0] * n for _ in range(n)]
        for i in range(n):
            if i == j:
                continue
            for a in range(k):
                gamma[i][nxt[i][a]] += (1 - noise) * policy[i][j][a] + noise / k
        reaches = reaching(gamma, [i == j for i in range(n)])
        infinite = reaching(gamma, [not r for r in reaches])
        solved = [i for i in range(n) if i != j and not infinite[i]]
        index = {i: r for r, i in enumerate(solved)}
        a = [[(1.0 if r == c else 0.0) - gamma[solved[r]][solved[c]] for c in range(len(solved))]
             for r in range(len(solved))]
        lengths = solve(a, [1.0] * len(solved)) if solved else []
        d = distances_to(nxt, j)
        for i in range(n):
            if i == j:
                continue
            total += lengths[index[i]] / d[i] if i in index else math.inf
            pairs += 1
    return total / pairs


def main():
    if len(sys.argv) < 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    for path in sys.argv[1:]:
        try:
            with open(path) as f:
                doc = json.load(f)
            print(f"{path}\t{mean_penalty(doc):.12g}")
        except (OSError, ValueError, KeyError, IndexError, TypeError) as e:
            print(f"{path}: {e}", file=sys.stderr)
            return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
