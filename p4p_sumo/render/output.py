"""One call from recordings to a file: a PNG of one step, or a GIF/MP4 of every step.

Kept apart from the command so tests, benchmarks and notebooks render without argparse.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path

from p4p_sumo.errors import InputError
from p4p_sumo.render.frames import FrameRenderer
from p4p_sumo.render.recording import RunRecording
from p4p_sumo.render.video import gif_palette, output_format, write_gif, write_mp4, write_png
from p4p_sumo.scenario import STEP_S

#: Frames per second of a video: the simulation's own 10 Hz, so a video plays in real time.
DEFAULT_FPS = 1.0 / STEP_S


@dataclass(frozen=True)
class RenderSummary:
    path: Path
    frames: int
    width_px: int
    height_px: int
    steps: tuple[int, ...]
    seconds: float  # wall time of drawing and encoding
    bytes: int


def render_to_file(recordings: list[RunRecording], out: Path, *, step: int | None = None,
                   follow_ego: bool = False, fps: float = DEFAULT_FPS,
                   on_frame: Callable[[int, int], None] | None = None) -> RenderSummary:
    """Draw ``recordings`` (one panel each, same scenario) into ``out`` (.png, .gif or .mp4).

    PNG: the picture at ``step`` (default: the first run's ``default_step``). GIF/MP4: every
    step any run reached; ``step`` must then be None. ``on_frame(done, total)`` is called after
    each video frame is encoded (the command's progress; a PNG is one frame).
    """
    out = Path(out)
    fmt = output_format(out)
    _check_same_scenario(recordings)
    if fps <= 0:
        raise InputError(f"--fps {fps}: must be positive")
    if not out.parent.is_dir():
        raise InputError(f"--out {out}: directory {out.parent} does not exist")
    tic = time.perf_counter()
    if fmt == ".png":
        if step is None:
            step = recordings[0].default_step()
        _check_step(recordings, step)
        renderer = FrameRenderer(recordings, view_steps=[step], follow_ego=follow_ego)
        write_png(out, renderer.frame(step))
        steps = [step]
    else:
        if step is not None:
            raise InputError(f"--step {step}: only a .png shows one step (a {fmt} shows every step)")
        renderer = FrameRenderer(recordings, follow_ego=follow_ego)
        steps = renderer.steps
        if fmt == ".gif":
            picks = sorted({steps[0], steps[len(steps) // 2], steps[-1]})
            palette = gif_palette([renderer.frame(s) for s in picks])
            write_gif(out, _reporting(renderer.frames(steps), len(steps), on_frame), palette, fps)
        else:
            write_mp4(out, _reporting(renderer.frames(steps), len(steps), on_frame), fps)
    width, height = renderer.size_px
    return RenderSummary(out, len(steps), width, height, tuple(steps), time.perf_counter() - tic, out.stat().st_size)


def _reporting(frames: Iterable, total: int, on_frame: Callable[[int, int], None] | None) -> Iterator:
    """``frames``, calling ``on_frame(done, total)`` as each one is taken by the encoder."""
    for done, frame in enumerate(frames, start=1):
        yield frame
        if on_frame is not None:
            on_frame(done, total)


def _check_same_scenario(recordings: list[RunRecording]) -> None:
    ids = {r.scenario.scenario_id for r in recordings}
    if len(ids) > 1:
        raise InputError(f"side-by-side runs must share a scenario, got {', '.join(sorted(ids))}")


def _check_step(recordings: list[RunRecording], step: int) -> None:
    first = min(r.step_numbers[0] for r in recordings)
    last = max(r.step_numbers[-1] for r in recordings)
    if not first <= step <= last:
        raise InputError(f"--step {step}: the run covers steps {first}..{last}")
