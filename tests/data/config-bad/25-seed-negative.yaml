# schema: disturbance
# expect: 3:7: disturbance.seed: expected a whole number >= 0, got '-1'
seed: -1
