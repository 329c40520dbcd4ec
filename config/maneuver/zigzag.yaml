# Zig-zag test (seed 2.4, Fig. 2, dashed red line): elevator at zero, rudder toggled
# between +20 and -20 deg each time the heading deviation reaches 20 deg.
kind: zigzag
duration: 200            # s
start: 0                 # s, the rudder program starts at once
rudder_deg: 20           # deg, first deflection (positive: turn to port)
elevator_deg: 0          # deg
switch_heading_deg: 20   # deg, heading deviation that toggles the rudder
initial:
  z: 30                  # m
