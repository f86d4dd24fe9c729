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
``tests/test_torch_inference.py`` checks the scope, and both networks' predictions bit for bit
with and without flushing on scenes whose activations do hold subnormals; 16 runs (step logs,
trajectories, FCD, results) were byte-identical before and after.

The shipped weights themselves hold no subnormal value (``tests/test_weights_files.py``);
this scope is for the activations, which weights cannot control.

The flush mode is a per-thread CPU flag that numpy obeys as well, so it is set only for the
forward pass and put back as it was; with more than one torch thread only the calling thread
flushes (the default inference thread count is 1).
"""

from __future__ import annotations

from contextlib import contextmanager
from typing import Iterator

import numpy as np

#: The smallest float32 subnormal, made from its bits (a conversion would itself be flushed when
#: this module is imported inside a flushing scope): it survives a multiplication by one unless
#: subnormals are flushed.
_SUBNORMAL_PROBE = np.array([1], dtype=np.uint32).view(np.float32)[0]
_ONE = np.float32(1.0)


def subnormals_flushed() -> bool:
    """Whether this thread's CPU now flushes subnormal floats to zero (probed with numpy, which
    obeys the same flag, as torch has no getter for the mode it sets; a fraction of a
    microsecond, where a torch tensor probe took 7 us and the scope is entered several times a
    step)."""
    return bool(_SUBNORMAL_PROBE * _ONE == 0.0)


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
