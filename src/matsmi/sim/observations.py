"""Per-agent observations (paper §3.2.2: o_i holds the coordinates of all agents; MATSMI adds m_i).

Layout of agent i's observation vector (float32):

| index | content | units / normalisation |
| --- | --- | --- |
| 0, 1 | agent i's own observed (noisy) x, y | metres / area_m, clipped to [0, 1] |
| 2 .. 2N-1 | the other agents' observed x, y, in agent order (i skipped) | metres / area_m, clipped to [0, 1] |
| 2N .. 2N+7 | (``observation=matsmi``) the 8 map features at 0°, 45°, ..., 315° | in [0, 1] (see exploration) |
| next 6 | (``observe_belief``) offset to the undetected mass's centroid (x, y), its alive fraction, the fraction about to leave D, its spread (x, y) | metres / area_m, fractions; weighed by what the AUVs heard where a beacon pings, moved by the current they measured in the measured-currents world (see :meth:`matsmi.sim.belief.BeliefMass.features`, :mod:`matsmi.sim.current_belief`) |
| next 16 | (``observe_belief_sectors``) that mass's share in each of the 8 sectors about the agent at 0°, 45°, ..., 315°, then the 8 shares discounted by distance | fractions in [0, 1] (see :meth:`matsmi.sim.belief.BeliefMass.sectors`) |
| next 2 | (``observe_start``) the agent's own start position this episode (x, y) | metres / area_m |
| next 2N | (``measure_currents``) the current each AUV measured where it is, (east, north): agent i's own first, then the others in agent order | m/s / max_speed_mps, clipped to [-1, 1] |
| next 3N | (``pinger_range_m``) whether each agent heard the beacon this step, agent i first, then the others in agent order (N flags), then the bearing each heard as (sin, cos) pairs in the same order (2N) | flags 0 / 1; sin, cos in [-1, 1] of the bearing from the agent to the target, counter-clockwise from east; (0, 0) where not heard or without bearings (``pinger_bearing_noise_deg`` unset) |
| next | (``observe_step_fraction``) t / max_steps | in [0, 1] |
| last | (``observe_target_speed``) the episode's speed class / max_speed_mps | >= 0 |

Positions are clipped into D because an AUV knows it is inside the area; the noise is the
position sensor's (docs/design.md, "The world"), one estimate per AUV per step, shared with the team.
The measured currents (docs/worlds-currents.md) are shared the same way; a current as fast as
an AUV (or faster) reads as 1: beyond it an AUV could not hold its ground anyway.
What each AUV heard of the pinger (:mod:`matsmi.sim.pinger`) is shared with the team as well,
as the positions are; its (sin, cos) pair is 0, 0 when there is no bearing, a point no bearing
has (sin^2 + cos^2 = 1 otherwise), and the flag says which. Names: ``ping_heard_self``,
``ping_heard_other1`` .., then ``ping_sin_self``, ``ping_cos_self``, ``ping_sin_other1``, ...
"""

from __future__ import annotations

import numpy as np

from matsmi.config import ScenarioConfig
from matsmi.sim.belief import NUM_BELIEF_FEATURES, NUM_SECTOR_FEATURES

NUM_FEATURES = 8


