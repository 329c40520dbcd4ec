# First test case (seed section 4): heading step +45 deg until t = 40 s, -45 deg until
# 100 s, then 0; depth held at 30 m; surge speed stabilised.
# Choices the paper leaves open (made once, used everywhere): run length 160 s (60 s after
# the last step); the reference slews at the Table II yaw rate (3 deg/s); sensor noise of an
# AHRS and pressure sensor (below).
name: test case 1
duration: 160                 # s
initial:
  z: 30                       # m, level at the trim speed, heading 0
heading:
  - {start: 0, kind: step, value_deg: 45}
  - {start: 40, kind: step, value_deg: -45}
  - {start: 100, kind: step, value_deg: 0}
depth:
  - {start: 0, kind: step, value: 30}
# limits absent: Table II (pitch 20 deg at 2 deg/s, yaw 60 deg at 3 deg/s), depth 0.3 m/s
plant:
  noise:
    seed: 11
    depth: 0.02               # m
    attitude_deg: 0.05        # deg
    rate_deg_s: 0.05          # deg/s
    velocity: 0.005           # m/s
