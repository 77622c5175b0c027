"""Atomic output files: write to a temporary file, then rename."""

import contextlib
import os
import tempfile
from pathlib import Path

__all__ = ["atomic_output", "write_text_atomic", "staged_outputs"]


@contextlib.contextmanager
def atomic_output(path):
    """Yield a temporary path next to ``path``; rename it onto ``path`` only
    if the block completes.  On any exception no file is left behind and an
    existing ``path`` is untouched.

    The yielded object is a ``Path`` with the same suffix; open it yourself
    (matplotlib and numpy writers want a file name)."""
    with staged_outputs(path) as tmp:
        yield tmp[str(Path(path))]


def write_text_atomic(path, text):
    """Write ``text`` to ``path`` atomically."""
    with atomic_output(path) as tmp:
        tmp.write_text(text)


@contextlib.contextmanager
def staged_outputs(*paths):
    """All-or-nothing output of several files.

    Yields a dict final path -> temporary path (same directory and suffix,
    so writers that infer the format from the suffix work).  Write each
    output to its temporary path; the temporaries replace the final paths
    only if the block completes, so a failure leaves every existing file
    untouched and no new file behind.  ``None`` paths are skipped."""
    temps = {}
    try:
        for p in paths:
            if p is None:
                continue
            p = Path(p)
            if p.is_dir():
                raise OSError(f"cannot write {p}: is a directory")
            try:
                p.parent.mkdir(parents=True, exist_ok=True)
                fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", suffix=p.suffix or ".tmp",
                                           dir=str(p.parent))
            except OSError as exc:
                raise OSError(f"cannot write {p}: {exc.strerror}") from None
            os.close(fd)
            temps[p] = Path(tmp)
        yield {str(k): v for k, v in temps.items()}
        umask = os.umask(0)
        os.umask(umask)
        for final, tmp in temps.items():
            os.chmod(tmp, 0o666 & ~umask)
            os.replace(tmp, final)
    finally:
        for tmp in temps.values():
            if tmp.exists():
                tmp.unlink()