class ObservationBuilder:
    """Builds [B, N, obs_dim] observations from the world's arrays."""

    def __init__(self, config: ScenarioConfig, coords_only: bool = False) -> None:
        """``coords_only``: the coordinates alone, whatever else the scenario observes (what a
        route-following planner reads)."""
        e = config.env
        n = e.num_agents
        self.area_m = e.area_m
        self.max_steps = e.max_steps
        extras = not coords_only
        self.with_features = extras and e.observation == "matsmi"
        self.with_time = extras and e.observe_step_fraction
        self.with_speed = extras and e.observe_target_speed
        self.with_belief = extras and e.observe_belief
        self.with_belief_sectors = self.with_belief and e.observe_belief_sectors
        self.with_start = extras and e.observe_start
        self.with_currents = extras and e.measure_currents
        self.with_ping = extras and e.pinger_range_m is not None
        classes = config.drift.speed_classes() or (0.0,)  # native speed observes 0
        self.max_unit_speed = max(classes) / e.max_speed_mps
        self.max_speed_mps = e.max_speed_mps
        # order[i] = [i, the others in agent order]: agent i sees itself first.
        self.order = np.array([[i, *[j for j in range(n) if j != i]] for i in range(n)])
        self.coord_dim = 2 * n
        self.obs_dim = (
            self.coord_dim
            + NUM_FEATURES * self.with_features
            + NUM_BELIEF_FEATURES * self.with_belief
            + NUM_SECTOR_FEATURES * self.with_belief_sectors
            + 2 * self.with_start
            + self.coord_dim * self.with_currents
            + 3 * n * self.with_ping
            + self.with_time
            + self.with_speed
        )

    def build(
        self,
        observed_m: np.ndarray,
        t: np.ndarray,
        features: np.ndarray | None,
        speed_mps: np.ndarray | None = None,
        belief: np.ndarray | None = None,
        start_m: np.ndarray | None = None,
        currents_mps: np.ndarray | None = None,
        heard: np.ndarray | None = None,
        bearing_rad: np.ndarray | None = None,
    ) -> np.ndarray:
        """observed_m [B, N, 2], t [B], features [B, N, 8] or None, speed_mps [B] (with
        ``observe_target_speed``), belief [B, N, 6] (with ``observe_belief``; [B, N, 22] with
        ``observe_belief_sectors``), start_m [B, N, 2] (with ``observe_start``), currents_mps
        [B, N, 2] (with ``measure_currents``: each AUV's measured current, east and north,
        m/s), heard [B, N] bool and bearing_rad [B, N] (NaN where none; with
        ``pinger_range_m``) -> [B, N, obs_dim] float32."""
        b, n, _ = observed_m.shape
        unit = np.minimum(np.maximum(observed_m * (1.0 / self.area_m), 0.0), 1.0)
        coords = unit.take(self.order, axis=1)  # [B, N, N, 2] (faster than unit[:, order])
        parts = [coords.reshape(b, n, self.coord_dim)]
        if self.with_features:
            parts.append(features)
        if self.with_belief:
            parts.append(belief)
        if self.with_start:
            parts.append(start_m * (1.0 / self.area_m))
        if self.with_currents:
            unit = np.clip(currents_mps * (1.0 / self.max_speed_mps), -1.0, 1.0)
            parts.append(unit.take(self.order, axis=1).reshape(b, n, self.coord_dim))
        if self.with_ping:
            parts.append(self._ping_parts(heard, bearing_rad))
        if self.with_time:
            frac = np.minimum(t / self.max_steps, 1.0)
            parts.append(np.broadcast_to(frac[:, None, None], (b, n, 1)))
        if self.with_speed:
            unit_speed = np.nan_to_num(speed_mps / self.max_speed_mps)  # native speed: 0
            parts.append(np.broadcast_to(unit_speed[:, None, None], (b, n, 1)))
        if len(parts) == 1:
            return parts[0].astype(np.float32)
        return np.concatenate(parts, axis=2, dtype=np.float32)

    def _ping_parts(self, heard: np.ndarray, bearing_rad: np.ndarray) -> np.ndarray:
        """[B, N, 3N]: each agent's row of heard flags [N] then (sin, cos) pairs [2N], in its
        own order (itself first), from heard [B, N] and bearing_rad [B, N] (NaN: no bearing).
        Only the environments where some AUV heard the beacon are computed: the rest is 0."""
        b, n = heard.shape
        out = np.zeros((b, n, 3 * n), np.float32)
        rows = np.flatnonzero(heard @ np.ones(n, dtype=bool))  # [K] someone heard
        if not rows.size:
            return out
        angle = bearing_rad[rows]  # [K, N]
        known = ~np.isnan(angle)
        angle = np.where(known, angle, 0.0)
        pairs = np.stack((np.sin(angle) * known, np.cos(angle) * known), axis=2)  # [K, N, 2]
        out[rows, :, :n] = heard[rows].take(self.order, axis=1)  # [K, N, N]
        out[rows, :, n:] = pairs.take(self.order, axis=1).reshape(len(rows), n, 2 * n)
        return out

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """(low, high) [obs_dim] float32: every entry's range (the PettingZoo Box). All lie in
        [0, 1] but the belief centroid's offsets, in [-1, 1], its spreads, at most 0.5 (the std
        of positions in D), the measured currents and the pinger's sines and cosines, in [-1,
        1], and the speed class, up to the largest class / max_speed_mps."""
        low = np.zeros(self.obs_dim, np.float32)
        high = np.ones(self.obs_dim, np.float32)
        k = self.coord_dim + NUM_FEATURES * self.with_features
        if self.with_belief:
            low[k : k + 2] = -1.0
            high[k + 4 : k + 6] = 0.5
        k += NUM_BELIEF_FEATURES * self.with_belief + NUM_SECTOR_FEATURES * self.with_belief_sectors
        k += 2 * self.with_start
        if self.with_currents:
            low[k : k + self.coord_dim] = -1.0
        if self.with_ping:
            n = len(self.order)
            k += self.coord_dim * self.with_currents  # the flags
            low[k + n : k + 3 * n] = -1.0  # the sines and cosines
        if self.with_speed:
            high[-1] = self.max_unit_speed
        return low, high

    def names(self) -> list[str]:
        """A name for every index of the observation vector."""
        n = len(self.order)
        names = ["self_x", "self_y"]
        for k in range(1, n):
            names += [f"other{k}_x", f"other{k}_y"]
        if self.with_features:
            names += [f"map_{45 * d}deg" for d in range(NUM_FEATURES)]
        if self.with_belief:
            names += [
                "belief_centroid_dx",
                "belief_centroid_dy",
                "belief_alive",
                "belief_leaving",
                "belief_spread_x",
                "belief_spread_y",
            ]
        if self.with_belief_sectors:
            names += [f"sector_share_{45 * d}deg" for d in range(NUM_FEATURES)]
            names += [f"sector_near_{45 * d}deg" for d in range(NUM_FEATURES)]
        if self.with_start:
            names += ["start_x", "start_y"]
        if self.with_currents:
            names += ["current_east_self", "current_north_self"]
            for k in range(1, n):
                names += [f"current_east_other{k}", f"current_north_other{k}"]
        if self.with_ping:
            who = ["self", *[f"other{k}" for k in range(1, n)]]
            names += [f"ping_heard_{w}" for w in who]
            names += [f"ping_{f}_{w}" for w in who for f in ("sin", "cos")]
        if self.with_time:
            names.append("step_fraction")
        if self.with_speed:
            names.append("target_speed")
        return names
