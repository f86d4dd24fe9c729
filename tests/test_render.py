"""``render``: pictures and videos of runs, checked by what they show, not by how they are made.

One short live run of a bundled scenario (signals, predicted conflicts from its first step) feeds
every case: the PNG is 1280 px wide with the ego's blue where the ego is, the GIF has one frame
per step, a run saved by ``run --out`` renders to the same pixels as the live one, and bad input
is a one-line error.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from matplotlib.colors import to_rgb
from matplotlib.path import Path as MplPath
from PIL import Image

from p4p_sumo.scenario import StateColumn
from p4p_sumo.cli import main
from p4p_sumo.render import style
from p4p_sumo.render.frames import FrameRenderer
from p4p_sumo.render.live import record_runs
from p4p_sumo.simulation.options import RunOptions
from p4p_sumo.render.output import render_to_file
from p4p_sumo.render.recording import RunRecording
from p4p_sumo.render.scene import _boxes

SCENARIO = "63eea32ffa1a8e1a"  # bundled: signals, 4 predicted conflicts at step 11
STEPS = 8


@pytest.fixture(scope="module")
def live_outputs():
    """The recording and the RunOutput it came from (so a saved copy can be written)."""
    from p4p_sumo.simulation.runner import prepare_scenario, run_prepared

    scenario, network = prepare_scenario(None, SCENARIO)
    output = run_prepared(scenario, network, RunOptions(predictor="cv", max_steps=STEPS))
    return RunRecording.from_output(scenario, output), output


@pytest.fixture(scope="module")
def recording(live_outputs):
    return live_outputs[0]


def _colour_share(frame: np.ndarray, polygon_px: np.ndarray, colour: str, tol: int = 12) -> float:
    """Share of the pixels inside ``polygon_px`` (display coordinates) that are ``colour``."""
    height, width = frame.shape[:2]
    cols, rows = np.meshgrid(np.arange(width), np.arange(height))
    centres = np.stack([cols.ravel() + 0.5, (height - rows.ravel()) - 0.5], axis=1)
    inside = MplPath(polygon_px).contains_points(centres).reshape(height, width)
    target = np.round(np.array(to_rgb(colour)) * 255)
    match = np.all(np.abs(frame.astype(int) - target) <= tol, axis=-1)
    return float(match[inside].mean()) if inside.any() else 0.0


def test_png_is_1280_wide_and_the_ego_is_drawn_where_it_is(recording, tmp_path):
    step = recording.default_step()
    renderer = FrameRenderer([recording], view_steps=[step])
    frame = renderer.frame(step)
    assert frame.shape == (720, style.WIDTH_PX, 3)
    ego_state = recording.states[recording.ego_index, step]
    corners, _ = _boxes(ego_state[None])
    ax = renderer.panels[0].ax
    ego_px = ax.transData.transform(corners[0])
    # Most of the ego's box is ego blue (the rest: its "ego" label and the plan's first dot).
    assert _colour_share(frame, ego_px, style.EGO_FACE) > 0.5
    # The same place without the ego: no blue there, so the blue is the ego's box, not the map.
    ego_row = recording.track_ids == recording.ego_id
    without = RunRecording(recording.scenario, recording.result, recording.steps, recording.states,
                           np.where(ego_row[:, None], False, recording.valid), recording.track_ids,
                           recording.object_types, recording.ego_id)
    other = FrameRenderer([without], view_steps=[step])
    other_frame = other.frame(step)
    np.testing.assert_allclose(other.panels[0].ax.get_xlim(), ax.get_xlim())
    assert _colour_share(other_frame, ego_px, style.EGO_FACE) < _colour_share(frame, ego_px, style.EGO_FACE) / 2

    out = tmp_path / "step.png"
    summary = render_to_file([recording], out, step=step)
    assert Image.open(out).size == (style.WIDTH_PX, 720)
    assert summary.steps == (step,)


def test_conflicts_signals_and_title_at_a_step(recording):
    step = recording.default_step()
    renderer = FrameRenderer([recording], view_steps=[step])
    renderer.frame(step)
    panel = renderer.panels[0]
    conflicts = recording.steps[step]["predicted_conflicts"]
    assert conflicts  # the bundled scenario has predicted conflicts from its first step
    np.testing.assert_allclose(np.sort(panel._cross.get_offsets(), axis=0),
                               np.sort(np.array([c["cross_point"] for c in conflicts]), axis=0))
    labels = [t.get_text() for t in panel._relation_labels if t.get_visible()]
    for c in conflicts:
        word = style.RELATION_WORDS[c["relation"]]
        assert any(label.startswith(f"{c['agent_id']} {word}") for label in labels)
    hit = sum(len(c["samples_hit"]) for c in conflicts)
    assert len(panel._samples_hit.get_segments()) == hit
    assert len(panel._samples_miss.get_segments()) == 6 * len(conflicts) - hit
    # Signals: one marker per stop point, coloured by the WOMD state at this step.
    signals = panel._signals
    expected = [to_rgb(style.SIGNAL_COLOURS[int(s)]) for s in recording.scenario.signals.states[step, signals._columns]]
    np.testing.assert_allclose(signals.artist.get_facecolors()[:, :3], expected)
    title = panel._title.get_text()
    assert "predictor cv" in title and f"step {step}" in title and "m/s" in title


def test_gif_has_a_frame_per_step(recording, tmp_path):
    out = tmp_path / "run.gif"
    summary = render_to_file([recording], out)
    with Image.open(out) as gif:
        assert gif.size == (style.WIDTH_PX, 720)
        assert gif.n_frames == len(recording.step_numbers) == STEPS == summary.frames
        assert gif.info["duration"] == 100  # 10 Hz: real time
    assert summary.steps == tuple(recording.step_numbers)


def test_mp4_has_a_frame_per_step(recording, tmp_path):
    pytest.importorskip("imageio_ffmpeg")
    import imageio.v2 as imageio

    out = tmp_path / "run.mp4"
    render_to_file([recording], out)
    reader = imageio.get_reader(out, format="FFMPEG")
    try:
        assert reader.count_frames() == STEPS
        assert reader.get_data(0).shape == (720, style.WIDTH_PX, 3)
    finally:
        reader.close()


def test_saved_run_renders_like_the_live_one_and_is_deterministic(live_outputs, tmp_path):
    from p4p_sumo.simulation.runner import write_run_outputs

    recording, output = live_outputs
    write_run_outputs(output, tmp_path / "run")
    saved = RunRecording.from_run_dir(tmp_path / "run", None)
    step = recording.default_step()
    live_frame = FrameRenderer([recording], view_steps=[step]).frame(step)
    saved_frame = FrameRenderer([saved], view_steps=[step]).frame(step)
    np.testing.assert_array_equal(live_frame, saved_frame)
    a, b = tmp_path / "a.png", tmp_path / "b.png"
    assert main(["render", "--from-run", str(tmp_path / "run"), "--out", str(a)]) == 0
    assert main(["render", "--from-run", str(tmp_path / "run"), "--out", str(b)]) == 0
    assert a.read_bytes() == b.read_bytes()


def test_video_frames_use_the_cached_background_correctly(recording):
    """A frame drawn after others (background restored) equals the same frame drawn first."""
    steps = recording.step_numbers
    renderer = FrameRenderer([recording])
    later = [renderer.frame(s) for s in steps][-1]
    fresh = FrameRenderer([recording]).frame(steps[-1])
    np.testing.assert_array_equal(later, fresh)


def test_follow_ego_keeps_the_ego_in_the_middle(recording):
    renderer = FrameRenderer([recording], follow_ego=True)
    for step in recording.step_numbers[::3]:
        renderer.frame(step)
        (x0, x1), (y0, y1) = renderer.panels[0].ax.get_xlim(), renderer.panels[0].ax.get_ylim()
        x, y = recording.states[recording.ego_index, step, [StateColumn.X, StateColumn.Y]]
        assert x1 - x0 == pytest.approx(90.0)
        assert (x0 + x1) / 2 == pytest.approx(x) and (y0 + y1) / 2 == pytest.approx(y)


def test_side_by_side_panels_share_the_view(recording, tmp_path):
    (log_run,) = record_runs(None, SCENARIO, ["log"], RunOptions(max_steps=STEPS))
    renderer = FrameRenderer([recording, log_run], view_steps=[recording.default_step()])
    frame = renderer.frame(recording.default_step())
    assert frame.shape[1] == style.WIDTH_PX
    left, right = renderer.panels
    assert left.ax.get_xlim() == right.ax.get_xlim()
    assert "predictor cv" in left._title.get_text() and "predictor log" in right._title.get_text()


def test_bad_input_is_a_one_line_error(recording, tmp_path, capsys):
    run_dir = tmp_path / "saved"
    run_dir.mkdir()
    cases = [
        (["render", "--out", str(tmp_path / "x.jpg")], "unknown picture format"),
        (["render", "--out", str(tmp_path / "x.gif"), "--step", "20"], "only a .png"),
        (["render", "--out", str(tmp_path / "nodir" / "x.png")], "does not exist"),
        (["render", "--from-run", str(tmp_path / "missing"), "--out", str(tmp_path / "x.png")], "no such directory"),
        (["render", "--from-run", str(run_dir), "--out", str(tmp_path / "x.png")], "no result.json"),
        (["render", "--from-run", str(run_dir), "--compare", "cv,log", "--out", str(tmp_path / "x.png")], "give one"),
    ]
    for argv, message in cases:
        assert main(argv) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and err[0].startswith("p4p-sumo: error:") and message in err[0], err
    with pytest.raises(Exception, match="--step 999"):
        render_to_file([recording], tmp_path / "x.png", step=999)


def test_saved_run_of_other_data_is_refused(live_outputs, tmp_path, capsys):
    from p4p_sumo.simulation.runner import write_run_outputs

    _, output = live_outputs
    write_run_outputs(output, tmp_path / "run")
    result = json.loads((tmp_path / "run" / "result.json").read_text())
    result["scenario_id"] = "f3cda31ca3a51e32"  # another bundled scenario: other tracks
    (tmp_path / "run" / "result.json").write_text(json.dumps(result))
    assert main(["render", "--from-run", str(tmp_path / "run"), "--out", str(tmp_path / "x.png")]) == 2
    assert "do not match scenario" in capsys.readouterr().err


def test_the_upper_level_of_an_overpass_is_drawn_over_the_road_below(monkeypatch):
    """On the generated overpass (seed 0: lanes 184 and 196 cross 5.4 m over 178 and 190) the
    bridge lanes are drawn last, on a deck, with their own centre-line style: inside the deck no
    pixel shows the lower road's lane centre lines. A flat map has no deck."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection

    import shapely

    from p4p_sumo.render import map_layer
    from p4p_sumo.render.map_layer import UPPER_DECK_GID, UPPER_LANES_GID, draw_static_map
    from p4p_sumo.synth.generate import _map_only_scenario
    from p4p_sumo.synth.maps import generate_map

    def flat_drawing(scenario):  # the map drawn as before levels
        with monkeypatch.context() as patch:
            patch.setattr(map_layer.RoadLevels, "for_scenario", classmethod(lambda cls, s: None))
            fig, ax = plt.subplots(figsize=(6.4, 6.4), dpi=100)
            draw_static_map(ax, scenario)
        return fig, ax

    def drawn(kind: str):
        scenario = _map_only_scenario(f"{kind}00000000", generate_map(kind, np.random.default_rng(0)), None)
        fig, ax = plt.subplots(figsize=(6.4, 6.4), dpi=100)
        draw_static_map(ax, scenario)
        return scenario, fig, ax, {c.get_gid(): c for c in ax.collections}

    _, fig, ax, by_gid = drawn("signal4")
    assert UPPER_DECK_GID not in by_gid and UPPER_LANES_GID not in by_gid
    plt.close(fig)

    scenario, fig, ax, by_gid = drawn("overpass")
    deck, upper = by_gid[UPPER_DECK_GID], by_gid[UPPER_LANES_GID]
    below = [c for c in ax.collections if c.get_gid() is None]
    assert deck.get_zorder() > max(c.get_zorder() for c in below) and upper.get_zorder() > deck.get_zorder()
    lanes = scenario.road_map.lanes
    assert sorted(len(p) for p in upper.get_segments()) == sorted(len(lanes[i].polyline) for i in (184, 196))
    lower_lines = [c for c in below if isinstance(c, LineCollection) and c.get_linewidth()[0] == style.LANE_CENTRE_WIDTH]
    assert len(lower_lines) == 1 and len(lower_lines[0].get_segments()) == len(lanes) - 2  # not drawn twice
    assert upper.get_linestyle() != lower_lines[0].get_linestyle()

    # Where the lower road's centre lines pass under the deck (away from its edges and from the
    # upper centre lines), the picture shows the deck.
    deck_shape = shapely.Polygon(deck.get_paths()[0].vertices)
    upper_lines = shapely.MultiLineString([lanes[i].polyline[:, :2] for i in (184, 196)])
    under = np.concatenate([shapely.get_coordinates(shapely.segmentize(shapely.LineString(lanes[i].polyline[:, :2]), 0.1))
                            for i in (178, 190)])
    keep = [deck_shape.buffer(-0.6).contains(shapely.Point(p)) and upper_lines.distance(shapely.Point(p)) > 0.8
            for p in under]
    under = under[np.array(keep)]
    assert len(under) >= 10
    deck_rgb = np.array(to_rgb(style.UPPER_DECK_FACE)) * 255
    assert (_pixels_at(fig, ax, under) - deck_rgb).__abs__().max() <= 10
    assert ((_pixels_at(*flat_drawing(scenario), under) - deck_rgb).__abs__().max(axis=1) > 10).all()
    plt.close("all")


def _pixels_at(fig, ax, xy: np.ndarray) -> np.ndarray:
    """RGB (0-255) of the picture at map points ``xy``, zoomed on the overpass's crossing."""
    ax.set_xlim(-3800, -3690)
    ax.set_ylim(-4720, -4610)
    ax.set_aspect("equal")
    ax.set_axis_off()
    fig.canvas.draw()
    frame = np.asarray(fig.canvas.buffer_rgba())[..., :3].astype(float)
    px = ax.transData.transform(xy)
    return frame[(frame.shape[0] - px[:, 1]).astype(int), px[:, 0].astype(int)]
