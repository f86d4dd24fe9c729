"""One panel: a run's map and, per step, its agents, the ego's plan and the predicted conflicts.

What a panel shows at step ``t`` (the paper's Figures 4-5): every agent as an oriented box at its
state of step ``t``, filled by type, labelled with its id, with a tick towards its front; the ego
(blue) and the plan it follows from ``t`` (solid, a dot per second) and its nominal plan
(dashed); for each agent whose predicted samples cross the nominal plan (made at ``t-1``), the
six samples (solid where they hit the plan), the cross point (x, with the seconds until the ego
gets there) and the relation (the agent passes first: red, it yields: green); signals at their
state of ``t``; above, time, predictor and ego speed, and inside a status line (who the plan
yields to, emergency, collision).

Why "artists updated in place": a panel creates every artist once and each ``show(step)`` only
swaps their data, so a video frame costs the drawing of the moving things, not a new figure.
Every per-step artist is marked animated; ``frames.py`` draws the rest once into a background.
"""

from __future__ import annotations

import numpy as np
from matplotlib.collections import LineCollection, PolyCollection
from matplotlib.transforms import offset_copy

from p4p_sumo.scenario import STEP_S, ObjectType, StateColumn
from p4p_sumo.geometry import box_corners
from p4p_sumo.render import style
from p4p_sumo.render.map_layer import SignalLayer, draw_static_map
from p4p_sumo.render.recording import RunRecording

#: Where the status box wraps its list of relations (about a 600 px wide panel).
_STATUS_LINE_CHARS = 80
#: Cross points closer than this to an earlier one get no time label of their own.
_CROSS_LABEL_SPACING_M = 4.0


def _type_colour(object_type: int) -> str:
    try:
        return style.TYPE_COLOURS[ObjectType(int(object_type))]
    except ValueError:
        return style.TYPE_COLOURS[ObjectType.OTHER]


