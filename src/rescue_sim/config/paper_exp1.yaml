# The paper's experiment 1: regular beam waves H 3 m, wavelength 245 m (T = 12.53 s).
duration: 30.0
seed: 1
sea:
  spectrum: regular
  sea_state: null
  height: 3.0
  wavelength: 245.0
  direction: -1.5707963267948966
initial:
  distance_boat_widths: 2.0
  height_above_water: 5.0
winch:
  mode: autopilot
