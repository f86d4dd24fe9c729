"""From recordings to pixel frames: the figure layout (one panel per run, side by side), the
legend, and the per-frame drawing.

Why a cached background: with a fixed view the map, legend and scale bar never change, so they
are drawn once (``canvas.draw`` skips the artists marked animated) and each frame restores that
bitmap and draws only the per-step artists: an 80-step video costs a few ms of drawing per frame
instead of a full figure. ``follow_ego`` moves the view every step, so there the whole figure is
drawn per frame (slower, still correct).

No pyplot: the figure has its own Agg canvas, so rendering keeps no global state and needs no
display.
"""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from p4p_sumo.scenario import ObjectType
from p4p_sumo.render import style
from p4p_sumo.render.recording import RunRecording
from p4p_sumo.render.scene import ScenePanel, follow_box, view_box

HEIGHT_PX = 720  # 16:9 at 1280 wide; even, as H.264 needs
_TOP_PX, _BOTTOM_PX, _SIDE_PX, _GAP_PX = 58, 46, 6, 10
#: The width of the view that ``follow_ego`` keeps around the ego.
FOLLOW_WIDTH_M = 90.0


class FrameRenderer:
    """Draws the frames of one or more runs of the same scenario (one panel each).

    ``view_steps``: the steps the fixed view must contain (None: every step of every run, as a
    video needs). ``follow_ego``: centre each panel on its ego every frame instead.
    """

    def __init__(self, recordings: list[RunRecording], *, view_steps: list[int] | None = None,
                 follow_ego: bool = False, follow_width_m: float = FOLLOW_WIDTH_M):
        if not recordings:
            raise ValueError("no recording to render")
        self.recordings = recordings
        self.follow_ego = follow_ego
        self.follow_width_m = follow_width_m
        self.figure = Figure(figsize=(style.WIDTH_PX / style.DPI, HEIGHT_PX / style.DPI), dpi=style.DPI,
                             facecolor="white")
        self.canvas = FigureCanvasAgg(self.figure)
        n = len(recordings)
        panel_px = (style.WIDTH_PX - 2 * _SIDE_PX - (n - 1) * _GAP_PX) / n
        self.panels = []
        for k, rec in enumerate(recordings):
            left = (_SIDE_PX + k * (panel_px + _GAP_PX)) / style.WIDTH_PX
            ax = self.figure.add_axes((left, _BOTTOM_PX / HEIGHT_PX, panel_px / style.WIDTH_PX,
                                       (HEIGHT_PX - _TOP_PX - _BOTTOM_PX) / HEIGHT_PX))
            self.panels.append(ScenePanel(ax, rec))
        self._add_heading_and_legend()
        if not follow_ego:
            box = view_box(recordings, view_steps)
            for panel in self.panels:
                panel.set_view(box)
                _add_scale_bar(panel.ax)
        else:
            for panel in self.panels:
                panel.set_view(follow_box(panel.recording, panel.recording.step_numbers[0], follow_width_m))
                _add_scale_bar(panel.ax)
        self._animated = sorted((a for p in self.panels for a in p.animated), key=lambda a: a.get_zorder())
        self._background = None

    @property
    def steps(self) -> list[int]:
        """Every step any of the runs reached, in order: the frames of a video."""
        return sorted({s for rec in self.recordings for s in rec.step_numbers})

    @property
    def size_px(self) -> tuple[int, int]:
        width, height = self.canvas.get_width_height()
        return int(width), int(height)

    def frame(self, step: int) -> np.ndarray:
        """``(H, W, 3)`` uint8 picture of every panel at ``step``."""
        for panel in self.panels:
            if self.follow_ego:
                panel.set_view(follow_box(panel.recording, step, self.follow_width_m))
            panel.show(step)
        if self.follow_ego or self._background is None:
            self.canvas.draw()  # everything not animated: map, legend, scale bar
            self._background = self.canvas.copy_from_bbox(self.figure.bbox)
        else:
            self.canvas.restore_region(self._background)
        # Animated artists have to be pooled labels too (created while showing), so refresh.
        self._animated = sorted((a for p in self.panels for a in p.animated), key=lambda a: a.get_zorder())
        for artist in self._animated:
            if artist.get_visible():
                self.figure.draw_artist(artist)
        return np.asarray(self.canvas.buffer_rgba())[..., :3].copy()

    def frames(self, steps: list[int] | None = None) -> Iterator[np.ndarray]:
        for step in self.steps if steps is None else steps:
            yield self.frame(step)

    def _add_heading_and_legend(self) -> None:
        first = self.recordings[0]
        r = first.result
        self.figure.text(_SIDE_PX / style.WIDTH_PX, 1 - 8 / HEIGHT_PX,
                         f"scenario {first.scenario.scenario_id}   ego {first.ego_id}   agents {r.get('agents', '?')}   "
                         f"seed {r.get('seed', '?')}   planner {r.get('planner_preset', '?')}",
                         ha="left", va="top", fontsize=9, color="#444444")
        handles = [
            Patch(fc=style.EGO_FACE, ec=style.EGO_EDGE, label="ego"),
            Line2D([], [], color=style.PLAN, lw=style.PLAN_WIDTH, marker="o", ms=3.5, label="plan (dot = 1 s)"),
            Line2D([], [], color=style.NOMINAL, lw=style.NOMINAL_WIDTH, ls=(0, (5, 3)), label="nominal plan"),
            Patch(fc=style.TYPE_COLOURS[ObjectType.VEHICLE], ec=style.AGENT_EDGE, label="vehicle"),
            Patch(fc=style.TYPE_COLOURS[ObjectType.PEDESTRIAN], ec=style.AGENT_EDGE, label="pedestrian"),
            Patch(fc=style.TYPE_COLOURS[ObjectType.CYCLIST], ec=style.AGENT_EDGE, label="cyclist"),
            Patch(fc=style.TYPE_COLOURS[ObjectType.OTHER], ec=style.AGENT_EDGE, label="other"),
            Line2D([], [], color=style.PASSES, lw=style.SAMPLE_HIT_WIDTH, label="agent passes (ego yields)"),
            Line2D([], [], color=style.YIELDS, lw=style.SAMPLE_HIT_WIDTH, label="agent yields"),
            Line2D([], [], color="#555555", lw=style.SAMPLE_MISS_WIDTH, ls=(0, (2, 2)), label="sample missing the plan"),
            Line2D([], [], ls="none", marker="X", ms=8, mfc="#888888", mec="black", label="cross point (+s to it)"),
            Line2D([], [], ls="none", marker="o", ms=7, mfc=style.SIGNAL_STOP, mec="#222222", label="signal stop"),
            Line2D([], [], ls="none", marker="o", ms=7, mfc=style.SIGNAL_CAUTION, mec="#222222", label="caution"),
            Line2D([], [], ls="none", marker="o", ms=7, mfc=style.SIGNAL_GO, mec="#222222", label="go"),
            Line2D([], [], ls="none", marker="8", ms=9, mfc=style.STOP_SIGN, mec="white", label="stop sign"),
        ]
        self.figure.legend(handles=handles, loc="lower center", ncol=8, fontsize=7.5, frameon=False,
                           bbox_to_anchor=(0.5, 0.0), handlelength=1.8, columnspacing=1.2)
        self.figure.text(1 - _SIDE_PX / style.WIDTH_PX, 1 - 8 / HEIGHT_PX,
                         "* relation from the samples (no relation predictor)", ha="right", va="top",
                         fontsize=7.5, color="#666666")


_NICE_M = (1, 2, 5, 10, 20, 25, 50, 100, 200, 500, 1000)


def _add_scale_bar(ax) -> None:
    """A bar of a round length (about a sixth of the view) in the lower right corner."""
    x0, x1 = ax.get_xlim()
    width_m = x1 - x0
    length = max(n for n in _NICE_M if n <= max(width_m / 6, _NICE_M[0]))
    frac = length / width_m
    ax.plot([0.97 - frac, 0.97], [0.03, 0.03], transform=ax.transAxes, color="#222222", lw=2.5,
            solid_capstyle="butt", zorder=20)
    ax.text(0.97 - frac / 2, 0.045, f"{length} m", transform=ax.transAxes, ha="center", va="bottom",
            fontsize=8, color="#222222", zorder=20)
