# A launch with 5 knots of headway in calm water and the painter rigged: the painter draws the
# boat alongside after the release and it rubs along the ship's side (the second contact
# case bench/run times).
sea: {spectrum: calm}
ship: {speed: 2.572}
painter: {enabled: true}
duration: 60.0
