"""The MATSMI exploration map and its 8-direction features (paper §3.2.1; DESIGN §3).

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
    never decay the whole map (DESIGN §3).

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
tables (sonar stencil, ray and sector offsets) are built once in ``__init__``.
"""

from __future__ import annotations

import math

import numpy as np

from matsmi.config import MapConfig

NEVER = -(2**30)
"""``last_visit`` of a cell never explored (far enough below any step for ``t - NEVER`` to fit)."""

NUM_DIRECTIONS = 8

RAY_STEPS = np.array([(1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1)])
"""Unit cell step (dx, dy) of direction d = 0..7, at 45° * d from the x axis."""

_COUNT_BITS = 32


def grid_cells(area_m: float, cell_m: float) -> int:
    """Cells per side covering [0, area_m]: ceil(area / cell), robust to float round-off."""
    return max(1, math.ceil(area_m / cell_m - 1e-9))


def sonar_stencil(sonar_range_m: float, cell_m: float) -> np.ndarray:
    """Cell offsets [S, 2] whose centre can be within sonar range of a point in the AUV's cell.

    A point anywhere in its cell (fraction f in [0, 1] per axis) is at least max(0, |d| - 1/2)
    cells from the centre of the cell d cells away; offsets whose nearest possible distance exceeds
    the range are dropped. The exact test against the true position is made every step.
    """
    reach = int(math.ceil(sonar_range_m / cell_m + 0.5)) + 1
    d = np.arange(-reach, reach + 1)
    dx, dy = np.meshgrid(d, d, indexing="xy")
    gap_x = np.maximum(0.0, np.abs(dx) - 0.5) * cell_m
    gap_y = np.maximum(0.0, np.abs(dy) - 0.5) * cell_m
    keep = gap_x**2 + gap_y**2 <= sonar_range_m**2 * (1 + 1e-9)
    return np.stack([dx[keep], dy[keep]], axis=1)  # [S, 2]


def sector_of(dx: np.ndarray, dy: np.ndarray) -> np.ndarray:
    """Sector d = floor((atan2(dy, dx) + 22.5°) / 45°) mod 8 of cell offsets (dx, dy)."""
    angle = np.arctan2(dy, dx) + np.pi / NUM_DIRECTIONS
    return np.floor(angle / (2 * np.pi / NUM_DIRECTIONS)).astype(np.int64) % NUM_DIRECTIONS


def sector_weights(visual_cells: int) -> np.ndarray:
    """[(2 l + 1)^2, 8] float32 weights: 1/|sector| for each cell of the square, 0 for the centre.

    Rows follow the window layout (row = dy + l, column = dx + l, row-major), so a flattened 0/1
    window times these weights gives the 8 sector means in one matrix product.
    """
    side = 2 * visual_cells + 1
    d = np.arange(-visual_cells, visual_cells + 1)
    dx, dy = np.meshgrid(d, d, indexing="xy")  # [side, side]: row = dy, column = dx
    sector = sector_of(dx, dy).reshape(-1)
    weights = np.zeros((side * side, NUM_DIRECTIONS))
    weights[np.arange(side * side), sector] = 1.0
    weights[visual_cells * side + visual_cells] = 0.0  # the agent's own cell
    weights /= weights.sum(axis=0, keepdims=True)
    return weights.astype(np.float32)


