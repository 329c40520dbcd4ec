# Proposed SMC (seed 3): the surfaces of the controller it was tuned from,
# eta and phi of each tuned plane chosen by auv-ga (seed 1, population 50,
# 8 genes per parameter, crossover 0.75, mutation 0.01) on the Eq. 26 fitness.
# Written by auv-ga; regenerate with: build/bin/auv-ga --plane both --out FILE
# (it starts from config/controller/smc.yaml unless --controller says otherwise)
type: smc
name: proposed SMC
smc:
  design_model: linearized
  heading:
    poles: [-2.3, -1]
    eta: 0.6416720106028251  # rad/s
    phi: 0.3373687221962843  # rad
    switching: sat
  depth:
    poles: [-2.2, -0.8, -1]
    eta: 0.6591647058823529  # m/s
    phi: 0.20058823529411765  # m
    switching: sat
  provenance:
    tuned_by: auv-ga
    seed: 1
    generations: 16
    J_horizontal: 0.1390886567117629
    J_vertical: 3.6176178430126096
