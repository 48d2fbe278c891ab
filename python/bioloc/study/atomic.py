"""Crash-safe files: whole files by write + fsync + rename, journals by whole lines.

A study may be killed at any moment (Ctrl-C, `kill`, a lost node). Every file it writes
therefore appears whole or not at all, and the journal of finished runs only ever grows
by complete lines, so a resumed study can trust every line it reads back.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Iterable


def write_atomically(path: Path, data: bytes | str) -> None:
    """Replace `path` by `data` so that readers see the old file or the new one, never a
    part: bioloc's output module (a temporary file beside it, every write checked, fsync,
    rename), which also refuses a device, a FIFO or a directory (bioloc.InputError)."""
    import bioloc

    payload = data.encode() if isinstance(data, str) else data
    bioloc.write_file(Path(path), payload)


class Journal:
    """An append-only JSON-lines file: each append is one whole line, flushed and fsynced
    before append() returns, in one write() call so a kill cannot interleave two rows."""

    def __init__(self, path: Path):
        self.path = Path(path)
        self._file = None

    def __enter__(self) -> "Journal":
        self._repair()
        self._file = open(self.path, "ab")
        return self

    def __exit__(self, *exc) -> None:
        if self._file is not None:
            self._file.close()
            self._file = None

    def _repair(self) -> None:
        # A kill during a write can leave a partial last line; appending after it would
        # glue the next row onto it, so cut it off first (it is ignored on reading anyway).
        if not self.path.exists():
            return
        data = self.path.read_bytes()
        if data and not data.endswith(b"\n"):
            write_atomically(self.path, data[: data.rfind(b"\n") + 1])

    def append(self, row: dict) -> None:
        """Append `row` as one JSON line and make it durable."""
        line = (json.dumps(row, sort_keys=False, allow_nan=True) + "\n").encode()
        self._file.write(line)
        self._file.flush()
        os.fsync(self._file.fileno())


def read_journal(path: Path) -> list[dict]:
    """The rows of a JSON-lines file, in file order. A trailing line without its newline
    (a write cut short by a kill) is ignored; any other bad line is an error naming the
    file and line."""
    path = Path(path)
    if not path.exists():
        return []
    rows = []
    data = path.read_bytes()
    complete = data[: data.rfind(b"\n") + 1] if b"\n" in data else b""
    for number, line in enumerate(complete.splitlines(), 1):
        if not line.strip():
            continue
        try:
            row = json.loads(line)
        except ValueError as e:
            raise ValueError(f"{path}:{number}: not a JSON row ({e.args[0]})") from None
        if not isinstance(row, dict) or "run_id" not in row:
            raise ValueError(f"{path}:{number}: a row must be an object with a run_id")
        rows.append(row)
    return rows


def write_lines_atomically(path: Path, lines: Iterable[str]) -> None:
    """write_atomically of the lines joined, each ending in a newline."""
    write_atomically(path, "".join(line + "\n" for line in lines))
