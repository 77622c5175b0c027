"""Atomic output files: write to a temporary file, then rename."""

import contextlib
import errno
import os
import stat
from pathlib import Path

from drake_susp.core.errors import UsageError
from drake_susp.core.interrupts import deferred_signals

__all__ = ["atomic_output", "write_text_atomic", "staged_outputs", "check_suffix",
           "IMAGE_SUFFIXES", "OUTPUT_SUFFIXES"]

#: File endings matplotlib writes for our figures.
IMAGE_SUFFIXES = (".png", ".svg", ".pdf", ".jpg")
#: Output format -> the file endings an output of that format must have.
OUTPUT_SUFFIXES = {"csv": (".csv",), "image": IMAGE_SUFFIXES, "html": (".html", ".htm"),
                   "json": (".json",), "markdown": (".md", ".markdown", ".txt"),
                   "parquet": (".parquet",), "sdf": (".sdf",), "yaml": (".yaml", ".yml")}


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
    failure, or SIGINT/SIGTERM/SIGHUP under
    :func:`drake_susp.core.interrupts.run_interruptible`, leaves every
    existing file untouched, and no new file or directory behind.

    Refused up front: a path named twice, a directory, a write-protected
    file, a special file (FIFO, device node, socket) and a path whose
    missing directory is followed by ``..``.  A symlinked output is written
    through: its target is replaced and the link kept.  Existing files keep
    their mode.  ``None`` paths are skipped.  The final renames run with
    signals deferred, so a signal cannot cut the group in half."""
    temps, keys, made = {}, {}, []
    ok = False
    try:
        for given in paths:
            if given is None:
                continue
            literal, p = _output_target(Path(given))
            if p in temps:
                raise OSError(f"cannot write {given}: the same file is named twice")
            try:
                _make_parents(literal.parent, made)
                tmp = _create_temp(p, temps, Path(given).suffix)
            except OSError as exc:
                raise OSError(f"cannot write {given}: {exc.strerror or exc}") from None
            keys[str(given)] = keys[str(Path(given))] = tmp
        yield keys
        umask = os.umask(0)
        os.umask(umask)
        with deferred_signals():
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


_SPECIAL = ((stat.S_ISFIFO, "a FIFO"), (stat.S_ISCHR, "a character device"),
            (stat.S_ISBLK, "a block device"), (stat.S_ISSOCK, "a socket"))


def _output_target(p):
    """(absolute ``p`` as written, the real path of the regular file that
    writing ``p`` replaces: a symlink's target); refuse what cannot be
    written as a regular file."""
    if p.is_symlink():
        try:
            target = Path(os.path.realpath(p, strict=True))
        except FileNotFoundError:             # dangling: create the target
            target = Path(os.path.realpath(p))
            if not target.parent.is_dir():
                raise OSError(f"cannot write {p}: it is a symlink to {target}, whose "
                              "directory does not exist") from None
        except OSError:
            raise OSError(f"cannot write {p}: symlink loop") from None
    else:
        target = Path.cwd() / p               # keeps '..' for the missing-parent check
    real = Path(os.path.realpath(target))
    try:
        st = os.stat(target)
    except FileNotFoundError:
        return target, real
    except OSError as exc:
        raise OSError(f"cannot write {p}: {exc.strerror}") from None
    if stat.S_ISDIR(st.st_mode):
        raise OSError(f"cannot write {p}: is a directory")
    for test, kind in _SPECIAL:
        if test(st.st_mode):
            raise OSError(f"cannot write {p}: it is {kind}; outputs must be regular files")
    if not os.access(target, os.W_OK):
        raise OSError(f"cannot write {p}: the file is write-protected")
    return target, real


def _create_temp(p, temps, suffix):
    """Create an empty hidden temporary ``.NAME.XXXXXXXX.SUFFIX`` beside
    ``p`` and register it in ``temps`` *before* it exists, so that an
    exception at any point leaves nothing behind.  ``suffix`` is the given
    name's (writers infer the format from it; a symlink's target may differ)."""
    for _ in range(100):
        tmp = p.parent / f".{p.name}.{os.urandom(4).hex()}{suffix or '.tmp'}"
        temps[p] = tmp
        try:
            os.close(os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600))
            return tmp
        except FileExistsError:
            continue
        except BaseException:
            del temps[p]
            raise
    del temps[p]
    raise FileExistsError(errno.EEXIST, "no free temporary name")


def _make_parents(directory, made):
    """Create ``directory`` and its missing parents, appending each to
    ``made`` as soon as it exists (outermost first).  A missing directory
    followed by '..' in the path is reported as missing, not created."""
    parts = Path(directory).parts
    for i in range(1, len(parts) + 1):
        d = Path(*parts[:i])
        if parts[i - 1] == ".." or d.is_dir():
            continue
        if ".." in parts[i:] or d.exists():
            raise FileNotFoundError(errno.ENOENT, f"directory {d} does not exist"
                                    if not d.exists() else f"{d} is not a directory")
        d.mkdir()
        made.append(d)


def check_suffix(path, fmt, option):
    """Refuse an output ``path`` (given with command-line ``option``) whose
    ending does not fit format ``fmt`` (a key of :data:`OUTPUT_SUFFIXES`,
    or a tuple of endings); ``None`` passes."""
    allowed = OUTPUT_SUFFIXES[fmt] if isinstance(fmt, str) else tuple(fmt)
    if path is None:
        return
    if not str(path).strip():
        raise UsageError(f"{option} '': empty path; expected a file ending in "
                         f"{', '.join(allowed)}")
    if not str(path).lower().endswith(allowed):
        raise UsageError(f"{option} {path}: expected a file ending in {', '.join(allowed)}"
                         + (f" for {fmt} output" if isinstance(fmt, str) else ""))
