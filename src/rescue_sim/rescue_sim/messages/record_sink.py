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

"""A run record's messages into a bag: record.run_record.Sink over a bag.BagWriter."""
from __future__ import annotations

from .topics import accel_message, assessment_message, contact_message, instructor_event_message


def _ns(t: float) -> int:
    return int(round(t * 1e9))


class BagSink:
    """
    Write what a RunRecord puts out into ``writer`` (bag.BagWriter), stamped in simulated time.

    The final assessment is written one nanosecond after the last output, so a reader sorting
    by time finds it last.
    """

    def __init__(self, writer):
        self.writer = writer

    @property
    def counts(self) -> dict:
        """Messages written, by topic."""
        return self.writer.counts

    def output(self, out, scene) -> None:
        """Write the output's state messages (and its scene markers with ``scene``)."""
        self.writer.write_output(out, scene)

    def contact(self, event) -> None:
        """Write /contact."""
        self.writer.write('/contact', _ns(event.time), contact_message(event))

    def instructor_event(self, event) -> None:
        """Write /instructor/events."""
        self.writer.write('/instructor/events', _ns(event.time), instructor_event_message(event))

    def accel(self, time: float, accel, alpha) -> None:
        """Write a fine /boat/accel sample."""
        self.writer.write('/boat/accel', _ns(time), accel_message(time, accel, alpha))

    def assessment(self, time: float, result: dict, final: bool) -> None:
        """Write /assessment."""
        self.writer.write('/assessment', _ns(time) + (1 if final else 0),
                          assessment_message(time, result, final=final))

    def close(self) -> None:
        """Close the bag."""
        self.writer.close()


__all__ = ['BagSink']
