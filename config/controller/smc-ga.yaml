# Proposed SMC (seed 3): the surfaces of the controller it was tuned from,
# eta and phi of each tuned plane chosen by auv-ga (seed 1, population 50,
# 8 genes per parameter, crossover 0.75, mutation 0.01) on the Eq. 26 fitness,
# the fitness runs on the vehicle remus100 (config/vehicle/remus100.yaml).
# Written by auv-ga; regenerate with: build/bin/auv-ga --plane both --out FILE
# (it starts from config/controller/smc.yaml unless --controller says otherwise)
type: smc
name: proposed SMC
smc:
  design_model: linearized
  trim: level
  measurement_filter: 0.1  # s
  heading:
    poles: [-2.3, -1]
    eta: 1.0416261864470941  # rad/s
    phi: 0.4376464432589075  # rad
    switching: sat
  depth:
    poles: [-2.2, -0.8, -1]
    eta: 0.9686588235294117  # m/s
    phi: 0.24752941176470591  # m
    switching: sat
  provenance:
    tuned_by: auv-ga
    seed: 1
    generations: 30
    J_horizontal: 0.1001565736267448
    J_vertical: 1.893068261754765
