# The sea: parameters and the exact component list any node can rebuild the elevation from.
# Frame: header.frame_id "world" (x bow, y port, z up); direction is where waves travel to.
std_msgs/Header header
string spectrum                  # "calm", "regular", "jonswap" or "pierson_moskowitz"
float64 height                   # [m] wave height H (regular) or significant height Hs (irregular)
float64 period                   # [s] period T (regular) or peak period Tp (irregular)
float64 wavelength               # [m] wavelength of the regular wave (or of Tp for irregular seas)
float64 direction                # [rad] direction the waves travel, world frame
float64 depth                    # [m] water depth, 0 = deep water
float64 gamma                    # [-] JONSWAP peak enhancement (ignored otherwise)
uint32 seed                      # random-phase seed of irregular seas
uint8 sea_state_code             # WMO sea state code 0-9, 255 = not given
float64 ramp_time                # [s] time over which a new sea is blended in
WaveComponent[] components
