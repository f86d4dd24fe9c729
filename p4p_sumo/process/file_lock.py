"""An exclusive lock between processes, held on a lock file (``fcntl.flock``).

Why: the first ``run`` of a WOMD scenario converts its network into the shared cache, and two
processes doing that at the same moment (two ``run``s in two terminals, ``compare`` workers,
a ``convert`` beside a ``run``) would write the same files at once and leave a mix. The lock
is advisory and released by the kernel when its holder dies, so a killed run never leaves a
stale lock behind; the lock file itself stays (empty) and is reused.
"""

from __future__ import annotations

import fcntl
import hashlib
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path


@contextmanager
def exclusive_file_lock(lock_path: Path) -> Iterator[None]:
    """Hold an exclusive lock on ``lock_path`` (created with its folder) for the ``with`` body;
    waits while another process holds it."""
    lock_path.parent.mkdir(parents=True, exist_ok=True)
    with open(lock_path, "w") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fh, fcntl.LOCK_UN)


def folder_lock_path(lock_dir: Path, folder: Path) -> Path:
    """The lock file in ``lock_dir`` that stands for ``folder`` (any folder, in the checkout or
    not: the name is a digest of its resolved path, so no lock file is written inside it)."""
    digest = hashlib.sha1(str(Path(folder).resolve()).encode()).hexdigest()[:16]
    return lock_dir / f"folder-{digest}.lock"
