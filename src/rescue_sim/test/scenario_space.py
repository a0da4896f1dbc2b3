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

"""
Scenarios drawn across the documented ranges (hypothesis strategies), and one launch run.

Used by the property test (test_property_scenarios.py) and, with more examples, by hand:
``python scenario_space.py N`` runs N drawn launches and prints every fault.
"""
import math
import sys

from hypothesis import strategies as st
import numpy as np

from rescue_sim.model import scenario_from_dict, ScenarioError, Simulation, SimulationFault

#: Boat weight of the default boat [N] (the tip load of W = P L^2 / EI).
BOAT_WEIGHT = 2120.0 * 9.80665
#: Largest boat speed [m/s] a launch may show without counting as diverged (a boat dropped
#: from 10 m reaches 14 m/s); boom nodes may whip faster when a heavily bent boom is unloaded.
SPEED_BOUND = 30.0
NODE_SPEED_BOUND = 100.0


@st.composite
def scenarios(draw, duration: float = 8.0) -> dict:
    """Draw a scenario (boom W, nodes, distance, swing, sea, side, davit, winch, boat, faults)."""
    flexible = draw(st.booleans())
    side = draw(st.sampled_from(['port', 'starboard']))
    data = {
        'duration': duration,
        'seed': draw(st.integers(1, 10_000)),
        'sea': {'sea_state': draw(st.integers(0, 7)),
                'spectrum': draw(st.sampled_from(['jonswap', 'pierson_moskowitz', 'regular'])),
                'direction': (-1 if side == 'port' else 1) * math.pi / 2
                + draw(st.floats(-0.3, 0.3))},
        'ship': {'motion': draw(st.sampled_from(['waves', 'fixed']))},
        'initial': {'distance_boat_widths': draw(st.floats(0.1, 5.0)),
                    'swing_angle': draw(st.floats(-0.5, 0.5)),
                    'height_above_water': draw(st.floats(1.0, 8.0))},
        'boom': {'model': 'flexible' if flexible else 'rigid', 'side': side,
                 'nodes': draw(st.integers(1, 60)),
                 'elevation': draw(st.floats(-0.2, 0.8))},
        'winch': {'mode': 'autopilot', 'start_delay': draw(st.floats(0.0, 2.0))},
    }
    if draw(st.booleans()):                  # a high davit (root up to 25 m above water)
        beam = 20.8
        y = (beam / 2 - 1.0) * (1 if side == 'port' else -1)
        data['boom']['root'] = [-20.0, y, draw(st.floats(7.0, 18.0))]
    if draw(st.booleans()):
        data['winch']['speed'] = draw(st.floats(0.05, 1.3))
    if draw(st.booleans()):                  # the winch as a machine, across its ranges
        data['winch'].update({
            'drum_inertia': 10 ** draw(st.floats(-3.0, 4.0)),
            'drum_radius': draw(st.floats(0.05, 2.0)),
            'brake_factor': draw(st.floats(0.0, 3.0)),
            'governor_engage': draw(st.floats(0.0, 0.99))})
    types = ['brake_slip', 'brake_failure', 'governor_failure', 'wire_snag', 'power_loss',
             'hook_fails_to_open', 'premature_release', 'interlock_failure', 'engine_failure']
    data['faults'] = [{'type': draw(st.sampled_from(types)), 'at': draw(st.floats(0.0, 6.0)),
                       'duration': draw(st.one_of(st.none(), st.floats(0.1, 3.0))),
                       'severity': draw(st.floats(0.0, 1.0))}
                      for _ in range(draw(st.integers(0, 2)))]
    data['boat'] = {'propulsion': {'autopilot': draw(st.booleans())}}
    if draw(st.booleans()):                  # another boat: the default scaled by k, and its
        k = draw(st.floats(0.5, 2.5))        # mass, shape and hull resolution varied
        m = 2120.0 * k ** 3 * draw(st.floats(0.5, 1.5))
        data['boat'].update({
            'length': 4.6 * k, 'beam': 2.2 * k * draw(st.floats(0.8, 1.25)),
            'height': 1.1 * k, 'mass': m,
            'inertia': [i * k ** 2 * m / 2120.0 for i in (2023.0, 4785.0, 4975.0)],
            'cross_section_areas': [a * k ** 2 for a in (2.3, 4.8, 9.3)],
            'hook_offset': 1.0 * k, 'cg_offset': draw(st.floats(-0.2, 0.4)) * k,
            'hull_columns': [draw(st.integers(1, 12)), draw(st.integers(1, 8))],
            'drag_coefficient_water': draw(st.floats(0.0, 3.0)),
            'lift_coefficient': draw(st.floats(0.0, 1.5))})
        data['boat']['propulsion']['position'] = [-2.2 * k, 0.0, -0.3 * k]
    if draw(st.booleans()):                  # launch conditions: list, trim, headway, painter
        data['ship'].update({'list': draw(st.floats(-0.5, 0.5)),
                             'trim': draw(st.floats(-0.3, 0.3)),
                             'speed': draw(st.floats(0.0, 8.0))})
        data['painter'] = {'enabled': draw(st.booleans())}
    if data['sea']['sea_state'] == 0:
        data['sea']['spectrum'] = 'calm'
    w = draw(st.floats(0.01, 10.0))
    data['__W'] = w
    return data


