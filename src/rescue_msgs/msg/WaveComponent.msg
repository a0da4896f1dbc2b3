# One linear (Airy) wave component: eta = amplitude * cos(k (x cos(direction) + y sin(direction)) - omega t + phase).
# Frame: "world" (x bow, y port, z up).
float64 amplitude                # [m]
float64 omega                    # [rad/s] angular frequency
float64 wavenumber               # [1/m] from the dispersion relation omega^2 = g k tanh(k h)
float64 phase                    # [rad]
float64 direction                # [rad] direction the component travels, from world +x toward +y
