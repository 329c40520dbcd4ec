# schema: controller
# expect: 6:21: controller.smc.heading.poles.0: expected a number in 1/s, got 'a'
type: smc
name: x
smc:
  heading: {poles: [a, b], eta: 1, phi: 1}
