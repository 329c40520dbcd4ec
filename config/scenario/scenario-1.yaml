# Robustness scenario 1 (seed 3.2): mass and moments of inertia +15 % (the simulated vehicle
# only; the controllers keep the nominal design model) and the disturbances of Eq. 27.
# Heading +45 deg until 100 s, -45 deg until 170 s, +25 deg until 270 s, -25 deg until
# 350 s, then 0. Choices the paper leaves open: the depth ramp goes from 30 m to 50 m at
# 0.1 m/s from t = 50 s; run length 450 s; the sensor noise of the test cases.
name: scenario 1
duration: 450                 # s
initial:
  z: 30                       # m
heading:
  - {start: 0, kind: step, value_deg: 45}
  - {start: 100, kind: step, value_deg: -45}
  - {start: 170, kind: step, value_deg: 25}
  - {start: 270, kind: step, value_deg: -25}
  - {start: 350, kind: step, value_deg: 0}
depth:
  - {start: 0, kind: step, value: 30}
  - {start: 50, kind: ramp, value: 50, rate: 0.1}
plant:
  uncertainty:
    mass_scale: 1.15
    inertia_scale: 1.15
  disturbance_file: ../disturbance/eq27.yaml
  noise:
    seed: 21
    depth: 0.02
    attitude_deg: 0.05
    rate_deg_s: 0.05
    velocity: 0.005
