"""The height of the road under each agent during a run, on maps where roads cross on two levels.

Why here and not from SUMO: the converted network's edge shapes are 2-D (docs/converter.md,
"Limits"), so libsumo's ``vehicle.getPosition3D`` says z = 0 everywhere, and a WOMD track's
logged z is where the *logged* car was, not where the simulated one is. The WOMD lane polylines
do carry z, and a car does not jump between levels: so each agent's road height is *followed*
from step to step, starting from its logged box at the current step. At every step it is the
height of the WOMD lane sample that is best in plan distance, in direction
(``HEADING_COST_M_PER_RAD``) and in height change from the step before beyond a tolerance
(``LEVEL_COST_PER_M``, ``LEVEL_TOLERANCE_M``): under a bridge the road below wins (same height,
the deck is 5 m up), where a ramp leaves its road the one the car's heading keeps to, and on a
ramp its own samples as it climbs.

Box heights in the loop are box centres, as in WOMD (``StateColumn.Z`` = road + half the box
height), so they compare with the logged history; ``geometry.vertically_apart`` tells levels
apart. ``RoadLevels.for_scenario`` is None on maps without grade separation (the converter's own
test: lanes that cross in plan more than ``VERTICAL_CLEARANCE_M`` apart in height): there the
loop stays 2-D and its outputs are what they were before heights.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np
import shapely

from p4p_sumo.converters.lane_graph import LanePiece, find_crossings, height_at, repair_lanes
from p4p_sumo.geometry import (
    TOUCH_TOLERANCE_M, AnyTimeOverlap, BoxColumn, BoxTrajectories, SameTimeOverlap, any_time_steps_read,
    any_time_steps_read_b, box_meets_path, path_boxes_meeting_box, same_time_steps_read, trajectories_overlap_any_time,
    trajectories_overlap_same_time, vertically_apart,
)
from p4p_sumo.scenario import Scenario, StateColumn, Tracks

#: Lane samples farther than this in plan from an agent's box centre are not its road (a lane
#: is 3-4 m wide; a parked car at the kerb is about 3 m from the centre line).
SEARCH_RADIUS_M = 4.0
#: Metres of plan distance one metre of height change (beyond ``LEVEL_TOLERANCE_M``) costs when
#: choosing the road under an agent: a deck 5 m up "costs" 4.5 m, far more than the road below
#: is away in plan (a car off its lane centre: 1-2 m).
LEVEL_COST_PER_M = 1.0
#: Height change (m) from the step before that costs nothing: a road climbs at most about 0.3 m
#: in one 0.1 s step (30 m/s on a 10% grade), so a climbing ramp is followed by plan distance
#: alone, while two levels (more than ``VERTICAL_CLEARANCE_M`` = 1.5 m apart) never look alike.
#: Without it a ramp diverging slowly from the road below was lost to that road for 1.3 m of
#: climb (generated overpasses, seeds 3 and 4).
LEVEL_TOLERANCE_M = 0.5
#: Metres of plan distance one radian between an agent's heading and a lane's costs: where a
#: ramp leaves the road (the two overlap in plan for a few metres while the ramp climbs), the car
#: that keeps straight stays on the road, the one that turns off takes the ramp. 10 degrees cost
#: 0.7 m. Without it a car 0.5 m off its lane centre could follow a ramp 2 m up (generated
#: overpasses, seeds 0-9).
HEADING_COST_M_PER_RAD = 4.0
#: Followed paths ``RoadLevels.follow_paths`` keeps (by their exact inputs) to answer again: a
#: step of a busy overpass follows a few hundred, each kept in about 2.5 kB (80 steps); the lot is
#: dropped when full (answers are exact whenever they were made, so what is kept only saves time).
FOLLOWED_PATHS_KEPT = 4096
#: 2-D any-time answers of (plan, trajectory) pairs ``RoadLevels.plan_touch_steps`` keeps (by the
#: pair's exact boxes): a step of a busy overpass keeps a few hundred (the ``p4p`` predictor's
#: test of its samples against the ego's plan), each about 3.3 kB; dropped when full.
PLAN_TOUCHES_KEPT = 4096
#: Metres by which a candidate's cost bound must exceed another's plan cost plus their height
#: difference for it to be left out of a choice (``RoadLevels._contenders``): far above the
#: rounding of costs (1e-14 m of plan cost, 1e-11 m of height change for heights within
#: ``PRUNE_HEIGHT_BOUND_M``), far below any real difference of two candidates.
PRUNE_MARGIN_M = 1e-6
#: Heights (m, either sign) within which that rounding bound holds; a map or start height
#: beyond it (none on Earth) is followed without leaving candidates out.
PRUNE_HEIGHT_BOUND_M = 1e5


def road_z_under_m(states: np.ndarray) -> np.ndarray:
    """Height of the road under boxes in the ``StateColumn`` layout: the box centre's z less half
    the box height (NaN heights count 0)."""
    states = np.asarray(states, dtype=np.float64)
    return states[..., StateColumn.Z] - 0.5 * np.nan_to_num(states[..., StateColumn.HEIGHT])


def logged_box_heights_m(tracks: Tracks) -> np.ndarray:
    """``(A,)`` each track's median logged box height (0 where never logged): the height its box
    keeps in the loop, as the length and width do (``scenario.agent_sizes``)."""
    if tracks.num_tracks == 0:
        return np.zeros(0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN rows: never logged
        heights = np.nanmedian(np.where(tracks.valid, tracks.states[..., StateColumn.HEIGHT], np.nan), axis=1)
    return np.nan_to_num(heights)


@dataclass(frozen=True)
class SampleGrid:
    """The lane samples in narrow columns (strips along y), each sorted by y, to find the samples
    within a radius of many positions at once as ``shapely.STRtree.query(points,
    predicate="dwithin")`` finds them (to the pair), without a GEOS point per position or a tree
    walk per position.

    The samples are sorted by one key, column x ``span`` + y, so the samples a position may reach
    in one column are one contiguous run of them: the columns a radius reaches, and in each the
    y range of the radius plus a margin, rounded out to whole *cells* (``cell_m`` of y), whose
    first samples a table holds (a look-up, not a binary search per column and position). The
    survivors then get the tree's own tests (``within``)."""

    radius_m: float  # the search radius
    origin_xy: np.ndarray  # (2,) m, the low corner of column 0
    column_m: float  # the width of a column
    columns: int
    span_m: float  # the key distance between two columns (more than the samples' y extent)
    order: np.ndarray  # (N,) sample indices sorted by key
    sorted_keys: np.ndarray  # (N,) the key of each sample in that order
    sorted_xy: np.ndarray  # (2, N) m, the samples' x and y in that order
    exact_prescreen: bool  # the map's coordinates are large enough that it must always run
    cell_m: float  # the y extent of a cell
    cells: int  # cells per column (the last one past the column's samples)
    cell_start: np.ndarray  # (columns * cells,) the first sample (in key order) of each cell or after

    #: Columns per search radius: a radius reaches at most this many columns each side. Narrower
    #: columns fit the search disc closer (fewer pairs to test) at more runs per position.
    COLUMNS_PER_RADIUS = 2
    #: Beyond this (m) from the origin of the map's frame the rounding of a coordinate is no
    #: longer negligible against ``within``'s margins, and every pair gets the tree's prescreen.
    LARGE_COORDINATE_M = 1e6
    #: Cells per search radius along y: the runs over-cover the radius by a cell at most (finer:
    #: fewer pairs to test, a larger table).
    CELLS_PER_RADIUS = 16
    #: The most cells the table holds (int64 each, 32 MiB); a larger map takes coarser cells.
    MAX_CELLS = 1 << 22

    @classmethod
    def of(cls, xy: np.ndarray, radius_m: float = SEARCH_RADIUS_M) -> SampleGrid:
        """The columns of ``(N, 2)`` samples for searches of ``radius_m``. A column is a hair over
        ``radius_m / COLUMNS_PER_RADIUS`` wide, so that rounding in the column arithmetic (about
        1e-12 m on map coordinates) can never put a sample within the radius more than
        ``COLUMNS_PER_RADIUS`` columns away."""
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        column_m = radius_m / cls.COLUMNS_PER_RADIUS * (1.0 + 1e-6)
        origin = xy.min(axis=0) if xy.size else np.zeros(2)
        column = np.floor((xy[:, 0] - origin[0]) / column_m).astype(np.int64)
        y_m = xy[:, 1] - origin[1]
        extent = float(y_m.max()) if xy.size else 0.0
        span = extent + 4.0 * radius_m + 1.0  # a column's queries stay 2 radii + 0.5 m off the next
        order = np.lexsort((y_m, column))
        keys = column[order] * span + y_m[order]
        if np.any(np.diff(keys) < 0):
            raise ValueError("SampleGrid: the column keys are not sorted (coordinates too large)")
        columns = int(column.max()) + 1 if xy.size else 0
        # Cell j of column c starts at key c * span + j * cell_m; the last cell lies past the
        # column's highest sample (y <= extent), so its start is the next column's first sample.
        # Cells stay under two radii (the last cell's start must stay below the next column's
        # keys: span = extent + 4 radii + 1 m): a map of more than ~100 km^2 holds more cells.
        cell_m = min(max(radius_m / cls.CELLS_PER_RADIUS, (extent + radius_m) * columns / cls.MAX_CELLS),
                     2.0 * radius_m)
        cells = int(np.floor(extent / cell_m)) + 2
        cell_keys = (np.arange(columns) * span)[:, None] + np.arange(cells) * cell_m
        cell_start = np.searchsorted(keys, cell_keys.ravel(), side="left")
        return cls(float(radius_m), origin, column_m, columns, span, order,
                   keys, np.ascontiguousarray(xy[order].T),
                   bool(xy.size and np.abs(xy).max() >= cls.LARGE_COORDINATE_M), float(cell_m), cells, cell_start)

    def within(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """``(rows, samples, dx, dy)``: every pair of a position row of ``(M, 2)`` ``xy`` and a
        sample within ``radius_m`` of it (rows of NaN or infinite positions have none), with
        ``dx, dy`` = sample - position, grouped by row in row order (in no particular order
        within a row: callers take minima).

        The pairs are ``STRtree.query``'s with ``dwithin`` (shapely's ``STRtree_dwithin``): a
        sample counts when it is inside the position's box widened by the radius (the tree's
        prescreen) and GEOS's ``PreparedDistanceWithin`` says so. That test is a Euclidean
        distance, off by a few ulps at most: a pair whose squared distance here is more than
        1e-9 relative from the radius's square is decided by the distance here (and, that far
        inside, is inside the prescreen box too, for coordinates under ``LARGE_COORDINATE_M``);
        the rare pairs in that band get the tree's prescreen, in the same float arithmetic, and
        GEOS's own test. The column and y-range search before it over-covers the radius (y by
        1e-6 of it, far above the rounding of map coordinates, then out to whole cells), so it
        loses no pair: the pairs and their order are those of the exact y range."""
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        ok = np.flatnonzero(np.isfinite(xy).all(axis=1))
        if ok.size == 0 or self.order.size == 0:
            empty = np.zeros(0, dtype=np.int64)
            return empty, empty, np.zeros(0), np.zeros(0)
        reach, radius_m = self.COLUMNS_PER_RADIUS, self.radius_m
        query = xy[ok]
        # Clipped before the integer cast: a position far off the map gets empty runs.
        column = np.clip(np.floor((query[:, 0] - self.origin_xy[0]) / self.column_m), -reach - 1,
                         self.columns + reach).astype(np.int64)
        columns = column[:, None] + np.arange(-reach, reach + 1)  # (m, 2 reach + 1)
        # The y range in whole cells: from the cell holding y - r (its first sample) to the
        # first cell past y + r (cells below the map's lowest sample or past its highest are
        # the column's first or end).
        y_m = query[:, 1] - self.origin_xy[1]
        last = self.cells - 1
        cell_lo = np.clip(np.floor((y_m - radius_m * (1.0 + 1e-6)) / self.cell_m), 0, last).astype(np.int64)
        cell_hi = np.clip(np.floor((y_m + radius_m * (1.0 + 1e-6)) / self.cell_m) + 1, 0, last).astype(np.int64)
        off_map = (columns < 0) | (columns >= self.columns)
        at_column = np.clip(columns, 0, max(self.columns - 1, 0)) * self.cells
        start = np.take(self.cell_start, at_column + cell_lo[:, None])
        stop = np.where(off_map, start, np.take(self.cell_start, at_column + cell_hi[:, None]))
        count = (stop - start).ravel()
        total = int(count.sum())
        at = np.repeat(start.ravel() - (np.cumsum(count) - count), count) + np.arange(total)
        per_row = count.reshape(-1, 2 * reach + 1).sum(axis=1)
        qx, qy = np.repeat(query[:, 0], per_row), np.repeat(query[:, 1], per_row)
        dx = np.take(self.sorted_xy[0], at) - qx
        dy = np.take(self.sorted_xy[1], at) - qy
        squared = dx * dx + dy * dy
        limit = radius_m * radius_m
        near = squared <= limit * (1.0 + 1e-9)
        # Pairs the distance here cannot decide (or all, on a map of large coordinates): their
        # positions among the kept ones.
        test = near if self.exact_prescreen else near & (squared >= limit * (1.0 - 1e-9))
        kept = np.flatnonzero(near)  # one index for the five gathers (a boolean mask is a pass each)
        at, dx, dy, row, squared = at[kept], dx[kept], dy[kept], np.repeat(ok, per_row)[kept], squared[kept]
        test = np.flatnonzero(test[kept]) if test.any() else test[:0]
        if test.size:
            px, py = self.sorted_xy[0][at[test]], self.sorted_xy[1][at[test]]
            qx, qy = xy[row[test], 0], xy[row[test], 1]
            # The tree's prescreen: the sample's point envelope meets (x - r, y - r, x + r, y + r).
            passed = np.ones(at.size, dtype=bool)
            passed[test] = (px >= qx - radius_m) & (px <= qx + radius_m) & (py >= qy - radius_m) & (py <= qy + radius_m)
            band = test[squared[test] >= limit * (1.0 - 1e-9)]
            if band.size:
                points = shapely.points(xy[row[band]])
                shapely.prepare(points)  # the tree prepares its query geometry
                passed[band] &= shapely.dwithin(points, shapely.points(self.sorted_xy[:, at[band]].T), radius_m)
            at, row, dx, dy = at[passed], row[passed], dx[passed], dy[passed]
        return row, self.order[at], dx, dy


def _row_groups(rows: np.ndarray, num_rows: int) -> tuple[np.ndarray, np.ndarray]:
    """The rows with candidates among ``num_rows`` and where each one's pairs start, for
    ``np.*.reduceat`` over ``SampleGrid.within``'s pairs (grouped by row, in row order)."""
    has = np.flatnonzero(np.bincount(rows, minlength=num_rows) > 0)
    return has, np.searchsorted(rows, has)


@dataclass(frozen=True)
class OneHeightCells:
    """Square cells of the map where the road under any position is known without a search:
    every position in the cell has lane samples within ``SEARCH_RADIUS_M`` (``SampleGrid.within``'s
    pairs), and all the samples it may have are at one height, bit for bit. There the road's
    choice (``RoadLevels._choice``) is that height whatever the plan costs and the height before
    (every cost is finite, so the choice is one of the candidates), and ``RoadLevels._follow``
    takes it for a run starting there with no search and no choosing. Pays on maps whose roads
    lie at one exact height away from their ramps (generated maps: about 3 in 4 of the followed
    runs on the two-level bundled scenes), not on measured WOMD lanes (no two heights alike).

    A cell is decided the first time a position falls in it (``sample``, kept for the run: a
    run's positions keep to a few thousand cells of 0.5 m) by one search from its centre
    (``search``) of a radius grown by the cell's half-diagonal and ``MARGIN_M``: every sample a
    position in the cell may pair with lies within it; and the cell has a height only where one
    of those samples lies within the radius less the half-diagonal and ``MARGIN_M`` of the
    centre, so that every position in the cell pairs with it by the distance alone (far from the
    radius, where ``within`` needs no prescreen or GEOS test). The margin (1 mm) is far above the
    rounding of map coordinates (1e-9 m) and of ``within``'s own band (1e-9 of the radius)."""

    origin_xy: np.ndarray  # (2,) m, the low corner of cell (0, 0)
    cell_m: float
    shape: tuple[int, int]  # cells along x and y
    search: SampleGrid  # the lane samples, for searches of the cells' reach
    road_z_m: np.ndarray  # (N,) the samples' heights, in the order ``search`` numbers them
    inner_m: float  # a sample this close to a cell's centre pairs with every position in it
    #: ``(cells,)`` int64 per cell: ``UNDECIDED``, ``NO_HEIGHT``, or a sample whose height it has
    sample: np.ndarray

    UNDECIDED = -2
    NO_HEIGHT = -1
    #: Metres added to (taken from) the reach of a cell's search (its certain pairs).
    MARGIN_M = 1e-3
    #: Side of a cell (m): finer cells decide more runs near a change of height, at more searches.
    CELL_M = 0.5
    #: The most cells the table holds (int64 each, 8 MiB); a larger map takes larger cells.
    MAX_CELLS = 1 << 20

    @classmethod
    def of(cls, xy: np.ndarray, road_z_m: np.ndarray, radius_m: float = SEARCH_RADIUS_M) -> OneHeightCells:
        """The (undecided) cells over the ``(N, 2)`` samples' extent and a radius around it:
        farther off no position has a candidate (nor a cell, so it is searched as before)."""
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        lo = (xy.min(axis=0) if xy.size else np.zeros(2)) - radius_m
        extent = ((xy.max(axis=0) if xy.size else np.zeros(2)) + radius_m) - lo
        cell_m = max(cls.CELL_M, float(np.sqrt(extent[0] * extent[1] / cls.MAX_CELLS)))
        shape = tuple(int(n) for n in np.floor(extent / cell_m).astype(np.int64) + 1)
        half_diagonal_m = cell_m * np.sqrt(0.5)
        return cls(lo, cell_m, shape, SampleGrid.of(xy, radius_m + half_diagonal_m + cls.MARGIN_M),
                   np.asarray(road_z_m, dtype=np.float64), radius_m - half_diagonal_m - cls.MARGIN_M,
                   np.full(shape[0] * shape[1], cls.UNDECIDED, dtype=np.int64))

    def heights(self, xy: np.ndarray) -> np.ndarray:
        """``(M,)`` the one road height under each of ``(M, 2)`` positions, NaN where its cell
        has none (or it lies off the cells, or is not finite): there it takes a search."""
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        out = np.full(xy.shape[0], np.nan)
        with np.errstate(invalid="ignore"):
            at = np.floor((xy - self.origin_xy) / self.cell_m)
        on = np.flatnonzero(np.isfinite(at).all(axis=1) & (at >= 0).all(axis=1)
                            & (at[:, 0] < self.shape[0]) & (at[:, 1] < self.shape[1]))
        if on.size == 0:
            return out
        cell = at[on, 0].astype(np.int64) * self.shape[1] + at[on, 1].astype(np.int64)
        sample = self.sample[cell]
        undecided = sample == self.UNDECIDED
        if undecided.any():
            self._decide(np.unique(cell[undecided]))
            sample = self.sample[cell]
        has = sample >= 0
        out[on[has]] = self.road_z_m[sample[has]]
        return out

    def _decide(self, cells: np.ndarray) -> None:
        """Decide ``cells`` (flat indices): a sample at their one height, or ``NO_HEIGHT``."""
        ix, iy = np.divmod(cells, self.shape[1])
        centre = self.origin_xy + (np.stack([ix, iy], axis=1) + 0.5) * self.cell_m
        rows, sample, dx, dy = self.search.within(centre)
        decided = np.full(cells.size, self.NO_HEIGHT, dtype=np.int64)
        if rows.size:
            has, starts = _row_groups(rows, cells.size)
            bits = self.road_z_m[sample].view(np.int64)  # one height bit for bit (0.0 and -0.0 differ)
            one = np.minimum.reduceat(bits, starts) == np.maximum.reduceat(bits, starts)
            near = np.minimum.reduceat(dx * dx + dy * dy, starts) <= self.inner_m * self.inner_m
            some = sample[starts]
            sure = one & near & np.isfinite(self.road_z_m[some]) & (self.inner_m > 0.0)
            decided[has[sure]] = some[sure]
        self.sample[cells] = decided


@dataclass(frozen=True)
class RoadLevels:
    """The WOMD lane samples of a grade-separated map: plan positions and road heights."""

    xy: np.ndarray  # (N, 2) m
    road_z_m: np.ndarray  # (N,) m
    heading_rad: np.ndarray  # (N,) the lane's direction at each sample
    grid: SampleGrid
    #: WOMD ids of the lanes that pass *over* another lane (the upper side of each pair of lanes
    #: crossing in plan on different levels): what a picture draws as a bridge deck.
    upper_lane_ids: frozenset[int] = frozenset()
    #: ``follow_paths``'s answers by their exact inputs (positions, headings, start: the bytes),
    #: at most ``FOLLOWED_PATHS_KEPT``: in one step the planner, the policy's tests and the step
    #: record follow many of the same predicted samples and plans.
    _followed: dict[bytes, np.ndarray] = field(default_factory=dict, init=False, repr=False, compare=False)
    #: ``plan_touch_steps``'s answers by the exact boxes of (plan, trajectory), at most
    #: ``PLAN_TOUCHES_KEPT``: the ``p4p`` predictor's 2-D test of its samples against the ego's
    #: plan (``overlap_at_one_level``) answers most of the step record's (the same plan, and
    #: the samples it did not re-time).
    _touches: dict[bytes, dict[bytes, int]] = field(default_factory=dict, init=False, repr=False, compare=False)
    #: The cells where the road under a position needs no search (decided as positions come).
    cells: OneHeightCells = field(init=False, repr=False, compare=False)
    #: Every lane height is NaN or within ``PRUNE_HEIGHT_BOUND_M`` (``_prunes_from``).
    _heights_bounded: bool = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        object.__setattr__(self, "cells", OneHeightCells.of(self.xy, self.road_z_m))
        z = np.asarray(self.road_z_m, dtype=np.float64)
        object.__setattr__(self, "_heights_bounded", bool(np.all(np.isnan(z) | (np.abs(z) <= PRUNE_HEIGHT_BOUND_M))))

    @classmethod
    def for_scenario(cls, scenario: Scenario) -> RoadLevels | None:
        """The map's levels, or None when no two lanes cross in plan on different levels."""
        pieces, _ = repair_lanes(scenario)
        grade_separated: set[tuple[str, str]] = set()
        find_crossings(pieces, grade_separated)
        if not grade_separated:
            return None
        with_z = [p for p in pieces.values() if p.z is not None]
        xy = np.concatenate([p.xy for p in with_z])
        z = np.concatenate([p.z for p in with_z]).astype(np.float64)
        heading = np.concatenate([_directions_rad(p.xy) for p in with_z])
        upper = {_upper_of(pieces[a], pieces[b]) for a, b in grade_separated}
        return cls(xy, z, heading, SampleGrid.of(xy), frozenset(upper - {None}))

    def _candidates(self, xy: np.ndarray, heading_rad: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Every (position row, lane sample, plan cost m) within ``SEARCH_RADIUS_M`` of the
        ``(M, 2)`` positions (NaN positions have none; ``SampleGrid.within``). Plan cost: the
        distance, plus ``HEADING_COST_M_PER_RAD`` x the angle between the row's heading (NaN:
        none) and the lane's."""
        rows, sample, dx, dy = self.grid.within(xy)
        return rows, sample, self._plan_cost(rows, sample, dx, dy, heading_rad)

    def _plan_cost(self, rows: np.ndarray, sample: np.ndarray, dx: np.ndarray, dy: np.ndarray,
                   heading_rad: np.ndarray) -> np.ndarray:
        """``_candidates``'s plan cost (m) of pairs (position row, lane sample) ``dx, dy`` apart,
        one pair at a time (the same bits for a pair whatever others are computed with it)."""
        turn = np.abs(np.angle(np.exp(1j * (self.heading_rad[sample] - heading_rad[rows]))))
        return np.hypot(dx, dy) + HEADING_COST_M_PER_RAD * np.nan_to_num(turn)

    def _prunes_from(self, start_road_z_m: np.ndarray) -> bool:
        """Whether ``_contenders`` holds for paths followed from these heights: the map's lane
        heights and these are all NaN or within ``PRUNE_HEIGHT_BOUND_M`` (every height a choice
        is made from is one of them), so the rounding of a cost stays far below
        ``PRUNE_MARGIN_M``."""
        start = np.asarray(start_road_z_m, dtype=np.float64)
        return self._heights_bounded and bool(np.all(np.isnan(start) | (np.abs(start) <= PRUNE_HEIGHT_BOUND_M)))

    def _contenders(self, rows: np.ndarray, sample: np.ndarray, dx: np.ndarray, dy: np.ndarray,
                    heading_rad: np.ndarray) -> np.ndarray:
        """``(n,)`` bool over pairs (position row, lane sample) grouped by row in row order
        (``SampleGrid.within``'s): False for a candidate no choice of its row takes, from any
        height before that ``_prunes_from`` allows (NaN included), so the choice among the others
        is the same to the bit. Why: a position has some 25 candidates (lane samples every 0.5-1 m
        within 4 m, on both levels) and the plan cost's complex exponential is most of following
        a path; most candidates are plainly farther or turned away.

        Each row's *reference* is its candidate of least cost bound: the distance plus
        ``HEADING_COST_M_PER_RAD`` x the angle between the headings as plain arithmetic (within
        1e-14 of the plan cost, ``_plan_cost``), whose exact plan cost is then taken. A
        candidate whose bound exceeds the reference's plan cost + ``LEVEL_COST_PER_M`` x their
        height difference + ``PRUNE_MARGIN_M`` costs more than the reference from every height
        before (the height change beyond the tolerance is 1-Lipschitz in the candidate's height,
        so it moves the two costs apart by at most that; NaN before: the plan costs alone): it
        is never the cheapest nor tied with it, so never chosen. NaN anywhere in the comparison
        keeps the candidate; the reference always stays, so a row keeps some candidate."""
        if rows.size == 0:
            return np.ones(0, dtype=bool)
        turn = np.abs(self.heading_rad[sample] - heading_rad[rows])
        # The angle between the headings, |d| wrapped to [0, pi], for |d| up to 3 pi; beyond
        # that (or a NaN heading, whose plan cost takes no angle) 0, still a lower bound.
        turn = np.where(turn <= 3.0 * np.pi, np.minimum(turn, np.abs(2.0 * np.pi - turn)), 0.0)
        bound_m = np.sqrt(dx * dx + dy * dy) + HEADING_COST_M_PER_RAD * turn
        starts = np.flatnonzero(np.r_[True, rows[1:] != rows[:-1]])  # each row's first pair
        count = np.diff(np.r_[starts, rows.size])
        least = np.repeat(np.minimum.reduceat(bound_m, starts), count)
        ref = np.minimum.reduceat(np.where(bound_m == least, np.arange(rows.size), rows.size), starts)
        ref_plan_m = self._plan_cost(rows[ref], sample[ref], dx[ref], dy[ref], heading_rad)
        z = self.road_z_m[sample]
        limit_m = (np.repeat(ref_plan_m, count) + LEVEL_COST_PER_M * np.abs(z - np.repeat(z[ref], count))
                   + PRUNE_MARGIN_M)
        return ~(bound_m > limit_m)

    def _choose(self, road_z_m: np.ndarray, rows: np.ndarray, sample: np.ndarray, plan_m: np.ndarray) -> None:
        """Set ``road_z_m[row]`` to the height of the row's cheapest candidate: plan distance +
        ``LEVEL_COST_PER_M`` x the height change from ``road_z_m[row]`` beyond
        ``LEVEL_TOLERANCE_M`` (NaN: plan distance alone; ties: the lowest sample index). Rows
        without a candidate keep their height. The pairs may come in any order: grouped by row
        here, then ``_choice``, the one implementation of the choice."""
        if rows.size == 0:
            return
        order = np.argsort(rows, kind="stable")
        rows = rows[order]
        first = np.searchsorted(rows, np.arange(road_z_m.size))
        count = np.bincount(rows, minlength=road_z_m.size)
        road_z_m[:] = self._choice(road_z_m, first, count, sample[order], plan_m[order])

    def plan_touch_steps(self, plan_boxes: np.ndarray, boxes: np.ndarray) -> np.ndarray:
        """``(...)`` int64: for one plan ``(H, 5)`` against box trajectories ``(..., T, 5)``, how
        many leading steps of each trajectory the any-time test with heights reads
        (``geometry.any_time_steps_read`` of the 2-D ``trajectories_overlap_any_time``; 0: it
        meets the plan nowhere in plan view). A pair's answer depends on its two trajectories
        alone, so the pairs a test of this plan answered before (``_touches``, by the exact boxes)
        are looked up and only the others tested: the same answers to the bit. They are tested
        by ``geometry.any_time_steps_read_b``, which searches only each trajectory's last step
        meeting the plan (the rest of the any-time test is not read here). (What this answers
        is not kept: the step record, its caller, asks last.)"""
        plan_boxes = np.ascontiguousarray(plan_boxes, dtype=np.float64)
        boxes = np.ascontiguousarray(boxes, dtype=np.float64)
        lead, tail = boxes.shape[:-2], boxes.shape[-2:]
        known = self._touches.get(plan_boxes.tobytes())
        if not known:  # a plan no test kept answers of (a cv run's): no look-up at all
            return any_time_steps_read_b(plan_boxes, boxes)
        flat = boxes.reshape((-1,) + tail)
        steps = np.array([known.get(row.tobytes(), -1) for row in flat], dtype=np.int64)
        new = np.flatnonzero(steps < 0)
        if new.size:
            steps[new] = any_time_steps_read_b(plan_boxes, flat[new])
        return steps.reshape(lead)

    def remember_plan_touches(self, plan_boxes: np.ndarray, boxes: np.ndarray, tested: AnyTimeOverlap) -> None:
        """Keep the plain 2-D any-time answers ``tested`` of one plan ``(H, 5)`` against
        trajectories of its horizon ``(..., H, 5)`` (the ``p4p`` predictor's test of its samples,
        through ``overlap_at_one_level``) for ``plan_touch_steps`` (the step record's test of the
        same plan and samples), at most ``PLAN_TOUCHES_KEPT`` over all plans (all dropped when
        full). Other shapes and dtypes are not kept."""
        plan_boxes, boxes = np.asarray(plan_boxes), np.asarray(boxes)
        if (plan_boxes.ndim != 2 or boxes.shape[-2:] != plan_boxes.shape or tested.overlap.shape != boxes.shape[:-2]
                or plan_boxes.dtype != np.float64 or boxes.dtype != np.float64):
            return
        steps = any_time_steps_read(tested)[1].reshape(-1)
        rows = np.ascontiguousarray(boxes).reshape((-1,) + boxes.shape[-2:])
        if sum(map(len, self._touches.values())) + rows.shape[0] > PLAN_TOUCHES_KEPT:
            self._touches.clear()
        kept = self._touches.setdefault(np.ascontiguousarray(plan_boxes).tobytes(), {})
        kept.update(zip([row.tobytes() for row in rows], steps.tolist()))

    def follow(self, xy: np.ndarray, heading_rad: np.ndarray, previous_road_z_m: np.ndarray) -> np.ndarray:
        """``(M,)`` road heights under ``(M, 2)`` positions heading ``heading_rad`` ``(M,)`` (NaN:
        unknown), each the lane sample cheapest in plan cost (``_candidates``) + height change
        from ``previous_road_z_m`` (``_choose``). NaN where no lane sample lies within
        ``SEARCH_RADIUS_M`` or the position is NaN: off the roads, no level is known."""
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        road = np.asarray(previous_road_z_m, dtype=np.float64).reshape(-1).copy()
        # Where a position's cell has one height (``OneHeightCells``) the choice is that height
        # from any height before: only the others are searched and chosen.
        one_height = self.cells.heights(xy)
        search = np.flatnonzero(np.isnan(one_height))
        heading = np.asarray(heading_rad, dtype=np.float64).reshape(-1)[search]
        rows, sample, dx, dy = self.grid.within(xy[search])
        searched = road[search]
        if self._prunes_from(searched):  # the choice among the contenders alone: the same heights
            keep = np.flatnonzero(self._contenders(rows, sample, dx, dy, heading))
            rows, sample, dx, dy = rows[keep], sample[keep], dx[keep], dy[keep]
        self._choose(searched, rows, sample, self._plan_cost(rows, sample, dx, dy, heading))
        searched[np.setdiff1d(np.arange(search.size), rows)] = np.nan
        road[search] = searched
        known = ~np.isnan(one_height)
        road[known] = one_height[known]
        return road

    def _choice(self, prev_road_z_m: np.ndarray, first: np.ndarray, count: np.ndarray, sample: np.ndarray,
                plan_m: np.ndarray) -> np.ndarray:
        """``(R,)`` the heights chosen for R groups of candidates at once (``_choose``'s rule),
        each group a contiguous slice ``first[r] : first[r] + count[r]`` of ``sample`` /
        ``plan_m``, chosen from ``prev_road_z_m[r]``: per pair the plan cost + the height change
        beyond the tolerance, each group's minimum and ties to the lowest sample index (segment
        minima, no sort). A group without candidates keeps its height."""
        road = np.array(prev_road_z_m, dtype=np.float64, copy=True)
        has = np.flatnonzero(count > 0)
        if has.size == 0:
            return road
        count = count[has]
        seg = np.cumsum(count) - count  # each group's first pair in the gathered arrays
        pair = np.repeat(first[has] - seg, count) + np.arange(int(count.sum()))
        prev = np.repeat(road[has], count)
        sample = sample[pair]
        rise = np.where(np.isnan(prev), 0.0,
                        np.maximum(np.abs(self.road_z_m[sample] - np.nan_to_num(prev)) - LEVEL_TOLERANCE_M, 0.0))
        cost = plan_m[pair] + LEVEL_COST_PER_M * rise
        best = np.minimum.reduceat(cost, seg)
        lowest = np.minimum.reduceat(np.where(cost == np.repeat(best, count), sample, self.road_z_m.size), seg)
        chosen = lowest < self.road_z_m.size  # False only where a cost is NaN
        road[has[chosen]] = self.road_z_m[lowest[chosen]]
        return road

    def _one_height(self, rows: np.ndarray, sample: np.ndarray, num_rows: int) -> np.ndarray:
        """``(num_rows,)`` the height all candidates of a row share, bit for bit (pairs grouped by
        row in row order, as ``SampleGrid.within`` gives them); NaN for a row without candidates
        or with two heights (or a NaN one) among them."""
        one = np.full(num_rows, np.nan)
        if rows.size == 0:
            return one
        has, starts = _row_groups(rows, num_rows)
        z = self.road_z_m[sample]
        lo, hi = np.minimum.reduceat(z, starts), np.maximum.reduceat(z, starts)
        one[has] = np.where(lo == hi, lo, np.nan)
        return one

    def _level_blind(self, first: np.ndarray, count: np.ndarray, sample: np.ndarray):
        """For groups of candidates (``_choice``'s slices): a test of heights before ``(R,)``,
        True where the group's choice from that height is its choice by plan cost alone. That is
        so where no candidate's height change from it passes ``LEVEL_TOLERANCE_M`` (every rise
        0, the cost the plan cost to the bit) or it is NaN (rise 0 by definition), for a group
        with candidates (one without keeps the height it is given, so it is never blind). The
        float difference is monotonic in the candidate's height, so the group's lowest and
        highest heights decide for all of them (NaN heights among them: never blind)."""
        z_lo = np.full(count.size, np.nan)
        z_hi = np.full(count.size, np.nan)
        has = count > 0
        if has.any():
            z = self.road_z_m[sample]
            z_lo[has] = np.minimum.reduceat(z, first[has])
            z_hi[has] = np.maximum.reduceat(z, first[has])

        def blind(before_m: np.ndarray, groups: np.ndarray) -> np.ndarray:
            """``before_m`` ``(n,)``: heights before ``groups`` ``(n,)`` (indices)."""
            lo, hi = z_lo[groups], z_hi[groups]
            flat = (np.abs(hi - before_m) <= LEVEL_TOLERANCE_M) & (np.abs(lo - before_m) <= LEVEL_TOLERANCE_M)
            return has[groups] & (np.isnan(before_m) | flat)

        return blind

    def follow_paths(self, xy: np.ndarray, heading_rad: np.ndarray, start_road_z_m: np.ndarray,
                     steps_needed: np.ndarray | None = None) -> np.ndarray:
        """Road heights ``(..., H)`` along paths ``(..., H, 2)`` heading ``(..., H)`` (plans,
        predicted samples), each followed from ``start_road_z_m`` ``(...)`` (the road under the
        agent now) step by step, as the loop follows the agents: step k's height is the choice
        among its candidates (``_candidates``, ``_choose``) from step k-1's. A step with no road
        under it keeps the height before. Cheap for the few paths a 2-D test found touching
        (``overlap_at_one_level``), not meant for every sample.

        ``steps_needed`` ``(...)`` (default: all H): how many leading steps of each path the
        caller reads; the heights after them are NaN. Step k's height depends on steps 0..k
        alone, so the leading steps are the same to the bit as a whole path's, and the steps
        after them are never followed (a sample that leaves the plan's path early is followed
        only that far).

        How, without a pass per step: a path is cut into *runs*, a step whose position or heading
        differs from the step before's (bit for bit) and the steps repeating it (a stopped car's
        samples, a plan holding still). One grid search finds each run's candidates. Every run is
        then chosen from a guess of the height before it (the path's start for its first run,
        NaN, i.e. plan cost alone, for the others), its repeated steps chosen again from the step
        before until one repeats the height before it (from there on the choice is the same to
        the bit: it depends on nothing else). Each sweep then redoes only the runs whose height
        before changed (bit for bit) since they were chosen. When none did, every step is its
        choice from the step before: the one sequence the step-by-step follow gives. The first
        run of every path is exact after the first sweep, the second after the second, ...; in
        practice two or three sweeps, since a choice rarely depends on the height before."""
        xy = np.asarray(xy, dtype=np.float64)
        lead, steps = xy.shape[:-2], xy.shape[-2]
        start = np.broadcast_to(np.asarray(start_road_z_m, dtype=np.float64), lead).reshape(-1)
        heading = np.broadcast_to(np.asarray(heading_rad, dtype=np.float64), lead + (steps,)).reshape(-1, steps)
        flat_xy = xy.reshape(-1, steps, 2)
        needed = np.full(start.size, steps, dtype=np.int64) if steps_needed is None else \
            np.clip(np.broadcast_to(np.asarray(steps_needed, dtype=np.int64), lead).reshape(-1), 0, steps)
        out = np.full((start.size, steps), np.nan)
        if out.size == 0:
            return out.reshape(lead + (steps,))
        # Each path's heights depend on its own inputs alone: a path followed before (bit for
        # bit the same positions, headings and start) at least as far as asked is looked up
        # (``_followed`` keeps each answer's exact leading steps).
        inputs = np.concatenate([flat_xy.reshape(start.size, -1), heading, start[:, None]], axis=1)
        keys = [row.tobytes() for row in inputs]
        # A path given more than once (the p4p predictor's samples of a standing agent, one box
        # repeated) is followed once, as far as the most any of its copies asks, and copied.
        known = self._followed
        new, done = [], []  # paths to follow further, and the steps of each already followed
        follower: dict[bytes, int] = {}  # the row that follows each path of ``new``
        copies = []  # (row, the row it copies)
        reach = needed.copy()  # how far each row of ``new`` follows
        for i, (key, n) in enumerate(zip(keys, needed.tolist())):
            kept = known.get(key)
            m = 0 if kept is None else kept.size
            if m:
                out[i, : min(m, n)] = kept[:n]
            if m < n:
                first = follower.get(key)
                if first is None:
                    follower[key] = i
                    new.append(i)
                    done.append(m)
                else:
                    copies.append((i, first))
                    reach[first] = max(reach[first], n)
        if new:
            new, done = np.array(new), np.array(done, dtype=np.int64)
            self._follow_on(out, new, done, flat_xy, heading, start, reach)
            if len(known) + new.size > FOLLOWED_PATHS_KEPT:
                known.clear()
            for i in new.tolist():
                known[keys[i]] = out[i, : reach[i]].copy()
            for i, first in copies:
                out[i, : needed[i]] = out[first, : needed[i]]
            out[np.arange(steps) >= needed[:, None]] = np.nan  # a row followed further for a copy
        return out.reshape(lead + (steps,))

    def _follow_on(self, out: np.ndarray, paths: np.ndarray, done: np.ndarray, flat_xy: np.ndarray,
                   heading: np.ndarray, start: np.ndarray, needed: np.ndarray) -> None:
        """Fill ``out[p, done : needed[p]]`` for each of ``paths`` whose first ``done`` steps are
        in ``out`` already (a kept answer that stopped short): the path from step ``done`` on,
        followed from the height at ``done - 1``. Step k's height is the choice from step k-1's
        (``follow_paths``), so this continues the whole follow to the bit."""
        steps = out.shape[1]
        if not done.any():
            out[paths] = self._follow(flat_xy[paths], heading[paths], start[paths], needed[paths])
            return
        # Each path shifted to start at its first step to follow (padded with its last step,
        # past what is needed).
        at = np.minimum(done[:, None] + np.arange(steps), steps - 1)
        shifted_xy = np.take_along_axis(flat_xy[paths], at[..., None], axis=1)
        shifted_heading = np.take_along_axis(heading[paths], at, axis=1)
        from_z = np.where(done > 0, out[paths, np.maximum(done - 1, 0)], start[paths])
        road = self._follow(shifted_xy, shifted_heading, from_z, needed[paths] - done)
        rows, k = np.nonzero(np.arange(steps) < (needed[paths] - done)[:, None])
        out[paths[rows], done[rows] + k] = road[rows, k]

    def _follow(self, flat_xy: np.ndarray, heading: np.ndarray, start: np.ndarray, needed: np.ndarray) -> np.ndarray:
        """``follow_paths`` of ``(P, H, 2)`` paths heading ``(P, H)`` from ``start`` ``(P,)``,
        the first ``needed`` ``(P,)`` (at least 1) steps of each, without the look-up: ``(P, H)``,
        NaN after each path's needed steps."""
        steps = flat_xy.shape[1]
        out = np.empty((start.size, steps))
        same_input = np.zeros((start.size, steps), dtype=bool)
        same_input[:, 1:] = (flat_xy[:, 1:] == flat_xy[:, :-1]).all(axis=-1) & (heading[:, 1:] == heading[:, :-1])
        # The steps after the needed ones join the last needed step's run: no search of their
        # own, and the steps before choose as they would on the whole path (runs are chosen in
        # step order, a path's first run from its start); they are set to NaN at the end.
        beyond = np.arange(steps) >= needed[:, None]
        same_input |= beyond
        run_at = np.flatnonzero(~same_input.ravel())  # each run's first step, flat (path * H + step)
        run_path, run_step = np.divmod(run_at, steps)
        run_len = np.diff(np.r_[run_at, out.size])
        # A run whose candidates all have one height (bit for bit: a road at one exact height,
        # as generated maps' flat roads are) has that height at every step, whatever the costs
        # and the height before (every cost is finite, so the choice is one of them): it takes
        # no plan cost and no choosing, and where its cell says so (``OneHeightCells``), no
        # search either.
        run_xy = flat_xy.reshape(-1, 2)[run_at]
        run_heading = heading.reshape(-1)[run_at]
        one_height = self.cells.heights(run_xy)
        search = np.flatnonzero(np.isnan(one_height))
        rows, sample, dx, dy = self.grid.within(run_xy[search])
        # Only the candidates that may be chosen from any height before (``_contenders``): the
        # others change no choice, so a run whose contenders share one height is a flat run too.
        if self._prunes_from(start):
            keep = np.flatnonzero(self._contenders(rows, sample, dx, dy, run_heading[search]))
            rows, sample, dx, dy = rows[keep], sample[keep], dx[keep], dy[keep]
        one_height[search] = self._one_height(rows, sample, search.size)
        rows = search[rows]
        flat_run = ~np.isnan(one_height)
        if flat_run.any():
            chosen = ~flat_run[rows]
            rows, sample, dx, dy = rows[chosen], sample[chosen], dx[chosen], dy[chosen]
            n = run_len[flat_run]
            at = np.repeat(run_at[flat_run] - (np.cumsum(n) - n), n) + np.arange(int(n.sum()))
            out.reshape(-1)[at] = np.repeat(one_height[flat_run], n)
        plan_m = self._plan_cost(rows, sample, dx, dy, run_heading)
        first = np.searchsorted(rows, np.arange(run_at.size))  # pairs come grouped by row, in order
        count = np.bincount(rows, minlength=run_at.size)
        opens_path = run_step == 0
        level_blind = self._level_blind(first, count, sample)
        end = np.where(flat_run, one_height, np.nan)  # the height after each run's last step
        # The first sweep: every run still to choose, from its path's start (a path's first run)
        # or the end of the run before (NaN where that is still to choose).
        redo = np.flatnonzero(~flat_run)
        before = np.where(opens_path, start[run_path], np.r_[np.nan, end[:-1]])[redo]
        chosen_from = np.zeros(run_at.size, dtype=np.int64)  # the bits of the height it was chosen from
        while redo.size:
            chosen_from[redo] = before.view(np.int64)
            todo, height = redo, before
            for k in range(steps):  # the k-th step of each run still choosing
                new = self._choice(height, first[todo], count[todo], sample, plan_m)
                out[run_path[todo], run_step[todo] + k] = new
                left = run_len[todo] - (k + 1)
                settled = (new == height) | (np.isnan(new) & np.isnan(height))
                done = (left == 0) | settled
                fill = np.flatnonzero(settled & (left > 0))
                if fill.size:  # a repeated step choosing from the height it gave: the same again
                    n = left[fill]
                    at = np.repeat(run_at[todo[fill]] + k + 1 - (np.cumsum(n) - n), n) + np.arange(int(n.sum()))
                    out.reshape(-1)[at] = np.repeat(new[fill], n)
                end[todo[done]] = new[done]
                todo, height = todo[~done], new[~done]
                if todo.size == 0:
                    break
            # Only a run right after one just chosen (on the same path, not flat) can have a new
            # height before it: the next sweep tests those alone, not every run.
            after = redo + 1
            after = after[after < run_at.size]
            after = after[~opens_path[after] & ~flat_run[after]]
            before = end[after - 1]
            changed = chosen_from[after] != before.view(np.int64)
            after, before = after[changed], before[changed]
            # A run chosen from a height that, like the new one, leaves every candidate's rise at
            # 0 has the same first choice from both, so the same heights: it is not redone.
            same = level_blind(chosen_from[after].view(np.float64), after) & level_blind(before, after)
            chosen_from[after[same]] = before[same].view(np.int64)
            redo, before = after[~same], before[~same]
        out[beyond] = np.nan
        return out


def _directions_rad(xy: np.ndarray) -> np.ndarray:
    """``(N,)`` the direction of a polyline at each point (of the segment it starts; the last
    point: of the last segment)."""
    d = np.diff(xy, axis=0)
    heading = np.arctan2(d[:, 1], d[:, 0])
    return np.r_[heading, heading[-1:]] if heading.size else np.zeros(len(xy))


def _upper_of(a: LanePiece, b: LanePiece) -> int | None:
    """The WOMD id of the lane of ``a`` and ``b`` that is higher where they cross in plan."""
    line_a, line_b = shapely.LineString(a.xy), shapely.LineString(b.xy)
    points = shapely.get_coordinates(shapely.intersection(line_a, line_b))
    if points.size == 0:
        return None
    at = points[:1]
    za = height_at(a.z, a.xy, shapely.line_locate_point(line_a, shapely.points(at)))[0]
    zb = height_at(b.z, b.xy, shapely.line_locate_point(line_b, shapely.points(at)))[0]
    if not np.isfinite(za - zb):
        return None
    return a.womd_id if za > zb else b.womd_id


def overlap_at_one_level(levels: RoadLevels | None, test, plan_boxes: np.ndarray, boxes: np.ndarray,
                         plan_road_z_m: float | None, road_z_m, valid_b: np.ndarray | None = None, **kwargs):
    """``test`` (``geometry.trajectories_overlap_same_time`` or ``_any_time``) of one plan
    ``(H, 5)`` against trajectories ``(..., T, 5)``, with the pairs on different road levels taken
    out: the 2-D test first, then its hits again with the road heights followed along the plan from
    ``plan_road_z_m`` and along each hit trajectory from its ``road_z_m`` (broadcast to the
    result's shape: the road under each agent now). Only 2-D hits are followed, and each only
    through the last step whose height the test can read (``_steps_read``), so a step without
    contact costs nothing more. Without ``levels`` (a flat map) or heights: the 2-D test.
    ``valid_b`` ``(..., T)`` is the test's mask for ``boxes``; ``kwargs`` go to ``test``.
    ``boxes`` may be prepared ``geometry.BoxTrajectories`` (they carry their mask: ``valid_b``
    None): the 2-D test takes them as they are, the test of the hits with heights their boxes and
    mask, as it would take the plain boxes (the same answers, to the bit)."""
    if isinstance(boxes, BoxTrajectories):
        if valid_b is not None:
            raise ValueError("prepared box trajectories carry their own validity: restrict them with only()")
        hit = test(plan_boxes, boxes, **kwargs)
        boxes, valid_b = boxes.boxes, boxes.valid
        # Every step valid: the plain test's answers without a mask (the ones ``plan_touch_steps`` keeps).
        if levels is not None and test is trajectories_overlap_any_time and not kwargs and valid_b.all():
            levels.remember_plan_touches(plan_boxes, boxes, hit)
    else:
        hit = test(plan_boxes, boxes, valid_b=valid_b, **kwargs)
        if levels is not None and test is trajectories_overlap_any_time and valid_b is None and not kwargs:
            levels.remember_plan_touches(plan_boxes, boxes, hit)
    if levels is None or plan_road_z_m is None or road_z_m is None or not hit.overlap.any():
        return hit
    idx = np.nonzero(hit.overlap)
    hit_boxes = np.broadcast_to(boxes, hit.overlap.shape + boxes.shape[-2:])[idx]
    start = np.broadcast_to(np.asarray(road_z_m, dtype=np.float64), hit.overlap.shape)[idx]
    plan_needed, hit_needed = _steps_read(hit, idx, plan_boxes, hit_boxes, **kwargs)
    if hit_boxes.shape[-2] == plan_boxes.shape[-2]:  # one pass for the plan and the hits
        both = np.concatenate([plan_boxes[None], hit_boxes])
        road = levels.follow_paths(both[..., :2], both[..., BoxColumn.HEADING], np.r_[plan_road_z_m, start],
                                   steps_needed=np.r_[plan_needed, hit_needed])
        plan_z, hit_z = road[0], road[1:]
    else:
        plan_z = levels.follow_paths(plan_boxes[:, :2], plan_boxes[:, BoxColumn.HEADING], plan_road_z_m,
                                     steps_needed=plan_needed)
        hit_z = levels.follow_paths(hit_boxes[..., :2], hit_boxes[..., BoxColumn.HEADING], start,
                                    steps_needed=hit_needed)
    # Only the hits whose heights may be vertically apart from the plan's somewhere are tested
    # again: for the others the test with heights is the 2-D test (``_may_be_apart``).
    check = np.flatnonzero(_may_be_apart(hit, plan_z, hit_z))
    if check.size == 0:
        return hit
    idx = tuple(i[check] for i in idx)
    hit_valid = None if valid_b is None else np.broadcast_to(valid_b, hit.overlap.shape + boxes.shape[-2:-1])[idx]
    again = test(plan_boxes, hit_boxes[check], valid_b=hit_valid, z_a=plan_z, z_b=hit_z[check], **kwargs)
    fields = [np.array(f, copy=True) for f in hit]
    for whole, part in zip(fields, again):
        whole[idx] = part
    return type(hit)(*fields)


def _may_be_apart(hit, plan_z: np.ndarray, hit_z: np.ndarray) -> np.ndarray:
    """``(n,)``: may the test with heights of one plan (heights ``plan_z`` ``(H,)``; for the
    same-time test also one plan per hit, ``(n, H)``) against n hit trajectories (heights
    ``hit_z`` ``(n, T)``) answer otherwise than the 2-D test ``hit``
    (its type says which test)? Heights enter those tests only as a mask of the step pairs at
    one level (``geometry.vertically_apart`` False, NaN included), so a hit none of whose step
    pairs is vertically apart has its 2-D answer to the bit. Same-time (``SameTimeOverlap``):
    step k with step k, at every step. Any-time (``AnyTimeOverlap``): any step with any, of
    which the farthest apart are the highest of one side's heights with the lowest of the
    other's (the float difference is monotonic in each height). Another test: every hit may."""
    if isinstance(hit, SameTimeOverlap):
        return vertically_apart(plan_z, hit_z).any(axis=-1)
    if not isinstance(hit, AnyTimeOverlap):
        return np.ones(hit_z.shape[0], dtype=bool)
    plan_lo, plan_hi = np.fmin.reduce(plan_z), np.fmax.reduce(plan_z)  # NaN only where all are
    hit_lo, hit_hi = np.fmin.reduce(hit_z, axis=-1), np.fmax.reduce(hit_z, axis=-1)
    return vertically_apart(plan_hi, hit_lo) | vertically_apart(hit_hi, plan_lo)


def same_time_hits_at_one_level(levels: RoadLevels, hit: SameTimeOverlap, plan_boxes: np.ndarray,
                                plan_road_z_m: np.ndarray, boxes: np.ndarray, valid: np.ndarray | None,
                                road_z_m: np.ndarray, swept: bool = True) -> SameTimeOverlap:
    """The 2-D answers ``hit`` ``(P, M)`` of ``trajectories_overlap_same_time(plan_boxes[:, None],
    boxes, swept=swept)`` (P plans ``(P, H, 5)`` against M trajectories ``(M, H, 5)`` of validity
    ``valid`` ``(M, H)``, None: finite steps) with the pairs on different road levels taken out:
    per pair, ``overlap_at_one_level``'s answer for that one plan against that trajectory, to the
    bit. Why: the reactive agents test several plans against everyone's futures and each other
    each step; one call for all of them (one follow of each plan and each hit trajectory, one test
    with heights of all the hits) instead of one ``overlap_at_one_level`` per plan.

    Per pair it is that function's pass over its hits: the plan's road followed from
    ``plan_road_z_m[p]``, the trajectory's from ``road_z_m[m]``, each only through the last step
    the test with heights can read (``geometry.same_time_steps_read``; a path hit by several
    pairs, through the most any of them reads: the heights after a pair's own steps change none of
    its answers, and a height depends on the steps before it alone), then the test with heights
    of the 2-D hits. A pair's answer depends on its two trajectories alone, so testing the hits
    together gives each its own answer."""
    idx = np.nonzero(hit.overlap)
    if idx[0].size == 0:
        return hit
    p, m = idx
    plan_boxes, boxes = np.asarray(plan_boxes, dtype=np.float64), np.asarray(boxes, dtype=np.float64)
    read = same_time_steps_read(plan_boxes[p], boxes[m], swept=swept)
    plans, plan_of = np.unique(p, return_inverse=True)
    targets, target_of = np.unique(m, return_inverse=True)
    needed = np.zeros(plans.size + targets.size, dtype=np.int64)
    np.maximum.at(needed, plan_of, read)
    np.maximum.at(needed, plans.size + target_of, read)
    paths = np.concatenate([plan_boxes[plans], boxes[targets]])
    start = np.r_[np.asarray(plan_road_z_m, dtype=np.float64)[plans], np.asarray(road_z_m, dtype=np.float64)[targets]]
    road = levels.follow_paths(paths[..., :2], paths[..., BoxColumn.HEADING], start, steps_needed=needed)
    z_a, z_b = road[plan_of], road[plans.size + target_of]
    # The pairs at one level at every step keep their 2-D answers.
    check = np.flatnonzero(_may_be_apart(hit, z_a, z_b))
    if check.size == 0:
        return hit
    p, m, idx = p[check], m[check], (p[check], m[check])
    hit_valid = None if valid is None else np.asarray(valid, dtype=bool)[m]
    again = trajectories_overlap_same_time(plan_boxes[p], boxes[m], valid_b=hit_valid, swept=swept,
                                           z_a=z_a[check], z_b=z_b[check])
    overlap, first = hit.overlap.copy(), hit.first_step.copy()
    overlap[idx], first[idx] = again.overlap, again.first_step
    return SameTimeOverlap(overlap, first)


def _steps_read(hit, idx, plan_boxes: np.ndarray, hit_boxes: np.ndarray, swept: bool = True,
                tolerance_m: float = TOUCH_TOLERANCE_M, **_) -> tuple[int, np.ndarray]:
    """How many leading steps of the plan (an int) and of each hit trajectory ``(n,)`` the test
    with heights can read (``geometry.any_time_steps_read`` from the 2-D answer ``hit`` at
    ``idx``, ``geometry.same_time_steps_read`` from the boxes): the heights after them change
    none of its answers, so they are not followed. Another test's result: every step."""
    if isinstance(hit, AnyTimeOverlap):
        plan_read, hit_read = any_time_steps_read(hit)
        plan_read, hit_read = plan_read[idx], hit_read[idx]
    elif isinstance(hit, SameTimeOverlap):
        hit_read = same_time_steps_read(plan_boxes, hit_boxes, swept=swept, tolerance_m=tolerance_m)
        plan_read = hit_read
    else:
        return plan_boxes.shape[-2], np.full(hit_boxes.shape[0], hit_boxes.shape[-2], dtype=np.int64)
    return int(plan_read.max()), hit_read


def boxes_on_path_at_one_level(levels: RoadLevels | None, plan_boxes: np.ndarray, boxes: np.ndarray,
                               plan_road_z_m: float | None, road_z_m) -> np.ndarray:
    """``(C,)``: does each of ``boxes`` ``(C, 5)`` (road users now) overlap the path ``(H, 5)``,
    at one road level: ``overlap_at_one_level(levels, trajectories_overlap_any_time, plan_boxes,
    boxes[:, None], ...).overlap`` to the bit. A box against a path is ``geometry.box_meets_path``
    (the any-time test of a one-box trajectory, without its set-up, most of its cost for a few
    boxes); only its hits are followed to their road levels, as ``overlap_at_one_level`` does,
    and tested again at the path's steps that meet the box (``geometry.path_boxes_meeting_box``:
    the any-time test's ``touched_a`` of a one-box trajectory), not by the general test twice.
    The "ahead on my path" rules of the ``p4p`` predictor and the reactive agents."""
    if levels is None or plan_road_z_m is None or road_z_m is None:
        return np.array([box_meets_path(plan_boxes, box) for box in boxes], dtype=bool)
    plan_boxes = np.asarray(plan_boxes, dtype=np.float64)
    boxes = np.asarray(boxes, dtype=np.float64)
    touched = np.array([path_boxes_meeting_box(plan_boxes, box) for box in boxes], dtype=bool).reshape(
        len(boxes), plan_boxes.shape[0])  # (M, H)
    ahead = touched.any(axis=1)
    if not ahead.any():
        return ahead
    hit = np.flatnonzero(ahead)
    hit_boxes, touched = boxes[hit], touched[hit]
    # As ``overlap_at_one_level`` follows them: the path through its last step meeting any of
    # the boxes (``geometry.any_time_steps_read``), each box (a one-step path) from the road
    # under its road user now.
    plan_needed = int(np.max(plan_boxes.shape[0] - np.argmax(touched[:, ::-1], axis=1)))
    plan_z = levels.follow_paths(plan_boxes[:, :2], plan_boxes[:, BoxColumn.HEADING], plan_road_z_m,
                                 steps_needed=plan_needed)
    box_z = levels.follow_paths(hit_boxes[:, None, :2], hit_boxes[:, None, BoxColumn.HEADING],
                                np.asarray(road_z_m, dtype=np.float64)[hit], steps_needed=np.ones(hit.size, dtype=np.int64))
    ahead[hit] = (touched & ~vertically_apart(plan_z[None], box_z)).any(axis=1)
    return ahead

