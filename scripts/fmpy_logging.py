"""FMPy callbacks that hand an FMU's log messages to a Python function, safely.

FMPy formats the variadic FMI logger call in a C proxy (`fmpy.logging.addLoggerProxy`) that
keeps ONE process-wide pointer to the Python callback it forwards to. Registering a second set
of callbacks through it re-points that global: from then on every FMU that uses FMPy's default
callbacks logs into the newest callback, and once that callback is garbage-collected, into
freed memory (a segmentation fault inside whichever `fmi2DoStep` logs next). So these
callbacks never touch the proxy: the Python function is the logger itself. It receives the
message unformatted, which for a message without conversions (ours escape every '%' as '%%')
means only the '%%' to undo; another FMU's `%` arguments show as their format text.
"""

from __future__ import annotations

from typing import Callable

from fmpy import calloc, free
from fmpy.fmi2 import (
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)

#: (status, category, message), the message as the FMU meant it to be printed.
OnMessage = Callable[[int, str, str], None]


def callbacks(on_message: OnMessage) -> fmi2CallbackFunctions:
    """Callbacks for `FMU2Slave.instantiate(callbacks=...)` that call `on_message` for each
    message. Keep the returned object alive as long as the instance: it owns the ctypes thunks."""

    def logger(_env, _instance, status, category, message):
        text = (message or b"").decode("utf-8", errors="replace").replace("%%", "%")
        on_message(int(status), (category or b"").decode("utf-8", errors="replace"), text)

    cb = fmi2CallbackFunctions()
    # A ctypes Structure keeps a reference to each thunk assigned to it, so `cb` owns them.
    cb.logger = fmi2CallbackLoggerTYPE(logger)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    return cb
