"""One scope for every closed-loop forward pass of a torch network: thread count, no autograd,
and subnormal floats flushed to zero.

Why flush: the trained networks' activations hold a few subnormal float32 values (|x| <
1.18e-38): LayerNorm and ReLU outputs a hair above zero, and the products they feed. On x86 every
arithmetic operation that meets one takes a microcode assist of about a hundred cycles, so a
GEMM with a handful of them among a million inputs runs several times slower. On the busy
generated scene (97 agents a step) this was a third of TNT's prediction time: 92 -> 60 CPU
ms/step with flushing (README Benchmarks). Flushing changes no result of this project's runs:
a subnormal term is below half a unit in the last place of any sum it joins whose other terms
are not subnormal too, and every LayerNorm adds its epsilon (1e-5) before dividing.
``tests/test_torch_inference.py`` checks both the scope and that runs stay byte-identical.

The shipped weights themselves hold no subnormal value (``tests/test_weights_files.py``);
this scope is for the activations, which weights cannot control.

The flush mode is a per-thread CPU flag that numpy obeys as well, so it is set only for the
forward pass and put back as it was; with more than one torch thread only the calling thread
flushes (the default inference thread count is 1).
"""

from __future__ import annotations

from contextlib import contextmanager
from typing import Iterator

#: A float32 subnormal: it survives a multiplication by one unless subnormals are flushed.
_SUBNORMAL_PROBE = 1e-39


def subnormals_flushed() -> bool:
    """Whether this thread's CPU now flushes subnormal floats to zero (probed, as torch has no
    getter for the mode it sets)."""
    import torch

    return bool(torch.tensor([_SUBNORMAL_PROBE], dtype=torch.float32).mul(1.0).item() == 0.0)


@contextmanager
def torch_inference(num_threads: int | None) -> Iterator[None]:
    """``torch.inference_mode`` with ``num_threads`` intra-op threads (None leaves torch's
    setting) and subnormals flushed to zero; every setting is restored on exit."""
    import torch

    threads = torch.get_num_threads()
    flushed = subnormals_flushed()
    if num_threads is not None:
        torch.set_num_threads(num_threads)
    torch.set_flush_denormal(True)  # False where the CPU cannot flush: then nothing changes
    try:
        with torch.inference_mode():
            yield
    finally:
        torch.set_flush_denormal(flushed)
        torch.set_num_threads(threads)
