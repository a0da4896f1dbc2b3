# The contact-heavy case: a boat hanging 0.13 m off the ship's side in calm water, swung gently
# into it (0.1 rad outboard at the start), touches the side again and again at 0.1-0.25 m/s,
# as a boat held alongside does. The winch holds; the ship lies still. bench/run times it
# headless and live (issue "Contact, second edition").
sea: {spectrum: calm}
ship: {motion: fixed}
initial: {distance_boat_widths: 0.06, swing_angle: 0.1}
winch: {mode: hold}
duration: 60.0
