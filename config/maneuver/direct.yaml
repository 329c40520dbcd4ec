# Direct course test (seed 2.4, Fig. 2, thick black line): rudder and elevator fixed at
# zero, the surge speed settles; the vehicle is stable in the horizontal plane and
# oscillates in the vertical one (7 N positive buoyancy, Munk moment).
kind: direct
duration: 200            # s
initial:
  z: 30                  # m, depth
  # u absent: start at the trim surge speed sqrt(X_prop / -X_uu) = 1.54 m/s
