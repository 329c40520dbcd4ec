# Monte Carlo robustness campaign (auv-mc --vary): what changes from run to run, drawn per run
# from a generator seeded by (seed, run index) alone. The controllers keep the nominal design
# model; only the simulated vehicle, its disturbance, its sensors and its start change.
# Ranges: the seed paper's two scenarios (+15 %, +35 % mass and inertia) lie inside the mass
# and inertia ranges; the rest are this project's choices, made once here.
runs: 1000
seed: 2026
vary:
  mass_scale:        {dist: uniform, lo: 0.90, hi: 1.35}   # -, seed 3.2 scenarios at 1.15, 1.35
  inertia_scale:     {dist: uniform, lo: 0.90, hi: 1.35}   # -
  added_mass_scale:  {dist: normal, mean: 1.0, sd: 0.10, lo: 0.7, hi: 1.3}   # -, Prestero's estimates
  damping_scale:     {dist: normal, mean: 1.0, sd: 0.15, lo: 0.6, hi: 1.4}   # -
  disturbance_scale: {dist: uniform, lo: 0.0, hi: 1.5}     # - on every Eq. 28 amplitude
  noise_scale:       {dist: uniform, lo: 0.5, hi: 2.0}     # - on the scenario's sensor noise
  initial_psi_deg:   {dist: normal, mean: 0.0, sd: 5.0, lo: -15, hi: 15}   # deg, added
  initial_z:         {dist: uniform, lo: -1.0, hi: 1.0}    # m, added to the initial depth
# the disturbance whose amplitudes are scaled (seed Eq. 28), relative to this file
disturbance_file: ../disturbance/eq28.yaml
vary_seeds: true            # the disturbance's and the noise's seeds drawn per run
# a run passes when within all of these
limits:
  heading_final_error_deg: 1.0    # deg, mean |e_psi| over the last 10 % of the run
  depth_max_error: 2.0            # m, largest |z - z_d| after the first 10 s
  saturation_time: 20.0           # s, time with rudder or elevator at its limit
