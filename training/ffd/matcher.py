"""Minimum-cost one-to-one assignment (the Hungarian method), written here as the issue asks.

This is the shortest-augmenting-path form of Kuhn-Munkres with row and column potentials
(Jonker-Volgenant style): rows are added one at a time, and each is joined by a Dijkstra-like
search over reduced costs; O(n^2 m) for n rows <= m columns. The inner loop over columns is one
numpy operation, so a 30 x 400 cost matrix takes milliseconds.
"""
import numpy as np


def hungarian(cost: np.ndarray):
    """Rows and columns of a minimum-cost assignment of min(n, m) pairs.

    Returns (rows, cols): int arrays, rows sorted ascending; cost[rows, cols].sum() is minimal over
    all assignments that give every row (if n <= m) or every column (if n > m) exactly one partner.
    Costs must be finite.
    """
    cost = np.asarray(cost, dtype=np.float64)
    if cost.ndim != 2:
        raise ValueError("cost must be a 2-D matrix")
    if cost.size == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    if not np.all(np.isfinite(cost)):
        raise ValueError("cost must be finite")
    transposed = cost.shape[0] > cost.shape[1]
    if transposed:
        cost = cost.T
    n, m = cost.shape
    u = np.zeros(n + 1)          # row potentials (1-based; 0 unused)
    v = np.zeros(m + 1)          # column potentials (column 0 is the virtual start)
    owner = np.zeros(m + 1, dtype=np.int64)  # owner[j]: row holding column j (1-based), 0 = free
    way = np.zeros(m + 1, dtype=np.int64)    # the previous column on the shortest path
    for i in range(1, n + 1):
        owner[0] = i
        j0 = 0
        min_reduced = np.full(m + 1, np.inf)
        used = np.zeros(m + 1, dtype=bool)
        while True:
            used[j0] = True
            i0 = owner[j0]
            reduced = cost[i0 - 1] - u[i0] - v[1:]
            free = ~used[1:]
            better = free & (reduced < min_reduced[1:])
            min_reduced[1:][better] = reduced[better]
            way[1:][better] = j0
            candidates = np.where(free, min_reduced[1:], np.inf)
            j1 = int(np.argmin(candidates)) + 1
            delta = candidates[j1 - 1]
            u[owner[used]] += delta   # the rows on the tree (distinct: one per used column)
            v[used] -= delta
            min_reduced[~used] -= delta
            j0 = j1
            if owner[j0] == 0:
                break
        while j0 != 0:  # flip the augmenting path
            j1 = way[j0]
            owner[j0] = owner[j1]
            j0 = j1
    cols = np.nonzero(owner[1:])[0]
    rows = owner[1:][cols] - 1
    if transposed:
        rows, cols = cols, rows
    order = np.argsort(rows)
    return rows[order].astype(np.int64), cols[order].astype(np.int64)
