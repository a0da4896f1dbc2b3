# Copyright 2026 rescue_sim developers
#
# Licensed under the Apache License, Version 2.0 (the "License");
# you may not use this file except in compliance with the License.
# You may obtain a copy of the License at
#
#     http://www.apache.org/licenses/LICENSE-2.0
#
# Unless required by applicable law or agreed to in writing, software
# distributed under the License is distributed on an "AS IS" BASIS,
# WITHOUT WARRANTIES OR CONDITIONS OF ANY KIND, either express or implied.
# See the License for the specific language governing permissions and
# limitations under the License.

"""Ctrl-C and SIGTERM as one clean stop, remembered (headless runs, bringup, launch)."""
from __future__ import annotations

import signal


class Interrupts:
    """
    Ctrl-C and SIGTERM raise KeyboardInterrupt, and are remembered.

    So SIGTERM takes the same clean stop as Ctrl-C (a headless run closes its bag; bringup
    and launch stop their children). Raised inside a callback from compiled code (numba
    compiling a kernel on a cold cache: its llvmlite callback prints "Exception ignored" and
    goes on) the KeyboardInterrupt is lost; runner.run_headless asks :meth:`asked` at every
    output and raises it then. A SIGINT the process inherited as ignored (a shell's
    background job) stays ignored.
    """

    def __init__(self):
        self.requested = False
        if signal.getsignal(signal.SIGINT) is not signal.SIG_IGN:
            signal.signal(signal.SIGINT, self._handler)
        signal.signal(signal.SIGTERM, self._handler)

    def _handler(self, signum, frame) -> None:
        self.requested = True
        raise KeyboardInterrupt

    def asked(self) -> bool:
        """Return True once an interrupt came (whether or not its exception got through)."""
        return self.requested


__all__ = ['Interrupts']
