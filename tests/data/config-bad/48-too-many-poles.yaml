# schema: controller
# expect: 7:18: controller.smc.depth.poles: 5 items, at most 4 allowed
type: smc
name: x
smc:
  heading: {poles: [-1, -2], eta: 1, phi: 1}
  depth: {poles: [-1, -2, -3, -4, -5], eta: 1, phi: 1}
