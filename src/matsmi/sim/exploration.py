"""The MATSMI exploration map and its 8-direction features (paper §3.2.1; docs/design.md, "Exploration map and features").

The paper adds to MADDPG's coordinates a map of where the team has searched: a grid over D whose
cells count explorations, forget them after the map memory time t_m, are pre-allocated among the
agents, and are read by each agent only within the map visual distance l_m, reduced to one number
per direction at 0°, 45°, ..., 315°. The paper leaves several rules open; these are the ones used
here, each decided once:

Grid
    ``nx = ny = ceil(area_m / cell_m)`` cells; cell (ix, iy) spans ``[ix, ix+1) * cell_m`` in x,
    has centre ``((ix + 0.5) * cell_m, (iy + 0.5) * cell_m)`` and flat index ``iy * nx + ix``.
    An AUV's own cell is ``floor(pos / cell_m)`` clipped into the grid (x = L falls in the last
    cell). When cell_m does not divide area_m the last row and column poke out of D; they are
    ordinary cells. "Outside D" below means outside the grid.

Exploration (§3.2.1 "when the agent explores the grid, the value is added by one")
    A cell is explored at step t when its centre is within ``sonar_range_m`` of an AUV's true
    position (distance <= range, inclusive). Each step a cell explored by one or more AUVs is
    incremented by ONE, not once per AUV: if it is still remembered (``t - last_visit < t_m``)
    ``count += 1``, else ``count = 1``; then ``last_visit = t``. We keep last-visit times and
    never decay the whole map (docs/design.md, "Exploration map and features").

Memory (§3.2.1 "the values in the map change back to zero after exceeding t_m")
    A cell's value is ``count`` while ``t - last_visit < t_m`` and 0 afterwards: at exactly
    ``t - last_visit == t_m`` it is 0. Never-explored cells hold ``last_visit = NEVER``.

Credit (for the rewards of §3.3)
    A cell explored at step t whose value was 0 just before is *new*; one whose value was > 0 is
    *revisited*. Each is credited 1/k to each of the k AUVs that explored it this step, so the
    team's totals equal the numbers of cells. Credit always comes from the shared, true map, also
    when maps are only exchanged within ``comm_range_m``: rewards are a central training signal.

Pre-allocation (§3.2.1 "assign the grid to the corresponding agent according to its distance")
    With ``preallocate``, in agent i's view a cell of value 0 that is STRICTLY closer (cell centre
    to true AUV position) to some other agent j than to i counts as explored. A cell at exactly
    equal distance from i and its nearest other agent is assigned to neither: it stays unexplored
    in both views, so no cell is hidden from every agent.

Features (§3.2.1 "accumulate the values ... in eight directions")
    In agent i's view a cell is *explored*, e = 1, when it is remembered (value > 0), or
    pre-allocated to another agent, or outside D (a direction running off the map looks fully
    explored); else e = 0. The count itself matters for the revisit penalty, not for the features.
    Direction d points at 45° * d from the x axis.

    - ``rays`` (default): the cells at k * step_d, k = 1..l_m, with unit cell steps (1, 0), (1, 1),
      (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1): the cells at Chebyshev distance k on
      the 8 rays of the paper's "square matrix centred on the agent" of side 2 l_m + 1.
    - ``sectors``: every cell of that square except the agent's own, in sector
      ``floor((atan2(dy, dx) + 22.5°) / 45°) mod 8`` of its offset (dx, dy). No integer offset lies
      on a sector edge (tan 22.5° is irrational), so each belongs to exactly one sector.

    feature_d is the MEAN of e over the direction's cells: a fraction of explored cells, always in
    [0, 1] whatever the grid size or l_m (the paper's "accumulate" is a sum; the mean is that sum
    scaled by a constant, which keeps the network's input bounded).

Communication (``comm_range_m``, off by default)
    With a range, each agent keeps its own map (``last_visit``, ``count`` of shape [B, N, C]). It
    records its own explorations by the rule above, then, every step, merges element-wise with the
    maps of the agents within ``comm_range_m`` of it (inclusive) at that step: per cell, the later
    ``last_visit`` wins together with its count (equal times: the larger count). Only direct
    neighbours exchange, all at once from the maps as recorded this step, so information crosses
    one hop per step. Agent i's features use agent i's map; pre-allocation still uses all true
    positions (every agent observes every agent's coordinates, §3.2.2). With ``comm_range_m=None``
    there is one shared map ([B, C]).

Everything is batched over B environments and N agents with no Python loop over either; index
tables (sonar reach, ray offsets, sector groups) are built once in ``__init__``. Measured costs
are printed by ``benchmarks/bench_exploration.py``.
"""

