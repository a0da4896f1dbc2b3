# Recovery drill: sea state 4 beam seas as the default launch, the boat afloat under the
# davit head 2.0 boat widths off the side, hooked on with 1 m of slack. The winch keeps the
# fall at constant tension (0.2 x the working load) while the boat rides the waves, waits
# 10 s, lifts off as the boat heaves upward and hoists to the stowed position (1 m of wire
# out). Units SI, angles in radians. `rescue-sim run` it, or start the nodes with it and
# send a RecoverBoat goal (README, "Recovery").
duration: 40.0
seed: 1
output_rate: 50.0
sea:
  spectrum: jonswap
  sea_state: 4
  direction: -1.5707963267948966
ship:
  motion: waves
initial:
  mode: waterborne
  distance_boat_widths: 2.0
  slack: 1.0
winch:
  mode: recover
  tensioning: constant_tension
  start_delay: 10.0
  lift_on_crest: true
  stow_payout: 1.0
