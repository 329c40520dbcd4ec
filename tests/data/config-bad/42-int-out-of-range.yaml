# schema: plant
# expect: 4:14: plant.integrator.max_steps: 0 is out of range: must be >= 1
integrator:
  max_steps: 0
