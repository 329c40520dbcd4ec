# How the plant is simulated; shared by auv-sim, the GA's fitness runs and auv-plant.
sample_period: 0.01      # s, control and logging period (100 Hz, the seed's PIL rate)
integrator:
  method: cvode          # cvode | rk4 (fixed step over the same right-hand side)
  cvode_method: adams    # adams (non-stiff: the vehicle's time constants are seconds) | bdf
  nonlinear_solver: fixedpoint   # fixedpoint (pairs with adams) | newton (dense, pairs with bdf)
  rtol: 1.0e-6           # relative tolerance
  atol: 1.0e-8           # absolute tolerance, every state, SI units
  max_steps: 5000        # CVODE internal steps allowed per sample
  max_step: 0            # s, largest internal step; 0 = the sample period
  rk4_substeps: 1        # RK4 steps per sample period
  reinit_fin_deg: 0.5    # deg, re-initialise CVODE when a held fin input jumps by more
  reinit_force: 0.5      # N, ... or when thrust or a disturbance force jumps by more
