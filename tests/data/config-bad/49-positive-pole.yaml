# schema: controller
# expect: 6:25: controller.smc.heading.poles.1: 0.5 1/s: the poles besides the one at zero must be negative (stable)
type: smc
name: x
smc:
  heading: {poles: [-1, 0.5], eta: 1, phi: 1}
  depth: {poles: [-1, -2, -3], eta: 1, phi: 1}
