# schema: mc
# expect: 4:25: mc.vary.damping_scale.dist: expected one of fixed, uniform, normal
vary:
  damping_scale: {dist: lognormal, mean: 1, sd: 0.1}
