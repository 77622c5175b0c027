"""Atomic output files: write to a temporary file, then rename."""

import contextlib
import os
import tempfile
from pathlib import Path

from drake_susp.core.errors import UsageError

__all__ = ["atomic_output", "write_text_atomic", "staged_outputs", "check_suffix",
           "IMAGE_SUFFIXES"]

#: File endings matplotlib writes for our figures.
IMAGE_SUFFIXES = (".png", ".svg", ".pdf", ".jpg")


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

    Yields a dict final path (as given, or normalised) -> temporary path
    (same directory and suffix, so writers that infer the format from the
    suffix work).  Write each output to its temporary path; the
    temporaries replace the final paths only if the block completes, so a
    failure leaves every existing file untouched, and no new file or
    directory behind.  Existing files keep their mode; a write-protected
    file or a path named twice is refused up front.  ``None`` paths are
    skipped.  (The final renames are atomic one by one, not as a group.)"""
    temps, keys, made = {}, {}, []
    ok = False
    try:
        for given in paths:
            if given is None:
                continue
            p = Path(given)
            if p.resolve() in {t.resolve() for t in temps}:
                raise OSError(f"cannot write {p}: the same file is named twice")
            if p.is_dir():
                raise OSError(f"cannot write {p}: is a directory")
            if p.exists() and not os.access(p, os.W_OK):
                raise OSError(f"cannot write {p}: the file is write-protected")
            try:
                made.extend(_make_parents(p.parent))
                fd, tmp = tempfile.mkstemp(prefix=f".{p.name}.", suffix=p.suffix or ".tmp",
                                           dir=str(p.parent))
            except OSError as exc:
                raise OSError(f"cannot write {p}: {exc.strerror}") from None
            os.close(fd)
            temps[p] = Path(tmp)
            keys[str(given)] = keys[str(p)] = Path(tmp)
        yield keys
        umask = os.umask(0)
        os.umask(umask)
        for final, tmp in temps.items():
            # keep an existing file's mode; a new one gets the usual mode
            mode = final.stat().st_mode & 0o7777 if final.exists() else 0o666 & ~umask
            os.chmod(tmp, mode)
            os.replace(tmp, final)
        ok = True
    finally:
        for tmp in temps.values():
            if tmp.exists():
                tmp.unlink()
        if not ok:
            for d in reversed(made):          # directories this call created
                try:
                    d.rmdir()
                except OSError:
                    pass


def _make_parents(directory):
    """Create ``directory`` and missing parents; return those created,
    outermost first."""
    missing = []
    d = Path(directory)
    while not d.exists():
        missing.append(d)
        d = d.parent
    created = list(reversed(missing))      # outermost first
    for m in created:
        m.mkdir()
    return created


def check_suffix(path, allowed, option):
    """Refuse an output ``path`` (given with command-line ``option``) whose
    ending is not in ``allowed``; ``None`` passes."""
    if path is not None and not str(path).lower().endswith(allowed):
        raise UsageError(f"{option} {path}: expected a file ending in {', '.join(allowed)}")
