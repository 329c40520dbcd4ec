# schema: maneuver
# expect: 6:14: maneuver.initial.theta_deg: 90 deg is out of range: must be < 90 deg
kind: direct
duration: 10
initial:
  theta_deg: 90
