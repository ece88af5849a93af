"""Boustrophedon (lawn-mower) coverage on the planning grid: every row's runs of free cells are lanes, flown
back and forth, each next lane the nearest unflown one, so concave fields and holes need no decomposition.
"""

from __future__ import annotations

import numpy as np

from mission.planning.grid import CellGrid

Cell = tuple[int, int]


def lanes(grid: CellGrid) -> list[tuple[int, int, int]]:
    """Runs of free cells along each row, as (row, first col, last col)."""
    out = []
    for j in range(grid.n_rows):
        row = grid.free[j].astype(np.int8)
        if not row.any():
            continue
        edges = np.diff(np.concatenate([[0], row, [0]]))
        starts, ends = np.nonzero(edges == 1)[0], np.nonzero(edges == -1)[0] - 1
        out.extend((j, int(s), int(e)) for s, e in zip(starts, ends, strict=True))
    return out


def boustrophedon_walk(grid: CellGrid, *, start_uv: np.ndarray | None = None) -> list[Cell]:
    """The cells in flying order: lane after lane, each joined at its nearer end."""
    runs = lanes(grid)
    if not runs:
        return []
    arr = np.asarray(runs, dtype=float)
    ends = np.stack([arr[:, [0, 1]], arr[:, [0, 2]]], axis=1)  # (n, 2 ends, (row, col))
    todo = np.ones(len(runs), dtype=bool)
    if start_uv is None:
        here = np.array([ends[:, :, 0].min(), ends[:, :, 1].min()])
    else:
        here = np.array(grid.cell_of_uv(start_uv), dtype=float)
    walk: list[Cell] = []
    for _ in range(len(runs)):
        # Manhattan distance in cells, rows weighted so the next lane is an adjacent one when there is one
        cost = np.abs(ends[:, :, 0] - here[0]) * 1.01 + np.abs(ends[:, :, 1] - here[1])
        cost[~todo] = np.inf
        k, end = np.unravel_index(int(np.argmin(cost)), cost.shape)
        todo[k] = False
        j, i0, i1 = runs[k]
        cols = range(i0, i1 + 1) if end == 0 else range(i1, i0 - 1, -1)
        walk.extend((j, i) for i in cols)
        here = np.array(walk[-1], dtype=float)
    return walk