class ScenePanel:
    """The drawing of one recording on one ``Axes``."""

    def __init__(self, ax, recording: RunRecording):
        self.ax = ax
        self.recording = recording
        self._ego = recording.ego_index
        self._type_colours = [_type_colour(t) for t in recording.object_types.tolist()]
        ax.set_facecolor(style.BACKGROUND)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xticks([])
        ax.set_yticks([])
        draw_static_map(ax, recording.scenario)
        self.animated: list = []

        def keep(artist):
            artist.set_animated(True)
            self.animated.append(artist)
            return artist

        self._signals = SignalLayer(ax, recording.scenario)
        if self._signals.artist is not None:
            keep(self._signals.artist)
        self._nominal = keep(ax.plot([], [], color=style.NOMINAL, lw=style.NOMINAL_WIDTH, ls=(0, (5, 3)), zorder=6)[0])
        self._samples_miss = keep(ax.add_collection(LineCollection([], linewidths=style.SAMPLE_MISS_WIDTH,
                                                                   linestyles=(0, (2, 2)), alpha=0.7, zorder=7)))
        self._samples_hit = keep(ax.add_collection(LineCollection([], linewidths=style.SAMPLE_HIT_WIDTH, alpha=0.9,
                                                                  zorder=8)))
        self._agents = keep(ax.add_collection(PolyCollection([], edgecolors=style.AGENT_EDGE,
                                                             linewidths=style.AGENT_EDGE_WIDTH, zorder=9)))
        self._ticks = keep(ax.add_collection(LineCollection([], colors=style.AGENT_EDGE, linewidths=0.8, zorder=10)))
        self._plan = keep(ax.plot([], [], color=style.PLAN, lw=style.PLAN_WIDTH, marker="o", ms=3.5, zorder=11)[0])
        self._ego_box = keep(ax.add_collection(PolyCollection([], facecolors=style.EGO_FACE, edgecolors=style.EGO_EDGE,
                                                              linewidths=1.2, zorder=12)))
        self._cross = keep(ax.scatter([], [], s=style.CROSS_MARKER_SIZE, marker="X", edgecolors="black",
                                      linewidths=0.8, zorder=13))
        # One id label per track, moved and shown per step (clip_on: labels stay inside the panel).
        # A vehicle's id is written along its box (it fits there, and queued or parked cars do
        # not overprint each other); a pedestrian's or cyclist's box is too small: beside it.
        beside = offset_copy(ax.transData, fig=ax.figure, x=0, y=8, units="points")
        self._rotate_id = [int(t) not in (ObjectType.PEDESTRIAN, ObjectType.CYCLIST)
                           for t in recording.object_types.tolist()]
        self._ids = [keep(ax.text(0, 0, str(int(i)), fontsize=style.AGENT_ID_SIZE, ha="center", va="center",
                                  color="#1b1f24", clip_on=True, visible=False, zorder=14,
                                  rotation_mode="anchor", transform=ax.transData if rotate else beside))
                     for i, rotate in zip(recording.track_ids.tolist(), self._rotate_id)]
        # The ego's label goes beside its box: inside, it would cover the blue that marks it.
        self._rotate_id[self._ego] = False
        ego_label = self._ids[self._ego]
        ego_label.set_transform(offset_copy(ax.transData, fig=ax.figure, x=0, y=12, units="points"))
        ego_label.set_text("ego")
        ego_label.set_color(style.EGO_EDGE)
        ego_label.set_fontweight("bold")
        ego_label.set_fontsize(style.LABEL_SIZE + 0.5)
        self._label_transform = offset_copy(ax.transData, fig=ax.figure, x=0, y=15, units="points")
        self._cross_transform = offset_copy(ax.transData, fig=ax.figure, x=0, y=-11, units="points")
        self._relation_labels: list = []  # pools, grown on demand
        self._cross_labels: list = []
        self._title = keep(ax.set_title("", loc="left", fontsize=style.TITLE_SIZE, fontweight="bold"))
        self._status = keep(ax.text(0.01, 0.985, "", transform=ax.transAxes, ha="left", va="top",
                                    fontsize=style.STATUS_SIZE, zorder=20,
                                    bbox=dict(boxstyle="round,pad=0.3", fc="white", ec="#999999", alpha=0.9)))

    # -- view -----------------------------------------------------------------------------------
    def set_view(self, box: tuple[float, float, float, float]) -> None:
        """Show ``(xmin, ymin, xmax, ymax)``, widened to the panel's aspect (equal scales)."""
        x0, y0, x1, y1 = box
        width_px, height_px = _axes_pixels(self.ax)
        cx, cy, w, h = (x0 + x1) / 2, (y0 + y1) / 2, x1 - x0, y1 - y0
        if w / h < width_px / height_px:
            w = h * width_px / height_px
        else:
            h = w * height_px / width_px
        self.ax.set_xlim(cx - w / 2, cx + w / 2)
        self.ax.set_ylim(cy - h / 2, cy + h / 2)

    # -- per step --------------------------------------------------------------------------------
    def show(self, step: int) -> None:
        """Put every per-step artist at ``step`` (a step past the run's end shows its last one)."""
        rec = self.recording
        step = _nearest_recorded(rec.step_numbers, step)
        row = rec.steps[step]
        self._signals.update(step)
        states, valid = rec.states[:, step], rec.valid[:, step].copy()
        conflicts = row.get("predicted_conflicts") or []
        relation_of = {int(c["agent_id"]): c["relation"] for c in conflicts}

        # Agents (the ego apart, drawn above its plan)
        others = np.flatnonzero(valid)
        others = others[others != self._ego]
        corners, fronts = _boxes(states[others])
        self._agents.set_verts(list(corners))
        self._agents.set_facecolors([self._type_colours[i] for i in others.tolist()])
        ids = rec.track_ids[others].tolist()
        self._agents.set_edgecolors([style.RELATION_COLOURS.get(relation_of.get(i), style.AGENT_EDGE) for i in ids])
        self._agents.set_linewidths([style.CONFLICT_EDGE_WIDTH if i in relation_of else style.AGENT_EDGE_WIDTH
                                     for i in ids])
        centres = states[others][:, [StateColumn.X, StateColumn.Y]]
        self._ticks.set_segments(list(np.stack([centres, fronts], axis=1)))
        for label in self._ids:
            label.set_visible(False)
        # Only labels inside the view: text is most of a frame's drawing time.
        (x0, x1), (y0, y1) = self.ax.get_xlim(), self.ax.get_ylim()
        xs, ys = states[others, StateColumn.X], states[others, StateColumn.Y]
        for i in others[(xs > x0) & (xs < x1) & (ys > y0) & (ys < y1)].tolist():
            self._place_id(i, states[i])

        ego_state = states[self._ego]
        collided = bool(row.get("collision_with"))
        if valid[self._ego]:
            ego_corners, _ = _boxes(ego_state[None])
            self._ego_box.set_verts(list(ego_corners))
            self._ego_box.set_edgecolors(style.PASSES if collided else style.EGO_EDGE)
            self._ego_box.set_linewidths(2.5 if collided else 1.2)
            self._place_id(self._ego, ego_state)
        else:
            self._ego_box.set_verts([])
        plan = np.asarray(row.get("plan_xy") or np.zeros((0, 2)), dtype=float).reshape(-1, 2)
        nominal = np.asarray(row.get("nominal_xy") or np.zeros((0, 2)), dtype=float).reshape(-1, 2)
        self._plan.set_data(plan[:, 0], plan[:, 1])
        self._nominal.set_data(nominal[:, 0], nominal[:, 1])

        self._show_conflicts(step, conflicts, states, valid)
        self._title.set_text(
            f"predictor {rec.predictor}   t = {rec.seconds_into_run(step):.1f} s (step {step})   "
            f"ego {float(row['ego'][3]):.1f} m/s"
        )
        self._status.set_text(_status_line(row, conflicts, step != _last(rec), rec))
        self._status.set_color(style.PASSES if collided or row.get("emergency") else "#222222")

    def _place_id(self, i: int, state: np.ndarray) -> None:
        label = self._ids[i]
        label.set_position((state[StateColumn.X], state[StateColumn.Y]))
        if self._rotate_id[i]:
            label.set_rotation(_upright_degrees(state[StateColumn.HEADING]))
        label.set_visible(True)

    def _show_conflicts(self, step: int, conflicts: list[dict], states: np.ndarray, valid: np.ndarray) -> None:
        rec = self.recording
        hit_lines, hit_colours, miss_lines, miss_colours = [], [], [], []
        cross_xy, cross_colours = [], []
        timed = 0  # cross points that got a "+s" label
        # A conflict revealed only by samples the predictor re-timed (p4p) has no cross point.
        by_cross = sorted(conflicts, key=lambda c: np.inf if c.get("cross_step") is None else int(c["cross_step"]))
        for n, conflict in enumerate(by_cross):
            colour = style.RELATION_COLOURS.get(conflict["relation"], "#555555")
            samples = np.asarray(conflict["samples_xy"], dtype=float)
            rows = np.flatnonzero(rec.track_ids == int(conflict["agent_id"]))
            start = None
            if rows.size and valid[rows[0]]:
                start = states[rows[0], [StateColumn.X, StateColumn.Y]]
            hit = set(int(k) for k in conflict.get("samples_hit", []))
            for k, sample in enumerate(samples):
                line = sample if start is None else np.vstack([start, sample])
                (hit_lines if k in hit else miss_lines).append(line)
                (hit_colours if k in hit else miss_colours).append(colour)
            anchor = start if start is not None else samples[0, 0]
            source = "" if conflict.get("relation_source") == "relation_predictor" else "*"
            word = style.RELATION_WORDS.get(conflict["relation"], conflict["relation"])
            self._relation_label(n, anchor, f"{conflict['agent_id']} {word}{source}", colour)
            if conflict.get("cross_point") is None:
                continue
            cross_xy.append(conflict["cross_point"])
            cross_colours.append(colour)
            # Several agents often cross at one place: only the earliest there gets its time.
            point = np.asarray(conflict["cross_point"], dtype=float)
            if all(np.hypot(*(point - np.asarray(p, dtype=float))) > _CROSS_LABEL_SPACING_M for p in cross_xy[:-1]):
                ahead = (int(conflict["cross_step"]) - step) * STEP_S
                self._cross_label(timed, point, f"{ahead:+.1f} s", colour)
                timed += 1
        for label in self._relation_labels[len(conflicts):]:
            label.set_visible(False)
        for label in self._cross_labels[timed:]:
            label.set_visible(False)
        self._samples_hit.set_segments(hit_lines)
        self._samples_hit.set_colors(hit_colours)
        self._samples_miss.set_segments(miss_lines)
        self._samples_miss.set_colors(miss_colours)
        self._cross.set_offsets(np.asarray(cross_xy, dtype=float).reshape(-1, 2))
        self._cross.set_facecolors(cross_colours)

    def _relation_label(self, n: int, xy, text: str, colour: str) -> None:
        label = self._pooled(self._relation_labels, n, self._label_transform, style.LABEL_SIZE, "bold")
        label.set_position((float(xy[0]), float(xy[1])))
        label.set_text(text)
        label.get_bbox_patch().set_facecolor(colour)
        label.set_visible(True)

    def _cross_label(self, n: int, xy, text: str, colour: str) -> None:
        label = self._pooled(self._cross_labels, n, self._cross_transform, style.LABEL_SIZE - 0.5, "normal")
        label.set_position((float(xy[0]), float(xy[1])))
        label.set_text(text)
        label.get_bbox_patch().set_edgecolor(colour)
        label.set_visible(True)

    def _pooled(self, pool: list, n: int, transform, size: float, weight: str):
        while len(pool) <= n:
            relation = pool is self._relation_labels
            label = self.ax.text(0, 0, "", transform=transform, ha="center", va="bottom" if relation else "top",
                                 fontsize=size, fontweight=weight, color="white" if relation else "#222222",
                                 clip_on=True, zorder=15,
                                 bbox=dict(boxstyle="round,pad=0.2", fc="white", ec="white" if relation else "#888888",
                                           lw=0.8, alpha=0.92))
            label.set_animated(True)
            self.animated.append(label)
            pool.append(label)
        return pool[n]


