# The Table IV ablations (auv-table4 --ablations): single-factor changes, each fixed before
# its Table IV results were seen and never tuned toward the paper. For each cell of Table IV that disagrees
# with the paper's word, auv-table4 runs the whole table once per factor (every controller
# on both test cases, offline: lockstep PIL equals auv-sim bit for bit) with only that factor
# changed, and records the cell's figure and whether it then agrees. The report names, per
# disagreeing cell, the first factor in this order that makes it agree, or "none of the
# factors tried".
#   set:         --set overrides (DOC.KEY=VALUE, separated by spaces)
#   controllers: the controller files (their stems) the controller overrides apply to
#   vehicle:     another vehicle file
#   replace:     KEY=NAME: the column KEY run from config/controller/NAME.yaml instead
factors:
  - name: noise-off
    what: sensor noise off (the paper does not say that its PIL plant had any)
    set: >-
      scenario.plant.noise.depth=0 scenario.plant.noise.attitude_deg=0
      scenario.plant.noise.rate_deg_s=0 scenario.plant.noise.velocity=0
  - name: neutral-buoyancy
    what: buoyancy equal to the weight (Prestero's REMUS is 7 N positively buoyant)
    set: vehicle.mass.B=299
  - name: seed-vehicle
    what: the seed appendix's vehicle (config/vehicle/remus100-seed.yaml) instead of Prestero's
    vehicle: config/vehicle/remus100-seed.yaml
  - name: kprop-zero
    what: no propeller torque (K_prop 0, as the seed's appendix prints)
    set: vehicle.propulsion.K_prop=0
  - name: no-slew-limits
    what: the reference's Table II slew limits off (yaw and pitch rates 90 deg/s, depth rate 5 m/s)
    set: >-
      scenario.limits.yaw_rate_deg_s=90 scenario.limits.pitch_rate_deg_s=90
      scenario.limits.depth_rate=5
  - name: no-trim
    what: both SMCs designed about the fins at zero, without the trim feed-forward (the law as printed)
    set: controller.smc.trim=none
    controllers: smc, smc-ga
  # added with the SMCs' measurement filter (issue 17), as no-trim was with the trim
  - name: no-filter
    what: both SMCs without their measurement filter (smc.measurement_filter 0, the law as printed)
    set: controller.smc.measurement_filter=0
    controllers: smc, smc-ga
  - name: pid-lqr
    what: the PID tuned by LQR with Bryson's rule (config/controller/pid-lqr.yaml) instead of pole placement
    replace: pid=pid-lqr