from __future__ import annotations

import math

import numpy as np

from matsmi.config import MapConfig
from matsmi.errors import DataError
from matsmi.sim.statedict import load_arrays, save_arrays

NEVER = -(2**30)
"""``last_visit`` of a cell never explored (far enough below any step for ``t - NEVER`` to fit)."""

NUM_DIRECTIONS = 8

RAY_STEPS = np.array([(1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1)])
"""Unit cell step (dx, dy) of direction d = 0..7, at 45° * d from the x axis."""

_COUNT_BITS = 32
_COUNT_MASK = (1 << _COUNT_BITS) - 1
NEVER_KEY = NEVER << _COUNT_BITS
"""Packed record (last_visit, count) = (NEVER, 0) of a per-agent map cell never explored."""


def grid_cells(area_m: float, cell_m: float) -> int:
    """Cells per side covering [0, area_m]: ceil(area / cell), robust to float round-off."""
    return max(1, math.ceil(area_m / cell_m - 1e-9))


def sonar_reach(sonar_range_m: float, cell_m: float) -> int:
    """Cells h, per axis, from an AUV's cell to the farthest cell its sonar can explore.

    A point anywhere in its cell is at least max(0, |d| - 1/2) cells, per axis, from the centre
    of the cell d cells away, so only |d| <= range / cell + 1/2 can be in range. The exact test
    against the true position is made every step on the (2 h + 1)^2 square of candidates.
    """
    return math.floor(sonar_range_m / cell_m + 0.5 + 1e-9)


def sector_of(dx: np.ndarray, dy: np.ndarray) -> np.ndarray:
    """Sector d = floor((atan2(dy, dx) + 22.5°) / 45°) mod 8 of offsets (dx, dy), as intp.

    Computed as ``int(angle / 45° + 8.5) & 7``: shifted positive, the cast floors, and the
    bit mask is the mod (4x faster than floor and %, which the belief's sectors feel at
    B * N * K offsets a step). In the offsets' own precision (float32 offsets stay float32);
    the rounding can move only a point on a sector edge, which no integer cell offset is."""
    turn = np.arctan2(dy, dx)
    turn *= NUM_DIRECTIONS / (2.0 * np.pi)
    turn += NUM_DIRECTIONS + 0.5
    sector = turn.astype(np.intp)
    sector &= NUM_DIRECTIONS - 1
    return sector


