# schema: mc
# expect: 4:46: mc.vary.mass_scale.hi: a uniform distribution needs finite lo < hi
vary:
  mass_scale:   {dist: uniform, lo: 1.3, hi: 1.1}
