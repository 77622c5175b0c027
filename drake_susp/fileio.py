"""Atomic output files: write to a temporary file, then rename."""

import contextlib
import os
import tempfile
from pathlib import Path

__all__ = ["atomic_output", "write_text_atomic"]


@contextlib.contextmanager
def atomic_output(path, mode="w"):
    """Yield a temporary path next to ``path``; rename it onto ``path`` only
    if the block completes.  On any exception no file is left behind.

    The yielded object is a ``Path``; open it yourself (matplotlib and
    numpy writers want a file name)."""
    path = Path(path)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=path.suffix or ".tmp",
                                   dir=str(path.parent))
    except OSError as exc:
        raise OSError(f"cannot write {path}: {exc.strerror}") from None
    os.close(fd)
    tmp = Path(tmp)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)          # mkstemp makes 0600; use the usual mode
    try:
        yield tmp
        try:
            os.replace(tmp, path)
        except OSError as exc:
            raise OSError(f"cannot write {path}: {exc.strerror}") from None
    finally:
        if tmp.exists():
            tmp.unlink()


def write_text_atomic(path, text):
    """Write ``text`` to ``path`` atomically."""
    with atomic_output(path) as tmp:
        tmp.write_text(text)
