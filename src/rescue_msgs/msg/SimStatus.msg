# Status of the physics simulation. header.stamp is simulation time.
std_msgs/Header header
float64 sim_time                 # [s] simulated time since start
float64 real_time_factor         # [-] simulated seconds per wall second over the last interval
string phase                     # launch: "hanging", "lowering", "slipping" (the drum pays out while the winch holds), "waterborne", "released"; recovery: "waterborne_hooked", "lifting", "hoisting", "stowed"; or "fault"
uint64 steps                     # integrator steps since start
uint32 contacts                  # contacts with the ship's side so far
float64 max_contact_force        # [N] largest contact force so far
float64 height_above_water       # [m] boat keel above the local wave surface (< 0 when wet)
float64 buoyancy                 # [N] vertical buoyancy on the boat
float64 min_clearance            # [m] smallest gap between boat and ship's hull so far
float64 clearance                # [m] gap between boat and ship's hull now (-1: no contact spheres)
string message                   # fault reason or other human-readable note
