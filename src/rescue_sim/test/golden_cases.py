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
Golden outputs: four runs whose outputs are saved once and held fixed (test_golden_outputs).

Cases: the default launch on the multirate path (10 s), the pure-numpy Verlet path (2 s), one
impact against the ship's side (a swing from 0.5 boat widths, calm sea, fixed ship), and a sea
blended in mid-run. ``python golden_cases.py OUT.npz`` regenerates them (only on purpose, with
the reason in the commit).
"""
import math
import sys

import numpy as np

from rescue_sim.messages.resources import default_scenario_path
from rescue_sim.model import load_scenario, Sea, Simulation, with_overrides

#: Output fields compared, each an array per output instant.
FIELDS = ('boat_position', 'boat_quaternion', 'boat_velocity', 'boom_nodes', 'tension',
          'payout', 'clearance')


def _base():
    return load_scenario(default_scenario_path())


def case_multirate():
    """Run the default launch on the compiled multirate path for 10 s."""
    return Simulation(_base()).run(10.0)


def case_verlet():
    """Run the default launch on the pure-numpy Verlet path for 2 s."""
    return Simulation(with_overrides(_base(), {'integrator': 'verlet'})).run(2.0)


def case_impact():
    """Swing into the ship's side from 0.5 boat widths: calm, fixed ship, winch holding."""
    sc = with_overrides(_base(), {
        'sea': {'spectrum': 'calm'}, 'ship': {'motion': 'fixed'}, 'winch': {'mode': 'hold'},
        'initial': {'distance_boat_widths': 0.5, 'height_above_water': 2.0,
                    'swing_angle': 0.3}})
    return Simulation(sc).run(3.0)


def case_blend():
    """Blend a regular 3 m, 14.5 s beam sea into the default one over 2 s from t = 1 s."""
    sc = with_overrides(_base(), {'winch': {'mode': 'hold'}})
    sim = Simulation(sc)
    outs = sim.run(1.0)
    new = Sea.from_scenario(with_overrides(sc, {'sea': {
        'spectrum': 'regular', 'height': 3.0, 'period': 14.5, 'sea_state': None,
        'direction': -math.pi / 2}}))
    sim.set_sea(new, ramp_time=2.0)
    return outs + sim.run(3.0)


CASES = {'multirate': case_multirate, 'verlet': case_verlet, 'impact': case_impact,
         'blend': case_blend}


def arrays(outs) -> dict:
    """Stack the compared fields of a list of Outputs."""
    return {f: np.array([np.asarray(getattr(o, f), dtype=float) for o in outs]) for f in FIELDS}


def main(path: str) -> None:
    data = {}
    for name, fun in CASES.items():
        for f, a in arrays(fun()).items():
            data[f'{name}/{f}'] = a
    np.savez_compressed(path, **data)


if __name__ == '__main__':
    main(sys.argv[1])
