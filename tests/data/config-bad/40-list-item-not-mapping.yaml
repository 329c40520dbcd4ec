# schema: disturbance
# expect: 4:5: disturbance.surge.0: expected a mapping, got a scalar
surge:
  - 5
