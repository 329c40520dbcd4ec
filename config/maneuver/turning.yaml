# Turning test (seed 2.4, Fig. 2, thin blue line): straight until t = 75 s, then rudder
# at its maximum deflection (+20 deg) and elevator at zero.
kind: turning
duration: 400            # s
start: 75                # s
rudder_deg: 20           # deg
elevator_deg: 0          # deg
initial:
  z: 30                  # m
