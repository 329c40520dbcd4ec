# schema: plant
# expect: 4:14: plant.integrator.max_steps: expected a whole number, got '1.5'
integrator:
  max_steps: 1.5
