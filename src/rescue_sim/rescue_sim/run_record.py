"""
What a headless run keeps of each output: its assessment, its extremes, with a bag its messages.

runner.run_headless hands a :class:`RunRecord` each output together with what the step gave
besides (contact events, instructor events, fine acceleration samples taken in contact); the
record feeds the assessment.Assessor, keeps the summary's extremes and writes the bag's
messages through a bag.BagWriter (none: a run without a bag). Where the bag is written by a
worker on a second core (bag_worker.BagProcess), the same RunRecord runs in the worker, fed
the same calls in the same order: the run's own process only hands over each output's row,
and the bag and the verdict are the same either way (one code path).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .assessment import Assessor, Sample
from .topics import (accel_message, assessment_message, contact_message,
                     instructor_event_message, MARKER_RATE)

#: The angular acceleration of a fine sample (not sampled).
_NO_ALPHA = np.zeros(3)


@dataclass
class RecordResult:
    """What a finished record hands back to the run's summary."""

    assessment: dict                       # assessment.Assessor.result()
    max_tension: float = 0.0               # [N] wire tension over the outputs
    max_boat_accel: float = 0.0            # [m/s^2] boat CG, outputs and contact sub-steps
    max_contact_force: float = 0.0         # [N] peak normal force of the contact events
    messages: dict = field(default_factory=dict)   # topic -> messages written (with a bag)


class RunRecord:
    """The assessment, the extremes and the bag of one headless run (module doc)."""

    def __init__(self, scenario, writer=None):
        self.scenario = scenario
        self.writer = writer               # a bag.BagWriter, or None: no bag
        self.assessor = Assessor.for_scenario(scenario)
        self.max_tension = self.max_accel = self.max_force = 0.0
        self._next_marker = 0.0            # [s] the next output that carries /markers
        self._next_assessment = 1.0        # [s] the next running /assessment (1 Hz)

    def start(self, out, sea_state: dict | None, tf_static: dict | None) -> None:
        """Take the run's first output, with the bag's sea state and static frames."""
        if self.writer:
            self.writer.write('/sea_state', 0, sea_state)
            self.writer.write('/tf_static', 0, tf_static)
        self._output(out, True)

    def step(self, out, contacts=(), instructor=(), accel=()) -> None:
        """
        Take one output and what its interval gave besides (in this order, as assessed live).

        contacts: model.contact.ContactEvent; instructor: faults.InstructorEvent; accel:
        simulation.AccelSample (a sample at the output's own time is the output's: not twice).
        """
        self._output(out, True)
        w, a = self.writer, self.assessor
        if contacts:
            a.add_contacts(contacts)
            for ev in contacts:
                self.max_force = max(self.max_force, ev.peak_force)
                if w:
                    w.write('/contact', int(round(ev.time * 1e9)), contact_message(ev))
        for ev in instructor:
            a.add_event(ev.time, ev.kind, ev.fault)
            if w:
                w.write('/instructor/events', int(round(ev.time * 1e9)),
                        instructor_event_message(ev))
        for smp in accel:
            norm = float(np.linalg.norm(smp.accel))
            self.max_accel = max(self.max_accel, norm)
            if abs(smp.time - out.time) > 1e-9:
                a.add_accel(norm)
                if w:
                    w.write('/boat/accel', int(round(smp.time * 1e9)),
                            accel_message(smp.time, smp.accel, _NO_ALPHA))
        if w and out.time >= self._next_assessment - 1e-9:
            self._next_assessment += 1.0
            w.write('/assessment', int(round(out.time * 1e9)),
                    assessment_message(out.time, a.result()))

    def fault(self, out) -> None:
        """Take the last good state of a run whose simulation faulted (phase ``fault``)."""
        self._output(out, False)

    def finish(self, time: float) -> RecordResult:
        """End the record at ``time`` [s]: the final /assessment, the bag closed."""
        result = self.assessor.result()
        w = self.writer
        if w:
            w.write('/assessment', int(round(time * 1e9)) + 1,
                    assessment_message(time, result, final=True))
            w.close()
        return RecordResult(result, self.max_tension, self.max_accel, self.max_force,
                            dict(w.counts) if w else {})

    def _output(self, out, scene: bool) -> None:
        sample = Sample.from_output(out)
        self.assessor.add(sample)
        if sample.phase != 'fault':
            self.max_tension = max(self.max_tension, sample.tension)
            self.max_accel = max(self.max_accel, sample.accel)
        if self.writer:
            marker = scene and out.time >= self._next_marker - 1e-9
            if marker:
                self._next_marker += 1.0 / MARKER_RATE
            self.writer.write_output(out, self.scenario if marker else None)


__all__ = ['RunRecord', 'RecordResult']
