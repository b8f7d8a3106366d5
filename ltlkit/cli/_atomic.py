"""Nothing lost: every file the command line writes is written whole or not at all.

:func:`replacing` yields a temporary path in the target's folder (same suffix, so
writers that pick a format from it still do); when the block completes the file
is renamed onto the target, and when it fails the temporary file is removed and
the target is left as it was.  A target that is not a regular file (``/dev/full``,
a FIFO) cannot be renamed onto: the finished file is copied into it with every
write checked, so a full device is an error, never a success message.
:func:`replacing_dir` does the same for a folder of files (``--frames DIR``).
See ``docs/cli.md``.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import stat
import tempfile
from collections.abc import Iterator
from pathlib import Path

from ltlkit.errors import LtlkitError

__all__ = ["replacing", "replacing_dir", "write_file"]


def _error(what: str, target: Path, exc: OSError) -> LtlkitError:
    reason = exc.strerror or str(exc)
    return LtlkitError(f"cannot write {what}: {reason}", file=str(target))


def _special(path: Path) -> bool:
    """An existing target that is neither a regular file nor a folder."""
    try:
        mode = path.stat().st_mode
    except OSError:
        return False
    return not (stat.S_ISREG(mode) or stat.S_ISDIR(mode))


def _new_file_mode(target: Path) -> int:
    try:
        return stat.S_IMODE(target.stat().st_mode)
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


def _copy_into(source: Path, target: Path) -> None:
    """Copy ``source`` into the special file ``target``, every write checked."""
    with source.open("rb") as src, target.open("wb", buffering=0) as dst:
        while chunk := src.read(1 << 16):
            view = memoryview(chunk)
            while view:
                written = dst.write(view)
                if not written:
                    raise OSError(28, "no space left on device")
                view = view[written:]


@contextlib.contextmanager
def replacing(
    target: str | Path,
    what: str = "the output",
    *,
    default_suffix: str = "",
    make_folder: bool = True,
) -> Iterator[Path]:
    """A temporary path to write; renamed onto ``target`` when the block completes.

    The temporary file ends with the target's suffix (``default_suffix`` when the
    target has none: writers such as matplotlib append one to a bare name).  The
    target's folder is created unless ``make_folder`` is false.

    Raises :class:`LtlkitError` (naming ``target``) when the folder cannot be
    created or the file cannot be written or renamed; the target is untouched then.
    """
    path = Path(target)
    special = _special(path)
    if path.is_dir():
        raise LtlkitError(f"cannot write {what}: it is a folder", file=str(path))
    try:
        if not special and make_folder:
            path.parent.mkdir(parents=True, exist_ok=True)
        fd, name = tempfile.mkstemp(
            prefix=f".{path.name.replace('.', '-')}-part-",
            suffix=path.suffix or default_suffix,
            dir=None if special else path.parent,
        )
        os.close(fd)
    except OSError as exc:
        raise _error(what, path, exc) from None
    temp = Path(name)
    try:
        yield temp
        if special:
            _copy_into(temp, path)
        else:
            os.chmod(temp, _new_file_mode(path))
            os.replace(temp, path)
    except OSError as exc:
        raise _error(what, path, exc) from None
    except LtlkitError as exc:
        if exc.file == str(temp):  # the writer's message names the file the user gave
            exc.file = str(path)
        raise
    finally:
        with contextlib.suppress(OSError):
            temp.unlink()


def write_file(target: str | Path, data: str | bytes, what: str = "the output") -> Path:
    """Write ``data`` (text as UTF-8) to ``target`` whole or not at all."""
    try:
        payload = data.encode("utf-8") if isinstance(data, str) else data
    except UnicodeEncodeError as exc:
        raise LtlkitError(
            f"cannot write {what}: it holds text that is not Unicode ({exc.reason})",
            file=str(target),
        ) from None
    with replacing(target, what) as temp:
        with temp.open("wb") as fh:
            fh.write(payload)
            fh.flush()
            os.fsync(fh.fileno())
    return Path(target)


@contextlib.contextmanager
def replacing_dir(target: str | Path, what: str = "the frames") -> Iterator[Path]:
    """A temporary folder beside ``target``; its files are moved into ``target`` (created
    if needed) only when the block completes, so a failed run leaves no partial set."""
    path = Path(target)
    try:
        path.mkdir(parents=True, exist_ok=True)
        temp = Path(tempfile.mkdtemp(prefix=f".{path.name}-part-", dir=path.parent))
    except OSError as exc:
        raise _error(what, path, exc) from None
    try:
        yield temp
        for item in sorted(temp.iterdir()):
            os.replace(item, path / item.name)
    except OSError as exc:
        raise _error(what, path, exc) from None
    finally:
        shutil.rmtree(temp, ignore_errors=True)
