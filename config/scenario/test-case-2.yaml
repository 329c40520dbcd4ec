# Second test case (seed section 4): sinusoidal heading of 45 deg amplitude; depth changed
# by a ramp; surge speed stabilised.
# Choices the paper leaves open: sine period 120 s (its largest rate, 2.4 deg/s, stays
# within Table II's 3 deg/s), two periods (240 s); the depth ramp goes from 30 m to 40 m at
# 0.1 m/s starting at t = 20 s (desired pitch feed-forward -3.7 deg); same sensor noise.
name: test case 2
duration: 240                 # s
initial:
  z: 30                       # m
heading:
  - {start: 0, kind: sine, offset_deg: 0, amplitude_deg: 45, period: 120}
depth:
  - {start: 0, kind: step, value: 30}
  - {start: 20, kind: ramp, value: 40, rate: 0.1}
plant:
  noise:
    seed: 12
    depth: 0.02
    attitude_deg: 0.05
    rate_deg_s: 0.05
    velocity: 0.005
