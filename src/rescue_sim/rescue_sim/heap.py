"""The collector and the start-up's objects: frozen once, so steps do not stall on them."""
from __future__ import annotations

import gc

_frozen = False


def freeze_start_up() -> None:
    """
    Keep the garbage collector from walking the objects made so far again (gc.freeze).

    Imports, numba's dispatchers and the nodes make about 120,000 objects that live to the
    end of the process; a full collection walks them all and stalls a step by about 45 ms.
    Once a process: a later call (a study's next run) would freeze the last run's garbage.
    """
    global _frozen
    if not _frozen:
        gc.freeze()
        _frozen = True


__all__ = ['freeze_start_up']
