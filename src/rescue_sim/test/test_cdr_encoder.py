"""The bag's CDR encoder gives the bytes rosbags' own serializer gives, for every topic."""
import numpy as np
import pytest

rosbags = pytest.importorskip('rosbags')

from rescue_sim.bag import typestore  # noqa: E402
from rescue_sim.cdr import Encoder  # noqa: E402
from rescue_sim.model import load_scenario, Simulation, with_overrides  # noqa: E402
from rescue_sim.model.faults import InstructorEvent  # noqa: E402
from rescue_sim.resources import default_scenario_path  # noqa: E402
from rescue_sim.topics import (accel_message, assessment_message, contact_message,  # noqa: E402
                               instructor_event_message, sea_state_message, state_messages,
                               to_rosbags, TOPICS)


def _same(ts, msgtype, data):
    ref = ts.serialize_cdr(to_rosbags(ts, msgtype, data), msgtype)
    assert Encoder(ts, msgtype).encode(data) == ref, msgtype
    return ref


def test_every_recorded_message_encodes_like_rosbags():
    ts = typestore()
    sc = with_overrides(load_scenario(default_scenario_path()), {
        'sea': {'spectrum': 'calm'}, 'ship': {'motion': 'fixed'}, 'winch': {'mode': 'hold'},
        'initial': {'distance_boat_widths': 0.5, 'height_above_water': 2.0,
                    'swing_angle': 0.3}})
    sim = Simulation(sc)
    seen = set()
    events = []
    for _ in range(150):                         # through an impact with the side
        out = sim.advance()
        for topic, data in state_messages(out).items():
            _same(ts, TOPICS[topic].msgtype, data)
            seen.add(topic)
        events += sim.take_events()
    assert events
    for ev in events:
        _same(ts, TOPICS['/contact'].msgtype, contact_message(ev))
    _same(ts, TOPICS['/boat/accel'].msgtype, accel_message(1.25, np.ones(3), -np.ones(3)))
    sea = with_overrides(sc, {'sea': {'spectrum': 'jonswap', 'sea_state': 5}})
    sim = Simulation(sea)
    h, tp = sea.sea_height_period()
    _same(ts, TOPICS['/sea_state'].msgtype, sea_state_message(
        0.0, sea.sea, h, tp, sim.sea.waves.components, sea.seed))
    # A status with odd string lengths (alignment after a string) and a fault message.
    out.phase, out.message = 'fault', 'diverged: x'
    _same(ts, TOPICS['/sim/status'].msgtype, state_messages(out)['/sim/status'])
    # A winch with faults (a sequence of strings) and the instructor's log.
    out.active_faults = ['brake_slip', 'wire_snag', 'x']
    _same(ts, TOPICS['/winch/state'].msgtype, state_messages(out)['/winch/state'])
    _same(ts, TOPICS['/instructor/events'].msgtype, instructor_event_message(
        InstructorEvent(3.02, 'consequence', 'premature_release',
                        'hook opened on load at 3.02 s, keel 4.1 m above water')))
    # The assessment: a sequence of messages with strings, a criterion not measured yet.
    from rescue_sim.assessment import Assessor, Sample
    a = Assessor.for_scenario(sc)
    a.add(Sample.from_output(out))
    _same(ts, TOPICS['/assessment'].msgtype, assessment_message(1.0, a.result(), final=True))
    # The scene for Foxglove: markers (fields left out take their defaults) and static frames.
    from rescue_sim.topics import markers_message, tf_static_message
    _same(ts, TOPICS['/markers'].msgtype, markers_message(out, sc))
    _same(ts, TOPICS['/tf_static'].msgtype, tf_static_message(sc))
    assert seen == set(TOPICS) - {'/contact', '/sea_state', '/instructor/events', '/assessment',
                                  '/tf_static', '/markers'}
