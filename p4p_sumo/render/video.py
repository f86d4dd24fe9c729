"""Writing frames to files: PNG (one frame), GIF and MP4 (a run), chosen by the file's suffix.

Why a palette of our own for GIF: a GIF frame holds 256 colours. Letting the encoder pick a
palette per frame costs ~90 ms a frame and makes colours flicker between frames; one palette
built from a few frames (the first, middle and last, plus a swatch of every style colour so a
colour that appears only later, say a collision's red, is still exact) and mapped without
dithering is ~5 ms a frame, flicker-free and deterministic.

MP4 goes through the ffmpeg binary that ``imageio-ffmpeg`` ships (H.264, yuv420p, so browsers
and slide software play it).
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

import numpy as np
from matplotlib.colors import to_rgb
from PIL import Image

from p4p_sumo.errors import InputError
from p4p_sumo.render import style

FORMATS = (".png", ".gif", ".mp4")


class OutputError(InputError):
    """An output path the renderer cannot write (suffix, missing encoder)."""


def output_format(path: Path) -> str:
    suffix = Path(path).suffix.lower()
    if suffix not in FORMATS:
        raise OutputError(f"--out {path}: unknown picture format {suffix or '(none)'!r} (use .png, .gif or .mp4)")
    return suffix


def write_png(path: Path, frame: np.ndarray) -> None:
    Image.fromarray(frame).save(path, format="PNG", optimize=False)


def gif_palette(frames: list[np.ndarray]) -> Image.Image:
    """A 256-colour palette image for ``frames`` (a few representative ones) and the style."""
    swatch_colours = sorted({_hex(v) for v in vars(style).values() if isinstance(v, str) and v.startswith("#")}
                            | {_hex(v) for d in (style.TYPE_COLOURS, style.SIGNAL_COLOURS) for v in d.values()})
    width = frames[0].shape[1]
    swatch = np.zeros((8 * len(swatch_colours), width, 3), dtype=np.uint8)
    for k, colour in enumerate(swatch_colours):
        swatch[8 * k: 8 * (k + 1)] = np.round(np.array(to_rgb(colour)) * 255).astype(np.uint8)
    source = Image.fromarray(np.vstack([*frames, swatch]))
    return source.quantize(colors=256, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)


def _hex(colour: str) -> str:
    return colour.lower()


def write_gif(path: Path, frames: Iterable[np.ndarray], palette: Image.Image, fps: float) -> int:
    """Write the frames as a looping GIF at ``fps``; returns the number of frames."""
    quantized = [Image.fromarray(f).quantize(palette=palette, dither=Image.Dither.NONE) for f in frames]
    if not quantized:
        raise ValueError("no frames to write")
    quantized[0].save(path, format="GIF", save_all=True, append_images=quantized[1:],
                      duration=int(round(1000 / fps)), loop=0, optimize=False, disposal=1)
    return len(quantized)


def write_mp4(path: Path, frames: Iterable[np.ndarray], fps: float) -> int:
    """Write the frames as H.264 MP4 at ``fps``; returns the number of frames."""
    try:
        import imageio.v2 as imageio
        import imageio_ffmpeg  # noqa: F401  (imageio finds its ffmpeg binary through it)
    except ImportError:
        raise OutputError(f"--out {path}: MP4 needs imageio and imageio-ffmpeg (pip install imageio imageio-ffmpeg)") from None
    count = 0
    writer = imageio.get_writer(path, format="FFMPEG", mode="I", fps=fps, codec="libx264", pixelformat="yuv420p",
                                quality=7, macro_block_size=2, ffmpeg_log_level="error",
                                output_params=["-threads", "1", "-fflags", "+bitexact", "-flags:v", "+bitexact"])
    try:
        for frame in frames:
            writer.append_data(frame)
            count += 1
    finally:
        writer.close()
    if not count:
        raise ValueError("no frames to write")
    return count
