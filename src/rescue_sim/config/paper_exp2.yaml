# The paper's experiment 2: regular beam waves H 2 m, wavelength 60 m (T = 6.20 s).
duration: 30.0
seed: 1
sea:
  spectrum: regular
  sea_state: null
  height: 2.0
  wavelength: 60.0
  direction: -1.5707963267948966
initial:
  distance_boat_widths: 2.0
  height_above_water: 5.0
winch:
  mode: autopilot
