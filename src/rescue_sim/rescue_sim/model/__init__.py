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
rescue_sim.model: the ROS-free physics core of the rescue-boat launching simulator.

One module per physical part: :mod:`.waves` (the sea), :mod:`.ship_motion` (RAOs),
:mod:`.boat` (hull, buoyancy, drag), :mod:`.boom` (lumped-mass flexible boom),
:mod:`.sling`, :mod:`.winch`, :mod:`.contact` (Hertz and permanent indentation),
:mod:`.kane_assembly` (Kane's equations), :mod:`.integrators`, :mod:`.simulation` (stepping
API), :mod:`.scenario` (YAML schema), :mod:`.output` (an output instant's record). No ROS
import anywhere in this package.

The names below are imported when first asked for, so a module that needs only a plain
one (topics takes output's layout) does not load numba and the compiled laws.
"""
from importlib import import_module

#: Name -> the module of this package that defines it.
_EXPORTS = {
    'ScenarioError': '_checks', 'SimulationFault': '_checks',
    'load_scenario': 'scenario', 'Scenario': 'scenario', 'scenario_from_dict': 'scenario',
    'scenario_to_dict': 'scenario', 'with_overrides': 'scenario',
    'Sea': 'sea', 'Simulation': 'simulation', 'Output': 'output',
    'WaveComponents': 'waves', 'WaveField': 'waves',
}


def __getattr__(name: str):
    """Import an exported name's module on first use (PEP 562)."""
    try:
        module = _EXPORTS[name]
    except KeyError:
        raise AttributeError(f'module {__name__!r} has no attribute {name!r}') from None
    value = getattr(import_module(f'.{module}', __name__), name)
    globals()[name] = value
    return value


__all__ = list(_EXPORTS)
