"""Physical constants of the core (SI)."""
G = 9.81            # gravitational acceleration [m/s^2]
RHO_WATER = 1025.0  # sea water density [kg/m^3]
RHO_AIR = 1.225     # air density [kg/m^3]