def sector_groups(visual_cells: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The (2 l + 1)^2 window's cells grouped by sector, for summing e per sector.

    Window cells are numbered row-major (row = dy + l, column = dx + l). Returns ``order``
    [(2l+1)^2 - 1], the cell numbers sorted by sector with the agent's own cell left out;
    ``starts`` [8], where each sector begins in ``order``; ``sizes`` [8], its number of cells.
    """
    lm = visual_cells
    d = np.arange(-lm, lm + 1)
    dx, dy = np.meshgrid(d, d, indexing="xy")  # [side, side]: row = dy, column = dx
    sector = sector_of(dx, dy).reshape(-1)
    sector[lm * (2 * lm + 1) + lm] = -1  # the agent's own cell
    order = np.argsort(sector, kind="stable")[1:]  # the single -1 sorts first
    sizes = np.bincount(sector[order], minlength=NUM_DIRECTIONS)
    starts = np.concatenate([[0], np.cumsum(sizes)[:-1]])
    return order, starts, sizes


def _read_only(array: np.ndarray) -> np.ndarray:
    """The array, flagged read-only (a decoded copy: writing to it would change nothing)."""
    array.flags.writeable = False
    return array


def _claimed_half_lines(alpha: np.ndarray, beta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Where along lines of cells some other agent is strictly nearer than the agent itself.

    Agent i's line visits cell offsets ``o + s * step`` (integer s) from i's cell. With u the
    vector from p_i to a cell centre and g = p_j - p_i, ``|u|^2 - |u - g|^2 = 2 u.g - |g|^2`` is
    affine in s, ``alpha + beta * s``, and positive exactly where j is strictly nearer than i
    (pre-allocation, §3.2.1; a tie gives 0 and claims nothing). So each other agent claims a
    half-line, s > -alpha/beta (beta > 0) or s < -alpha/beta (beta < 0), and all of them together
    claim ``{s >= lo} | {s <= hi}``: the work is per line, not per cell. An agent j on top of i
    has alpha = beta = 0 (ratio NaN): a tie everywhere, it claims nothing.

    alpha, beta [N - 1, L, N_i, B] (broadcastable): the other agents j lead, so the reduction
    over them is a few vector operations. beta == 0 (j level with the line) gives ratio +-inf, claiming all or nothing;
    division and copysign agree on the sign of a zero, so -0.0 lands on the same answer. Returns lo, hi [L, N_i, B] float64 integers
    or +-inf (+inf / -inf: nothing claimed on that side).
    """
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = alpha / beta  # beta == 0: +inf (claims all), -inf (none) or NaN (none)
    # side = +inf where beta >= 0, -inf where beta < 0: min / max with it keeps the ratios of one
    # side and sends the others out of the reduction (a NaN stays NaN, which fmax / fmin skip).
    side = np.copysign(np.inf, beta)
    from_ratio = np.fmax.reduce(np.minimum(ratio, side), axis=0, initial=-np.inf)  # beta >= 0
    upto_ratio = np.fmin.reduce(np.maximum(ratio, side), axis=0, initial=np.inf)  # beta < 0
    return 1.0 - np.ceil(from_ratio), -1.0 - np.floor(upto_ratio)  # [L, N_i, B] each


def _pair_geometry(pos_t: np.ndarray, agent_t: np.ndarray, others: np.ndarray, cell_m: float):
    """Terms of ``alpha`` and ``beta`` for agent i and each other agent j: [N - 1, 1, N_i, B].

    pos_t, agent_t [2, N, B]: positions and agent cells with the batch axis last, so that every
    operation here and in ``_claimed_half_lines`` runs over B contiguous values (a short inner
    axis such as N = 4 makes numpy several times slower). ``others`` [N - 1, N]: row r holds the
    r-th agent other than i. Returns 2 cell g_x, 2 cell g_y (g = p_j - p_i) and
    alpha0 = 2 u0.g - |g|^2 with u0 = centre of i's own cell - p_i; the unit axis is for lines.
    """
    u0 = (agent_t + 0.5) * cell_m - pos_t  # [2, N_i, B]
    g = (pos_t.take(others, axis=1) - pos_t[:, None])[:, :, None]  # [2, N - 1, 1, N_i, B]
    alpha0 = g[0] * (2.0 * u0[0] - g[0]) + g[1] * (2.0 * u0[1] - g[1])
    g *= 2.0 * cell_m
    return g[0], g[1], alpha0


def _claim_table(visual_cells: int) -> np.ndarray:
    """[(2l+3)^2, 2l+1] bool rows ``(dx >= lo) | (dx <= hi)`` for every clipped (lo, hi) pair.

    Looking a window row's claimed cells up by code is several times faster than comparing
    every cell of every row (sector features).
    """
    lm = visual_cells
    ends = np.arange(-lm - 1, lm + 2)  # [2l+3] clipped lo or hi
    dx = np.arange(-lm, lm + 1)
    rows = (dx >= ends[:, None, None]) | (dx <= ends[None, :, None])  # [lo, hi, dx]
    return rows.reshape(-1, 2 * lm + 1)


class ExplorationMap:
    """Batched shared exploration map over D and its 8-direction features (paper §3.2.1).

    ``last_visit`` and ``count`` are the maps the agents see: [B, C] shared, or [B, N, C] (one per
    agent) with ``comm_range_m``. ``shared_last_visit`` / ``shared_count`` are always the true team
    map [B, C] (the same arrays when there is no communication limit). With ``comm_range_m`` the
    per-agent maps are stored packed, one int64 ``last_visit << 32 | count`` per cell, so that
    recording and merging touch one array; ``last_visit`` and ``count`` are then read-only
    decoded copies.
    """

    def __init__(
        self,
        cfg: MapConfig,
        *,
        area_m: float,
        sonar_range_m: float,
        num_envs: int,
        num_agents: int,
    ) -> None:
        self.cfg = cfg
        self.cell_m = float(cfg.cell_m)
        self.memory_steps = int(cfg.map_memory_steps)
        self.visual_cells = int(cfg.visual_cells)
        self.num_envs = int(num_envs)
        self.num_agents = int(num_agents)
        self.nx = self.ny = grid_cells(area_m, self.cell_m)
        self.num_cells = self.nx * self.ny
        self.sonar_range_m = float(sonar_range_m)
        self._range2_m2 = self.sonar_range_m**2
        self._comm2_m2 = None if cfg.comm_range_m is None else float(cfg.comm_range_m) ** 2
        self._build_sonar_tables(sonar_reach(self.sonar_range_m, self.cell_m))
        b, n, c = self.num_envs, self.num_agents, self.num_cells
        self._last = np.full((b, c), NEVER, dtype=np.int32)  # the shared, true team map
        self._count = np.zeros((b, c), dtype=np.int32)
        if self._comm2_m2 is not None:
            self._key = np.full((b, n, c), NEVER_KEY, dtype=np.int64)  # each agent's own map
        # AUVs exploring each cell this step, zero between steps: counting into a kept buffer
        # beats a bincount of B * C fresh bins (3x at 1 024 environments).
        self._explorers = np.zeros(b * c, dtype=np.intp)
        # [N + 1] a cell's credit to each of its k explorers, 1 / k, indexed by k (k = 0 unused)
        self._share = np.concatenate([[np.inf], 1.0 / np.arange(1, n + 1)])
        self._build_view_tables()

    # ----------------------------------------------------------------- tables
    def _build_sonar_tables(self, reach: int) -> None:
        """Per-axis tables of the cells a sonar can explore, built once (``_sonar_cells``).

        Along either axis (the grid is square), the candidate cells of an AUV in cell a are
        a - h .. a + h; entry ``a + k`` of ``_line_centre_m`` is the centre of cell a - h + k,
        k = 0..2h, or inf off the grid (never in range). ``_candidate_base`` [S, B, 1] holds,
        for each of the S = (2h + 1)^2 candidates, its offset from the AUV's cell in the raveled
        [B, C] map, environment included.
        """
        b, n, side = self.num_envs, self.num_agents, 2 * reach + 1
        self._stencil = np.arange(side)[:, None, None, None]  # [2h+1, 1, 1, 1]
        line = np.arange(-reach, self.nx + reach)  # [nx + 2h] cell along an axis
        centre_m = (line + 0.5) * self.cell_m
        centre_m[(line < 0) | (line >= self.nx)] = np.inf
        self._line_centre_m = centre_m
        offset = np.arange(-reach, reach + 1)
        stencil_flat = offset[:, None] * self.nx + offset  # [2h+1 (y), 2h+1 (x)]
        env_first = np.arange(b) * self.num_cells  # [B] where each map starts
        self._candidate_base = stencil_flat.reshape(-1, 1, 1) + env_first[:, None]  # [S, B, 1]
        # Flat candidate k = (s, env, agent) belongs to env_agent = k % (B N), in env_of[it].
        self._candidate_env_agent = np.arange(side * side * b * n) % (b * n)  # [S B N]
        self._env_of = np.arange(b * n) // n  # [B N]
        self._flat_stride = np.array([1, self.nx])  # [2]: (ix, iy) . this = flat index
        self._max_cell = np.array([self.nx - 1, self.ny - 1])  # [2]

    def _build_view_tables(self) -> None:
        """Index tables for the features, built once.

        Each ``features`` call first writes one remembered flag per cell of each view ("plane": the
        shared map or one agent's own; bools, 4x less memory to gather from than the records).
        Rays read it at flat offsets, gathered as [l, 8, N, B] so that every later operation runs
        over long vectors and the mean is l vector additions. Sectors read a window of side
        2 l_m + 1 from a copy padded by l_m cells of True on every side (outside D counts as
        explored), so no bounds test is needed.
        """
        b, n, lm = self.num_envs, self.num_agents, self.visual_cells
        planes = b if self._comm2_m2 is None else b * n
        plane = np.arange(b)[:, None] if self._comm2_m2 is None else np.arange(b * n).reshape(b, n)
        self._plane = np.broadcast_to(plane, (b, n))  # [B, N] plane of agent i's view
        if self.cfg.features == "rays":
            self._rem = np.zeros((planes, self.ny, self.nx), dtype=bool)
            self._rem_inner = self._rem
            # Work buffers for the largest temporaries (reused: no fresh pages every call).
            self._ray_idx = np.empty((lm, NUM_DIRECTIONS, n, b), dtype=np.intp)
            self._ray_seen = np.empty((lm, NUM_DIRECTIONS, n, b), dtype=bool)
            self._ray_claimed = np.empty((lm, NUM_DIRECTIONS, n, b), dtype=bool)
        else:
            self._rem = np.ones((planes, self.ny + 2 * lm, self.nx + 2 * lm), dtype=bool)
            self._rem_inner = self._rem[:, lm : lm + self.ny, lm : lm + self.nx]
        k = np.arange(1, lm + 1)
        ray_flat = k[:, None] * (RAY_STEPS[:, 1] * self.nx + RAY_STEPS[:, 0])  # [l, 8]
        self._ray_flat = ray_flat[:, :, None, None]  # [l, 8, 1, 1] offsets in a plane
        self._ray_k = k.astype(np.int32)[:, None, None, None]  # [l, 1, 1, 1]
        # Cells from the agent's cell to the edge a ray heads for, per axis: the agent's index
        # heading down the axis, n - 1 minus it heading up, l along the other axis (the ray
        # cannot leave the grid within l). Rows of _room [5, N, B]: ax, ay, nx - 1 - ax,
        # ny - 1 - ay, l; ray d reads rows _room_x[d] and _room_y[d].
        self._room = np.empty((5, n, b), dtype=np.int64)
        self._room[4] = lm
        self._room_last = np.array([self.nx - 1, self.ny - 1])[:, None, None]  # [2, 1, 1]
        self._room_x = np.select([RAY_STEPS[:, 0] < 0, RAY_STEPS[:, 0] > 0], [0, 2], 4)  # [8]
        self._room_y = np.select([RAY_STEPS[:, 1] < 0, RAY_STEPS[:, 1] > 0], [1, 3], 4)  # [8]
        others = [[j for j in range(n) if j != i] for i in range(n)]
        self._others = np.array(others, dtype=np.intp).reshape(n, n - 1).T  # [N - 1, N]
        self._sector_order, self._sector_starts, sizes = sector_groups(lm)
        self._sector_sizes = sizes.astype(np.float32)  # [8]
        self._row_dy = np.arange(-lm, lm + 1, dtype=np.float64)[:, None, None]  # [rows, 1, 1]
        self._claim_rows = _claim_table(lm)  # [(2l+3)^2, 2l+1]

    # ------------------------------------------------------------------ state
    @property
    def last_visit(self) -> np.ndarray:
        """[B, C] (or [B, N, C] with comm_range_m) int32 step of the last exploration, or NEVER."""
        if self._comm2_m2 is None:
            return self._last
        return _read_only((self._key >> _COUNT_BITS).astype(np.int32))

    @property
    def count(self) -> np.ndarray:
        """Same shape as ``last_visit``: explorations counted since the value was last zero."""
        if self._comm2_m2 is None:
            return self._count
        return _read_only((self._key & _COUNT_MASK).astype(np.int32))

    @property
    def shared_last_visit(self) -> np.ndarray:
        """[B, C] int32 last exploration step of the true team map."""
        return self._last

    @property
    def shared_count(self) -> np.ndarray:
        """[B, C] int32 exploration count of the true team map."""
        return self._count

    def _state_names(self) -> tuple[str, ...]:
        return ("_last", "_count") if self._comm2_m2 is None else ("_last", "_count", "_key")

    def state_dict(self) -> dict[str, np.ndarray]:
        """The maps as plain arrays (see :mod:`matsmi.sim.statedict`)."""
        return {
            name.lstrip("_"): value
            for name, value in save_arrays(self, self._state_names()).items()
        }

    def load_state_dict(self, state: dict) -> None:
        names = self._state_names()
        if not isinstance(state, dict):
            raise DataError("exploration map state must be a dict of arrays")
        load_arrays(self, {f"_{k}": v for k, v in state.items()}, names)

    def reset(self, env_mask: np.ndarray) -> None:
        """Clear the maps of the environments where ``env_mask`` [B] is True."""
        mask = np.asarray(env_mask, dtype=bool)
        self._last[mask] = NEVER
        self._count[mask] = 0
        if self._comm2_m2 is not None:
            self._key[mask] = NEVER_KEY

    def _steps(self, t: np.ndarray) -> np.ndarray:
        """The step per environment as int64 [B] (a scalar is broadcast)."""
        t = np.asarray(t, dtype=np.int64)
        return t if t.shape == (self.num_envs,) else np.broadcast_to(t, (self.num_envs,))

    def _check_pos(self, pos_m: np.ndarray) -> np.ndarray:
        """Positions as float64 [B, N, 2], or a ValueError naming the expected shape."""
        pos = np.asarray(pos_m, dtype=np.float64)
        if pos.shape != (self.num_envs, self.num_agents, 2):
            raise ValueError(
                f"pos_m has shape {pos.shape}, expected [B, N, 2] = "
                f"({self.num_envs}, {self.num_agents}, 2)"
            )
        return pos

    def agent_cells(self, pos_m: np.ndarray) -> np.ndarray:
        """[B, N, 2] int64 (ix, iy) of each AUV's cell: floor(pos / cell) clipped into the grid."""
        # Truncation equals floor for pos >= 0, and sends every pos < 0 to a cell <= 0 as floor
        # does, so after the clip no floor is needed.
        cell = (pos_m / self.cell_m).astype(np.int64)
        return np.minimum(np.maximum(cell, 0), self._max_cell)

    # ----------------------------------------------------------------- update
    def _sonar_cells(self, pos_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Cells each AUV explores: indices into the raveled [B, C] map [S, B, N] (meaningful
        where they hit) and a hit mask [S, B, N].

        Hit = inside the grid and centre within range (squared distances, inclusive), over the
        S = (2 h + 1)^2 candidate cells around the AUV's cell. Squared distances are separable,
        dx^2 + dy^2, so each axis is done once on [2h+1, B, N] and the square is one broadcast
        add; a candidate column or row off the grid gets dx^2 = inf and never hits. Both axes
        are read from the line table at once (``_build_sonar_tables``).
        """
        agent = self.agent_cells(pos_m)  # [B, N, 2]
        gap_m = self._line_centre_m[agent + self._stencil] - pos_m  # [2h+1, B, N, 2]
        gap2 = gap_m * gap_m
        hit = gap2[:, None, ..., 1] + gap2[None, :, ..., 0] <= self._range2_m2
        s = hit.shape[0] * hit.shape[1]  # hit [2h+1 (y), 2h+1 (x), B, N]
        cells = agent @ self._flat_stride + self._candidate_base  # [S, B, N]
        return cells, hit.reshape(s, *hit.shape[2:])

    def _record(
        self, last: np.ndarray, count: np.ndarray, idx: np.ndarray, t_idx: np.ndarray
    ) -> np.ndarray:
        """Explore the flat cells ``idx`` of ``last``/``count`` (raveled) at steps ``t_idx``.

        Returns whether each was remembered just before. Duplicate indices (one cell explored by
        several AUVs) read the same old value and write the same new one: one increment per step.
        """
        remembered = last[idx] > t_idx - self.memory_steps
        count[idx] = count[idx] * remembered + 1  # one more if remembered, else a first
        last[idx] = t_idx
        return remembered

    def update(self, pos_m: np.ndarray, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Record the explorations of step t; return (new_cells, revisited_cells) [B, N] float64.

        pos_m [B, N, 2] true positions after the move of step t; t [B] the step just taken.
        """
        return self.record_step(self._check_pos(pos_m), self._steps(t))

    def record_step(self, pos_m: np.ndarray, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`update` for a caller whose arrays are already right: pos_m float64 [B, N, 2],
        t int64 [B] (the world, every step; the checks are a few per cent of a small batch's
        step)."""
        b, n, c = self.num_envs, self.num_agents, self.num_cells
        cells, hit = self._sonar_cells(pos_m)  # [S, B, N]
        where = hit.reshape(-1).nonzero()[0]  # [H] explorations (stencil cell, env, agent)
        env_agent = self._candidate_env_agent[where]  # [H] flat (env, agent) index
        env = self._env_of[env_agent]  # [H]
        shared = cells.reshape(-1)[where]  # [H] into the raveled [B, C]
        np.add.at(self._explorers, shared, 1)
        share = self._share[self._explorers[shared]]  # [H] 1 / (AUVs on that cell)
        self._explorers[shared] = 0
        remembered = self._record(self._last.reshape(-1), self._count.reshape(-1), shared, t[env])
        # One weighted count for both: bins [0, B N) new cells, [B N, 2 B N) revisits.
        credit = np.bincount(env_agent + remembered * (b * n), weights=share, minlength=2 * b * n)
        new, revisited = credit[: b * n], credit[b * n :]
        if self._comm2_m2 is not None:
            own = shared + (env_agent - env) * c  # [H] into the raveled [B, N, C]
            self._record_packed(own, t[env])
            self._merge_neighbours(pos_m)
        return new.reshape(b, n), revisited.reshape(b, n)

    def _record_packed(self, idx: np.ndarray, t_idx: np.ndarray) -> None:
        """``_record`` on the packed per-agent maps: flat cells ``idx`` of [B, N, C] at ``t_idx``.

        A record is remembered iff its last_visit > t - t_m, i.e. its key exceeds the key of
        (t - t_m, any count). Each agent's stencil cells are distinct: no duplicate indices.
        """
        key = self._key.reshape(-1)
        old = key[idx]
        remembered = old > (((t_idx - self.memory_steps) << _COUNT_BITS) | _COUNT_MASK)
        key[idx] = (t_idx << _COUNT_BITS) | np.where(remembered, (old & _COUNT_MASK) + 1, 1)

    def _merge_neighbours(self, pos_m: np.ndarray) -> None:
        """Each agent takes, per cell, the latest record among itself and its neighbours in range.

        With records packed (last_visit high, count low) the lexicographic "later visit, then
        larger count" is one masked max over the neighbour axis, reduced from a broadcast view
        (no [B, N, N, C] copy). All agents read the maps as recorded this step: one hop per step.
        """
        b, n, c = self._key.shape
        gap = pos_m[:, :, None, :] - pos_m[:, None, :, :]  # [B, N, N, 2]
        near = np.einsum("bijk,bijk->bij", gap, gap) <= self._comm2_m2  # [B, N, N], diagonal True
        self._key = np.maximum.reduce(
            np.broadcast_to(self._key[:, None, :, :], (b, n, n, c)),
            axis=2,
            where=near[..., None],
            initial=np.iinfo(np.int64).min,
        )  # [B, N, C]

    # ------------------------------------------------------------- read-outs
    def _threshold(self, t: np.ndarray) -> np.ndarray:
        """[B] int32 oldest remembered step: a cell is remembered iff last_visit > this."""
        return (self._steps(t) - self.memory_steps).astype(np.int32)

    def values(self, t: np.ndarray) -> np.ndarray:
        """[B, C] int32 remembered counts of the shared map (0 once t - last_visit >= t_m)."""
        remembered = self._last > self._threshold(t)[:, None]
        return np.where(remembered, self._count, 0).astype(np.int32)

    def recency(self, t: np.ndarray) -> np.ndarray:
        """[B, ny, nx] float32: 1 - (t - last_visit) / t_m where remembered, else 0 (rendering)."""
        age = self._steps(t)[:, None] - self._last  # [B, C] int64
        fresh = np.where(age < self.memory_steps, 1.0 - age / self.memory_steps, 0.0)
        return fresh.astype(np.float32).reshape(self.num_envs, self.ny, self.nx)

    def explored_view(self, pos_m: np.ndarray, t: np.ndarray) -> np.ndarray:
        """[B, N, ny, nx] bool: e of every cell of D in each agent's view, for rendering.

        The rule the features read within l_m (remembered, or pre-allocated to another agent),
        over the whole grid and from plain squared distances: it is not on the hot path.
        """
        pos_m = self._check_pos(pos_m)
        b, n, shape = self.num_envs, self.num_agents, (self.ny, self.nx)
        last = self.last_visit.reshape(b, -1, *shape)  # [B, N or 1, ny, nx]
        seen = np.broadcast_to(last > self._threshold(t)[:, None, None, None], (b, n, *shape))
        if self.cfg.preallocate and n > 1:
            x_m = (np.arange(self.nx) + 0.5) * self.cell_m
            y_m = (np.arange(self.ny) + 0.5) * self.cell_m
            dx_m = x_m - pos_m[..., 0, None, None]  # [B, N, 1, nx]
            dy_m = y_m[:, None] - pos_m[..., 1, None, None]  # [B, N, ny, 1]
            dist2_m2 = dx_m * dx_m + dy_m * dy_m  # [B, N, ny, nx]
            seen = seen | (dist2_m2 > dist2_m2.min(axis=1, keepdims=True))
        return np.array(seen)

    def features(self, pos_m: np.ndarray, t: np.ndarray) -> np.ndarray:
        """[B, N, 8] float32 in [0, 1]: per direction, the fraction of explored cells in view."""
        pos_m = self._check_pos(pos_m)
        threshold = self._threshold(t)  # [B]
        if self._comm2_m2 is None:
            records = self._last  # [B, C]: remembered iff record > threshold
        else:
            records = self._key.reshape(-1, self.num_cells)  # [B N, C] packed
            plane_threshold = np.repeat(threshold, self.num_agents).astype(np.int64)  # [B N]
            threshold = (plane_threshold << _COUNT_BITS) | _COUNT_MASK  # beats any count
        agent_t = np.ascontiguousarray(self.agent_cells(pos_m).transpose(2, 1, 0))  # [2, N, B]
        pair = None
        if self.cfg.preallocate and self.num_agents > 1:
            pos_t = np.ascontiguousarray(pos_m.transpose(2, 1, 0))  # [2, N, B]
            pair = _pair_geometry(pos_t, agent_t, self._others, self.cell_m)
        remembered = self._rem_inner  # [planes, ny, nx] view into the buffer the features read
        np.greater(records.reshape(remembered.shape), threshold[:, None, None], out=remembered)
        if self.cfg.features == "rays":
            return self._ray_features(agent_t, pair)
        return self._sector_features(agent_t, pair)

    def _ray_features(self, agent_t: np.ndarray, pair) -> np.ndarray:
        """The 8 ray means: e at k * step_d, k = 1..l_m, in each agent's view. [B, N, 8].

        A ray leaves the grid after ``room`` cells (the distance to the edge it heads for); from
        k = room + 1 on its cells count as explored, which is one more "claimed from k on" bound
        next to pre-allocation's, so off-grid reads (clipped, meaningless) are all overwritten.
        """
        lm, nx, ny = self.visual_cells, self.nx, self.ny
        ax, ay = agent_t  # [N, B]
        base = (self._plane.T * ny + ay) * nx + ax  # [N, B]
        idx = np.add(base, self._ray_flat, out=self._ray_idx)  # [l, 8, N, B]
        seen = self._rem.reshape(-1).take(idx, mode="clip", out=self._ray_seen)
        room = self._room  # [5, N, B], rows as in _build_view_tables
        room[:2] = agent_t
        np.subtract(self._room_last, agent_t, out=room[2:4])
        room_x, room_y = room.take(self._room_x, axis=0), room.take(self._room_y, axis=0)
        lower = np.minimum(room_x, room_y) + 1.0  # [8, N, B]: off the grid from k = lower on
        k = self._ray_k
        if pair is not None:
            gx, gy, alpha0 = pair
            # Directions 0..3 are lines through the agent with s = k; 4..7 the same lines, s = -k.
            beta = np.concatenate([gx, gx + gy, gy, gy - gx], axis=1)  # [N - 1, 4, N_i, B]
            lo, hi = _claimed_half_lines(alpha0, beta)  # [4, N, B]
            lower = np.minimum(lower, np.concatenate([lo, -hi]))  # claimed from k on
            upper = np.minimum(np.maximum(np.concatenate([hi, -lo]), 0), lm + 1).astype(np.int32)
            seen |= np.less_equal(k, upper, out=self._ray_claimed)  # claimed up to k
        lower = np.minimum(np.maximum(lower, 0), lm + 1).astype(np.int32)
        seen |= np.greater_equal(k, lower, out=self._ray_claimed)
        counts = seen.sum(axis=0, dtype=np.uint8 if lm < 256 else np.int64)  # [8, N, B]
        means = counts.astype(np.float32) / np.float32(lm)
        return np.ascontiguousarray(means.transpose(2, 1, 0))  # [B, N, 8]

    def _sector_features(self, agent_t: np.ndarray, pair) -> np.ndarray:
        """The 8 sector means over the (2 l_m + 1)^2 window of each agent's view. [B, N, 8]."""
        b, n, lm = self.num_envs, self.num_agents, self.visual_cells
        side = 2 * lm + 1
        windows = np.lib.stride_tricks.sliding_window_view(self._rem, (side, side), (1, 2))
        seen = windows[self._plane.T, agent_t[1], agent_t[0]]  # [N, B, rows, cols]
        if pair is not None:
            gx, gy, alpha0 = pair
            # Window row dy is the line (0, dy) + s * (1, 0), s = dx.
            lo, hi = _claimed_half_lines(alpha0 + gy * self._row_dy, gx)  # [rows, N, B]
            lo = np.clip(lo, -lm - 1, lm + 1) + (lm + 1)
            hi = np.clip(hi, -lm - 1, lm + 1) + (lm + 1)
            code = (lo * (side + 2) + hi).astype(np.intp).transpose(1, 2, 0)  # [N, B, rows]
            seen |= self._claim_rows.take(code, axis=0)  # [N, B, rows, cols]
        explored = seen.reshape(n * b, side * side).view(np.uint8)
        grouped = explored.take(self._sector_order, axis=1)  # [N B, cells by sector]
        counts = np.add.reduceat(grouped, self._sector_starts, axis=1, dtype=np.int32)  # [N B, 8]
        means = (counts.astype(np.float32) / self._sector_sizes).reshape(n, b, NUM_DIRECTIONS)
        return np.ascontiguousarray(means.transpose(1, 0, 2))  # [B, N, 8]
