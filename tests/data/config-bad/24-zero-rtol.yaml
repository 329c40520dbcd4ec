# schema: plant
# expect: 4:9: plant.integrator.rtol: 0 is out of range: must be > 0
integrator:
  rtol: 0