def build(data: dict):
    """Return the validated Scenario of a drawn mapping, with its boom stiffness set from W."""
    data = {k: (dict(v) if isinstance(v, dict) else v) for k, v in data.items()}
    w = data.pop('__W', None)
    sc = scenario_from_dict(data)
    if w is not None:
        ei = BOAT_WEIGHT * sc.boom_length() ** 2 / w
        data['boom']['second_moment'] = float(np.clip(ei / sc.boom.youngs_modulus, 1e-10, 10))
        sc = scenario_from_dict(data)
    return sc


def launch(data: dict) -> tuple[str, dict]:
    """
    Run one drawn launch; return ('refused', why), ('ok', figures) or ('fault', why).

    A scenario refused at validation or set-up (ScenarioError naming its key) is a valid
    outcome; a SimulationFault, a non-finite energy or a speed beyond SPEED_BOUND is not.
    """
    try:
        sc = build(data)
        sim = Simulation(sc)
    except ScenarioError as exc:
        return 'refused', {'why': str(exc)}
    top = nodes = 0.0
    try:
        while sim.time < sc.duration - 1e-9:
            out = sim.advance()
            top = max(top, float(np.linalg.norm(out.boat_velocity)))
            nodes = max(nodes, float(np.abs(sim.s.u[6:]).max(initial=0.0)))
            energy = sim.system.energy(sim.s.q, sim.s.u, sim.winch.payout,
                                       not sim.hook.released)
            if not math.isfinite(energy) or top > SPEED_BOUND or nodes > NODE_SPEED_BOUND:
                return 'fault', {'why': f'energy {energy:.3g} J, boat speed {top:.3g} m/s, '
                                        f'boom node speed {nodes:.3g} m/s at '
                                        f't = {sim.time:.3f} s', 'phase': out.phase}
    except SimulationFault as exc:
        return 'fault', {'why': str(exc)}
    except Exception as exc:                     # noqa: B902 - any other error is a defect
        import traceback
        return 'error', {'why': repr(exc), 'trace': traceback.format_exc()[-1500:]}
    return 'ok', {'speed': top, 'node_speed': nodes, 'phase': sim.phase,
                  'contacts': sim.tracker.count}


if __name__ == '__main__':
    import time
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 20
    counts = {}
    for i in range(n):
        data = scenarios().example()
        t0 = time.perf_counter()
        kind, info = launch(data)
        counts[kind] = counts.get(kind, 0) + 1
        print(f'{i:3d} {kind:8s} {time.perf_counter() - t0:6.1f} s  {info}', flush=True)
        if kind in ('fault', 'error'):
            print('    ', data, flush=True)
    print(counts)
