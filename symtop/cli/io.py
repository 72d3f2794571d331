"""What every sub-command shares: the usage error (exit 2) and atomic writing.

A file is written to a ``tempfile.mkstemp`` file in its target directory and renamed
into place, so a reader never sees half of it and a planted name is never followed.
"""

from __future__ import annotations

import os
import tempfile

__all__ = ["UsageError", "write_atomic", "write_bytes_atomic"]


class UsageError(Exception):
    """Bad input from the command line: reported as ``symtop: error: …``, exit 2."""


def write_bytes_atomic(path: str, data: bytes) -> None:
    """Write ``data`` to ``path`` through a fresh temporary in the same directory."""
    d = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(d):
        raise UsageError(f"directory does not exist: {d}")
    fd, tmp = tempfile.mkstemp(dir=d, prefix=".symtop-")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def write_atomic(path: str, text: str) -> None:
    """Write ``text`` (UTF-8) to ``path`` atomically."""
    write_bytes_atomic(path, text.encode("utf-8"))
