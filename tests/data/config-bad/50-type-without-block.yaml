# schema: controller
# expect: 3:1: controller.smc: type is smc but the smc block is missing
type: smc
name: x
pid:
  heading: {zeta: 0.7, omega_n: 0.4}
  pitch: {zeta: 0.7, omega_n: 0.8}
  depth: {zeta: 0.7, omega_n: 0.2}
