# Default launch (make run): sea state 4 beam seas (JONSWAP, Hs 1.88 m, Tp 8.8 s from the
# WMO/Bales table), boat hanging 2.0 boat widths off the ship's side, autopilot lowering at
# the LSA Code speed and releasing when waterborne. Every key not given keeps the default
# of rescue_sim.model.scenario (the paper's Tables 1 and 2). Units SI, angles in radians.
duration: 30.0
seed: 1
output_rate: 50.0
sea:
  spectrum: jonswap
  sea_state: 4
  direction: -1.5707963267948966   # waves travel toward -y: beam seas from port, the boat side
ship:
  motion: waves
initial:
  distance_boat_widths: 2.0
  height_above_water: 5.0
winch:
  mode: autopilot
  release: when_waterborne
