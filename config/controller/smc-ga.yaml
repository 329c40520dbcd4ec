# Proposed SMC (seed 3): the same controller code and surfaces as smc.yaml; the switching
# gain eta and boundary-layer thickness phi of each plane come from the GA (auv-ga).
# Until auv-ga writes this file, the values below are chosen by hand (marked in
# provenance): a boundary layer wide enough for the sensor noise.
type: smc
name: proposed SMC
smc:
  design_model: linearized
  heading:
    poles: [-2.3, -1.0]
    eta: 0.1                  # rad/s
    phi: 0.1                  # rad (5.7 deg)
    switching: sat
  depth:
    poles: [-2.2, -0.8, -1.0]
    eta: 0.1                  # m/s
    phi: 0.2                  # m
    switching: sat
  provenance:
    tuned_by: hand (placeholder until auv-ga writes this file)
