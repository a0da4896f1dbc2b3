"""
rescue_sim.model: the ROS-free physics core of the rescue-boat launching simulator.

One module per physical part: :mod:`.waves` (the sea), :mod:`.ship_motion` (RAOs),
:mod:`.boat` (hull, buoyancy, drag), :mod:`.boom` (lumped-mass flexible boom),
:mod:`.sling`, :mod:`.winch`, :mod:`.contact` (Hertz and permanent indentation),
:mod:`.kane_assembly` (Kane's equations), :mod:`.integrators`, :mod:`.simulation` (stepping
API), :mod:`.scenario` (YAML schema). No ROS import anywhere in this package.
"""
from ._checks import ScenarioError, SimulationFault
from .scenario import load_scenario, Scenario, scenario_from_dict, scenario_to_dict, with_overrides
from .sea import Sea
from .simulation import Output, Simulation
from .waves import WaveComponents, WaveField

__all__ = ['Scenario', 'ScenarioError', 'SimulationFault', 'load_scenario', 'scenario_from_dict',
           'scenario_to_dict', 'with_overrides', 'Sea', 'Simulation', 'Output', 'WaveComponents',
           'WaveField']