def _upright_degrees(heading_rad: float) -> float:
    """The heading as a text angle that never reads upside down: in (-90, 90]."""
    deg = float(np.degrees(heading_rad)) % 360.0
    if deg > 270.0:
        deg -= 360.0
    elif deg > 90.0:
        deg -= 180.0
    return deg


def _boxes(states: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Corners ``(n, 4, 2)`` and front-centre points ``(n, 2)`` of states' boxes."""
    length = np.maximum(states[:, StateColumn.LENGTH], style.MIN_BOX_M)
    width = np.maximum(states[:, StateColumn.WIDTH], style.MIN_BOX_M)
    x, y, heading = states[:, StateColumn.X], states[:, StateColumn.Y], states[:, StateColumn.HEADING]
    corners = box_corners(x, y, heading, length, width)
    fronts = np.stack([x + 0.5 * length * np.cos(heading), y + 0.5 * length * np.sin(heading)], axis=-1)
    return corners.reshape(-1, 4, 2), fronts.reshape(-1, 2)


def _status_line(row: dict, conflicts: list[dict], running: bool, rec: RunRecording) -> str:
    parts = []
    if row.get("collision_with"):
        parts.append(f"COLLISION with {', '.join(map(str, row['collision_with']))}")
    if row.get("emergency"):
        parts.append("EMERGENCY STOP")
    if row.get("yielded_to"):
        parts.append(f"plan yields to {', '.join(map(str, row['yielded_to']))}")
    elif not row.get("plan_revised"):
        parts.append("nominal plan kept")
    if not running:
        end = "collision" if rec.result.get("collision") else "end of log"
        parts.append(f"run ended ({end})")
    if not conflicts:
        return "  |  ".join(parts + ["no predicted conflict"])
    # The relations again in words: an agent may be out of the view while its samples are in it.
    relations = [f"{c['agent_id']} {style.RELATION_WORDS.get(c['relation'], c['relation'])}" for c in conflicts]
    lines, line = [], f"predicted conflict{'s' if len(conflicts) > 1 else ''}:"
    for k, word in enumerate(relations):
        piece = f" {word}{',' if k < len(relations) - 1 else ''}"
        if len(line) + len(piece) > _STATUS_LINE_CHARS:
            lines.append(line)
            line = "   "
        line += piece
    return "\n".join(["  |  ".join(parts)] + lines + [line])


def _nearest_recorded(numbers: list[int], step: int) -> int:
    """The last recorded step at or before ``step`` (the first one before the run starts)."""
    earlier = [s for s in numbers if s <= step]
    return earlier[-1] if earlier else numbers[0]


def _last(rec: RunRecording) -> int:
    return rec.step_numbers[-1]


def _axes_pixels(ax) -> tuple[float, float]:
    fig = ax.figure
    pos = ax.get_position()
    return pos.width * fig.get_figwidth() * fig.dpi, pos.height * fig.get_figheight() * fig.dpi


def view_box(recordings: list[RunRecording], steps: list[int] | None, margin_m: float = 15.0,
             min_size_m: float = 70.0, agents_within_m: float = 50.0) -> tuple[float, float, float, float]:
    """The area worth showing: the ego at the steps, its plans, the conflicting agents and the
    cross points, plus a margin. Conflicting agents count only within ``agents_within_m`` of
    the ego: one 100 m out would shrink everything (its samples still run into the view, and the
    status line names its relation). ``steps`` None = every step of each run (a video's fixed
    view): there only the plans' first 3 s count, not the last plans' 8 s."""
    plan_points = None if steps is not None else 4  # plan_xy holds a point per second
    points = []
    for rec in recordings:
        chosen = rec.step_numbers if steps is None else [_nearest_recorded(rec.step_numbers, s) for s in steps]
        ego = rec.ego_index
        for s in chosen:
            row = rec.steps[s]
            ego_xy = rec.states[ego, s, :2] if rec.valid[ego, s] else np.asarray(row["ego"][:2], dtype=float)
            points.append(ego_xy)
            points.extend(np.asarray(row.get("plan_xy") or [], dtype=float).reshape(-1, 2)[:plan_points])
            for c in row.get("predicted_conflicts") or []:
                if c.get("cross_point") is not None:
                    points.append(np.asarray(c["cross_point"], dtype=float))
                r = np.flatnonzero(rec.track_ids == int(c["agent_id"]))
                if r.size and rec.valid[r[0], s] and np.hypot(*(rec.states[r[0], s, :2] - ego_xy)) <= agents_within_m:
                    points.append(rec.states[r[0], s, :2])
    xy = np.asarray(points, dtype=float).reshape(-1, 2)
    xy = xy[np.all(np.isfinite(xy), axis=1)]
    if not len(xy):
        raise ValueError("nothing to show: the run has no ego position")
    lo, hi = xy.min(axis=0) - margin_m, xy.max(axis=0) + margin_m
    centre, size = (lo + hi) / 2, np.maximum(hi - lo, min_size_m)
    (x0, y0), (x1, y1) = centre - size / 2, centre + size / 2
    return float(x0), float(y0), float(x1), float(y1)


def follow_box(rec: RunRecording, step: int, width_m: float) -> tuple[float, float, float, float]:
    """``width_m`` wide, centred on the ego at ``step``; its height is made small so that
    ``set_view`` sets it from the panel's aspect and the width stays ``width_m``."""
    s = _nearest_recorded(rec.step_numbers, step)
    x, y = rec.states[rec.ego_index, s, :2]
    if not np.isfinite(x):
        x, y = rec.steps[s]["ego"][:2]
    half = width_m / 2
    return float(x - half), float(y - half / 8), float(x + half), float(y + half / 8)