def _claimed_half_lines(alpha: np.ndarray, beta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Where along lines of cells some other agent is strictly nearer than the agent itself.

    Agent i's line visits cell offsets ``o + s * step`` (integer s) from i's cell. With u the
    vector from p_i to a cell centre and g = p_j - p_i, ``|u|^2 - |u - g|^2 = 2 u.g - |g|^2`` is
    affine in s, ``alpha + beta * s``, and positive exactly where j is strictly nearer than i
    (pre-allocation, §3.2.1; a tie gives 0 and claims nothing). So each other agent claims a
    half-line of s and all of them together claim ``{s >= lo} | {s <= hi}``: the work is per line,
    [B, N, N, lines], not per cell. Agent j = i has alpha = beta = 0 (root NaN): it claims nothing.

    alpha, beta [B, N, N, L] (broadcastable; beta must not be -0.0). Returns lo, hi [B, N, L]
    float64, +-inf when unbounded, NaN when nothing is claimed on that side.
    """
    with np.errstate(divide="ignore", invalid="ignore"):
        root = -alpha / beta  # beta == 0: -inf (claims all), +inf (none) or NaN (none)
    lo = np.fmin.reduce(np.where(beta >= 0, root, np.inf), axis=2)  # [B, N, L]
    hi = np.fmax.reduce(np.where(beta < 0, root, -np.inf), axis=2)
    return np.floor(lo) + 1.0, np.ceil(hi) - 1.0


def _pair_geometry(pos_m: np.ndarray, agent: np.ndarray, cell_m: float):
    """Terms of ``alpha`` for every ordered pair (i, j), all [B, N, N].

    Returns g_x, g_y (p_j - p_i) and alpha0 = 2 u0.g - |g|^2, u0 = centre of i's cell - p_i.
    """
    u0_m = (agent + 0.5) * cell_m - pos_m  # [B, N, 2]
    gx = pos_m[:, None, :, 0] - pos_m[:, :, None, 0]  # [B, N, N]
    gy = pos_m[:, None, :, 1] - pos_m[:, :, None, 1]
    alpha0 = gx * (2.0 * u0_m[..., 0, None] - gx) + gy * (2.0 * u0_m[..., 1, None] - gy)
    return gx, gy, alpha0


class ExplorationMap:
    """Batched shared exploration map over D and its 8-direction features (paper §3.2.1).

    ``last_visit`` and ``count`` are the maps the agents see: [B, C] shared, or [B, N, C] (one per
    agent) with ``comm_range_m``. ``shared_last_visit`` / ``shared_count`` are always the true team
    map [B, C] (the same arrays when there is no communication limit).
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
        self._stencil = sonar_stencil(self.sonar_range_m, self.cell_m)  # [S, 2]
        b, n, c = self.num_envs, self.num_agents, self.num_cells
        view_shape = (b, c) if self._comm2_m2 is None else (b, n, c)
        self.last_visit = np.full(view_shape, NEVER, dtype=np.int32)
        self.count = np.zeros(view_shape, dtype=np.int32)
        if self._comm2_m2 is not None:
            self._shared_last = np.full((b, c), NEVER, dtype=np.int32)
            self._shared_count = np.zeros((b, c), dtype=np.int32)
        self._build_view_tables()

    # ----------------------------------------------------------------- tables
    def _build_view_tables(self) -> None:
        """Index tables for update and features, built once.

        The remembered grid is padded by l_m cells of True on every side (outside D counts as
        explored), so every cell in view of any agent is read with no bounds test. Rays are
        gathered as [l, B, N, 8] so their mean is l vector additions.
        """
        b, n, lm = self.num_envs, self.num_agents, self.visual_cells
        self._env_base = (np.arange(b) * self.num_cells)[:, None, None]  # [B, 1, 1]
        self._pad_w = self.nx + 2 * lm
        self._pad_h = self.ny + 2 * lm
        planes = b if self._comm2_m2 is None else b * n
        self._rem_pad = np.ones((planes, self._pad_h, self._pad_w), dtype=bool)
        self._rem_inner = self._rem_pad[:, lm : lm + self.ny, lm : lm + self.nx]
        plane = np.arange(b)[:, None] if self._comm2_m2 is None else np.arange(b * n).reshape(b, n)
        self._plane = np.broadcast_to(plane, (b, n))  # [B, N] plane of agent i's view
        k = np.arange(1, lm + 1)
        self._ray_flat = (k[:, None] * (RAY_STEPS[:, 1] * self._pad_w + RAY_STEPS[:, 0]))[
            :, None, None, :
        ]  # [l, 1, 1, 8] offsets in the padded plane
        self._ray_k = k.astype(np.float64)[:, None, None, None]  # [l, 1, 1, 1]
        self._sector_w = sector_weights(lm)  # [(2l+1)^2, 8]
        self._row_dy = np.arange(-lm, lm + 1, dtype=np.float64)  # [2l+1] window rows
        self._row_dx = self._row_dy  # [2l+1] window columns

    # ------------------------------------------------------------------ state
    @property
    def shared_last_visit(self) -> np.ndarray:
        """[B, C] int32 last exploration step of the true team map."""
        return self.last_visit if self._comm2_m2 is None else self._shared_last

    @property
    def shared_count(self) -> np.ndarray:
        """[B, C] int32 exploration count of the true team map."""
        return self.count if self._comm2_m2 is None else self._shared_count

    def reset(self, env_mask: np.ndarray) -> None:
        """Clear the maps of the environments where ``env_mask`` [B] is True."""
        mask = np.asarray(env_mask, dtype=bool)
        self.last_visit[mask] = NEVER
        self.count[mask] = 0
        if self._comm2_m2 is not None:
            self._shared_last[mask] = NEVER
            self._shared_count[mask] = 0

    def _steps(self, t: np.ndarray) -> np.ndarray:
        """The step per environment as int64 [B] (a scalar is broadcast)."""
        return np.broadcast_to(np.asarray(t, dtype=np.int64), (self.num_envs,))

    def _check_pos(self, pos_m: np.ndarray) -> np.ndarray:
        """Positions as float64 [B, N, 2]; ``+ 0.0`` turns -0.0 into 0.0 (see pre-allocation)."""
        pos = np.asarray(pos_m, dtype=np.float64) + 0.0
        if pos.shape != (self.num_envs, self.num_agents, 2):
            raise ValueError(
                f"pos_m has shape {pos.shape}, expected [B, N, 2] = "
                f"({self.num_envs}, {self.num_agents}, 2)"
            )
        return pos

    def agent_cells(self, pos_m: np.ndarray) -> np.ndarray:
        """[B, N, 2] int64 (ix, iy) of each AUV's cell: floor(pos / cell) clipped into the grid."""
        cell = np.floor(pos_m / self.cell_m).astype(np.int64)
        np.clip(cell[..., 0], 0, self.nx - 1, out=cell[..., 0])
        np.clip(cell[..., 1], 0, self.ny - 1, out=cell[..., 1])
        return cell

    # ----------------------------------------------------------------- update
    def _sonar_cells(self, pos_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Cells each AUV explores: flat indices [B, N, S] and a hit mask [B, N, S].

        Hit = inside the grid and centre within range (squared distances, inclusive).
        """
        agent = self.agent_cells(pos_m)  # [B, N, 2]
        ix = agent[..., 0:1] + self._stencil[:, 0]  # [B, N, S]
        iy = agent[..., 1:2] + self._stencil[:, 1]
        dx_m = (ix + 0.5) * self.cell_m - pos_m[..., 0:1]
        dy_m = (iy + 0.5) * self.cell_m - pos_m[..., 1:2]
        hit = dx_m * dx_m + dy_m * dy_m <= self._range2_m2
        hit &= (ix >= 0) & (ix < self.nx) & (iy >= 0) & (iy < self.ny)
        flat = np.clip(iy, 0, self.ny - 1) * self.nx + np.clip(ix, 0, self.nx - 1)
        return flat, hit

    def _record(
        self, last: np.ndarray, count: np.ndarray, idx: np.ndarray, t_idx: np.ndarray
    ) -> np.ndarray:
        """Explore the flat cells ``idx`` of ``last``/``count`` (raveled) at steps ``t_idx``.

        Returns whether each was remembered just before. Duplicate indices (one cell explored by
        several AUVs) read the same old value and write the same new one: one increment per step.
        """
        remembered = last[idx] > t_idx - self.memory_steps
        count[idx] = np.where(remembered, count[idx] + 1, 1)
        last[idx] = t_idx
        return remembered

    def update(self, pos_m: np.ndarray, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Record the explorations of step t; return (new_cells, revisited_cells) [B, N] float64.

        pos_m [B, N, 2] true positions after the move of step t; t [B] the step just taken.
        """
        pos_m = self._check_pos(pos_m)
        t = self._steps(t)
        b, n, c = self.num_envs, self.num_agents, self.num_cells
        flat, hit = self._sonar_cells(pos_m)  # [B, N, S]
        s = flat.shape[-1]
        where = np.flatnonzero(hit)  # [H] explorations (agent, cell) this step
        cell = (flat + self._env_base).reshape(-1)[where]  # [H] into the raveled [B, C]
        t_hit = t[where // (n * s)]  # [H]
        explorers = np.bincount(cell, minlength=b * c)[cell]  # [H] AUVs exploring that cell
        share = 1.0 / explorers
        remembered = self._record(
            self.shared_last_visit.reshape(-1), self.shared_count.reshape(-1), cell, t_hit
        )
        agent = where // s  # [H] flat (env, agent) index
        revisited = np.bincount(agent, weights=share * remembered, minlength=b * n)
        new = np.bincount(agent, weights=share, minlength=b * n) - revisited
        if self._comm2_m2 is not None:
            own = (cell - (where // (n * s)) * c) + agent * c  # [H] into the raveled [B, N, C]
            self._record(self.last_visit.reshape(-1), self.count.reshape(-1), own, t_hit)
            self._merge_neighbours(pos_m)
        return new.reshape(b, n), revisited.reshape(b, n)

    def _merge_neighbours(self, pos_m: np.ndarray) -> None:
        """Each agent takes, per cell, the latest record among itself and its neighbours in range.

        Records are packed into one int64 key (last_visit high, count low) so the lexicographic
        "later visit, then larger count" is one masked max over the neighbour axis, reduced from a
        broadcast view (no [B, N, N, C] copy).
        """
        b, n, c = self.count.shape
        gap = pos_m[:, :, None, :] - pos_m[:, None, :, :]  # [B, N, N, 2]
        near = np.einsum("bijk,bijk->bij", gap, gap) <= self._comm2_m2  # [B, N, N], diagonal True
        key = (self.last_visit.astype(np.int64) << _COUNT_BITS) | self.count  # [B, N, C]
        merged = np.maximum.reduce(
            np.broadcast_to(key[:, None, :, :], (b, n, n, c)),
            axis=2,
            where=near[..., None],
            initial=np.iinfo(np.int64).min,
        )  # [B, N, C]
        self.last_visit[...] = merged >> _COUNT_BITS
        self.count[...] = merged & ((1 << _COUNT_BITS) - 1)

    # ------------------------------------------------------------- read-outs
    def _threshold(self, t: np.ndarray) -> np.ndarray:
        """[B] int32 oldest remembered step: a cell is remembered iff last_visit > this."""
        return (self._steps(t) - self.memory_steps).astype(np.int32)

    def values(self, t: np.ndarray) -> np.ndarray:
        """[B, C] int32 remembered counts of the shared map (0 once t - last_visit >= t_m)."""
        remembered = self.shared_last_visit > self._threshold(t)[:, None]
        return np.where(remembered, self.shared_count, 0).astype(np.int32)

    def recency(self, t: np.ndarray) -> np.ndarray:
        """[B, ny, nx] float32: 1 - (t - last_visit) / t_m where remembered, else 0 (rendering)."""
        age = self._steps(t)[:, None] - self.shared_last_visit  # [B, C] int64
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
        threshold = self._threshold(t)
        if self._comm2_m2 is not None:
            threshold = np.repeat(threshold, self.num_agents)
        last = self.last_visit.reshape(-1, self.ny, self.nx)  # [planes, ny, nx]
        np.greater(last, threshold[:, None, None], out=self._rem_inner)
        agent = self.agent_cells(pos_m)  # [B, N, 2]
        pair = None
        if self.cfg.preallocate and self.num_agents > 1:
            pair = _pair_geometry(pos_m, agent, self.cell_m)
        if self.cfg.features == "rays":
            return self._ray_features(agent, pair)
        return self._sector_features(agent, pair)

    def _ray_features(self, agent: np.ndarray, pair) -> np.ndarray:
        """The 8 ray means: e at k * step_d, k = 1..l_m, in each agent's view. [B, N, 8]."""
        lm = self.visual_cells
        base = (self._plane * self._pad_h + agent[..., 1] + lm) * self._pad_w + agent[..., 0] + lm
        seen = np.take(self._rem_pad.reshape(-1), base[..., None] + self._ray_flat)  # [l, B, N, 8]
        if pair is not None:
            gx, gy, alpha0 = pair
            # Directions 0..3 are lines through the agent with s = k; 4..7 the same lines, s = -k.
            beta = (2.0 * self.cell_m) * np.stack([gx, gx + gy, gy, gy - gx], axis=-1)
            lo, hi = _claimed_half_lines(alpha0[..., None], beta)  # [B, N, 4]
            lower = np.concatenate([lo, -hi], axis=-1)  # [B, N, 8]: claimed where k >= lower
            upper = np.concatenate([hi, -lo], axis=-1)  # or where k <= upper
            k = self._ray_k
            seen |= k >= lower
            seen |= k <= upper
        counts = seen.sum(axis=0, dtype=np.uint8 if lm < 256 else np.int64)  # [B, N, 8]
        return counts.astype(np.float32) / np.float32(lm)

    def _sector_features(self, agent: np.ndarray, pair) -> np.ndarray:
        """The 8 sector means over the (2 l_m + 1)^2 window of each agent's view. [B, N, 8]."""
        b, n, side = self.num_envs, self.num_agents, 2 * self.visual_cells + 1
        windows = np.lib.stride_tricks.sliding_window_view(self._rem_pad, (side, side), (1, 2))
        seen = windows[self._plane, agent[..., 1], agent[..., 0]]  # [B, N, side, side]
        if pair is not None:
            gx, gy, alpha0 = pair
            # Window row dy is the line (0, dy) + s * (1, 0), s = dx.
            alpha = alpha0[..., None] + (2.0 * self.cell_m) * gy[..., None] * self._row_dy
            lo, hi = _claimed_half_lines(alpha, (2.0 * self.cell_m) * gx[..., None])  # [B, N, side]
            seen |= self._row_dx >= lo[..., None]
            seen |= self._row_dx <= hi[..., None]
        explored = seen.reshape(b * n, side * side).astype(np.float32)
        return (explored @ self._sector_w).reshape(b, n, NUM_DIRECTIONS)
