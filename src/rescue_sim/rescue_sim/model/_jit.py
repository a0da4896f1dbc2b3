"""
numba's ``njit`` for the compiled physics, with one cache folder per version of its sources.

Every file of :mod:`rescue_sim.model` that compiles a function imports ``njit`` from here and is
listed in COMPILED_SOURCES (a test checks the list).
"""
from __future__ import annotations

import hashlib
import os
from pathlib import Path

#: The files whose compiled functions call one another (their caches must move together).
COMPILED_SOURCES = ('_checks.py', 'boat.py', 'boom.py', 'contact.py', 'elementary.py',
                    'forces.py', 'implicit_chain.py', 'multirate_kernel.py', 'output_kernel.py',
                    'painter.py', 'params.py', 'rotations.py', 'ship_motion.py', 'sling.py',
                    'waves.py', 'winch.py')
#: Files without compiled code whose constants compiled code takes (frozen when compiled).
CONSTANT_SOURCES = ('constants.py', 'output.py')


def cache_dir() -> Path:
    """
    Return numba's cache folder for this version of the compiled sources.

    numba recompiles a cached function when its own file changes, not when a jitted function
    it calls from another file does (multirate_step carries compiled copies of chain_steps and
    hydro_kernel), so a stale cache would run old code. One folder per hash of all the
    compiled sources makes every change start from a clean cache.
    """
    here = Path(__file__).resolve().parent
    digest = hashlib.sha1()
    for name in COMPILED_SOURCES + CONSTANT_SOURCES:
        digest.update((here / name).read_bytes())
    return here / '__pycache__' / f'numba-{digest.hexdigest()[:16]}'


import numba  # noqa: E402 - required (package.xml, requirements.txt): no silent fallback
from numba import njit  # noqa: E402

if not os.environ.get('NUMBA_CACHE_DIR'):     # an explicit choice of the user wins
    numba.config.CACHE_DIR = str(cache_dir())
HAVE_NUMBA = True

__all__ = ['njit', 'cache_dir', 'COMPILED_SOURCES', 'CONSTANT_SOURCES', 'HAVE_NUMBA']
