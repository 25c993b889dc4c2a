"""Messages between the executor and its worker: length-prefixed pickles over a pair of pipes."""

from __future__ import annotations

import io
import os
import pickle
import select
import struct
import time
from collections.abc import Callable

import numpy as np

_HEADER = struct.Struct(">Q")

# The file name scripts are compiled under; traceback frames with it are the user's script.
SCRIPT_FILENAME = "<script>"


class ChannelClosed(EOFError):
    """The other end closed its pipe (the worker died, or the parent went away)."""


class ChannelTimeout(TimeoutError):
    """No complete message arrived before the deadline."""


def send(fd: int, message: object) -> None:
    payload = pickle.dumps(message, protocol=pickle.HIGHEST_PROTOCOL)
    data = memoryview(_HEADER.pack(len(payload)) + payload)
    while data:
        written = os.write(fd, data)
        data = data[written:]


def recv(fd: int, deadline: float | None = None, tick: Callable[[], None] | None = None,
         tick_interval: float = 0.05) -> object:
    """Read one message; ``tick`` is called every ``tick_interval`` s while waiting (it may raise to abort)."""
    header = _read_exact(fd, _HEADER.size, deadline, tick, tick_interval)
    (size,) = _HEADER.unpack(header)
    return _RestrictedUnpickler(io.BytesIO(_read_exact(fd, size, deadline, tick, tick_interval))).load()


def _plain_dtype(*args: object) -> np.dtype:
    dtype = np.dtype(*args)
    if dtype.hasobject:
        raise pickle.UnpicklingError("object arrays are not accepted over the executor pipe")
    return dtype


# Messages are plain containers and numeric arrays: a worker that ran hostile code must not be able to
# make the parent run anything while it unpickles a reply.
_ALLOWED_GLOBALS = {
    ("numpy", "dtype"): _plain_dtype,
    ("numpy", "ndarray"): np.ndarray,
    ("numpy.core.numeric", "_frombuffer"): None,
    ("numpy._core.numeric", "_frombuffer"): None,
    ("numpy.core.multiarray", "_reconstruct"): None,
    ("numpy._core.multiarray", "_reconstruct"): None,
}


class _RestrictedUnpickler(pickle.Unpickler):
    def find_class(self, module: str, name: str) -> object:
        if (module, name) not in _ALLOWED_GLOBALS:
            raise pickle.UnpicklingError(f"executor pipe: refusing to load global {module}.{name}")
        return _ALLOWED_GLOBALS[(module, name)] or super().find_class(module, name)


def _read_exact(fd: int, size: int, deadline: float | None, tick: Callable[[], None] | None,
                tick_interval: float) -> bytes:
    chunks: list[bytes] = []
    remaining = size
    while remaining:
        if deadline is not None or tick is not None:
            _wait_readable(fd, deadline, tick, tick_interval)
        chunk = os.read(fd, min(remaining, 1 << 20))
        if not chunk:
            raise ChannelClosed("pipe closed")
        chunks.append(chunk)
        remaining -= len(chunk)
    return b"".join(chunks)


def _wait_readable(fd: int, deadline: float | None, tick: Callable[[], None] | None, tick_interval: float) -> None:
    while True:
        wait = tick_interval if tick is not None else None
        if deadline is not None:
            left = deadline - time.monotonic()
            if left <= 0:
                raise ChannelTimeout("no reply before the deadline")
            wait = left if wait is None else min(wait, left)
        ready, _, _ = select.select([fd], [], [], wait)
        if ready:
            return
        if tick is not None:
            tick()
