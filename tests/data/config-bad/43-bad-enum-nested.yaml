# schema: plant
# expect: 4:11: plant.integrator.method: expected one of cvode, rk4, got 'euler'
integrator:
  method: euler
