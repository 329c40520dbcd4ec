# schema: disturbance
# expect: 3:8: disturbance.surge: expected a list of mappings, got a scalar
surge: 5
