# Surge speed loop shared by all four controllers (the seed: "the surge speed is
# stabilised"): thrust = X_prop + kp (u_d - u) + ki * integral, within the thrust limits.
# Tuning: the linearised surge dynamics (m - X_udot) du/dt = 2 X_uu U du + dthrust have a
# time constant of about 6.3 s; kp = 10 N s/m makes it about 2 s, ki = 2 N/m removes the
# offset the pitch and drag changes leave.
kp: 10.0                      # N s/m
ki: 2.0                       # N/m
# u_d absent: the trim speed sqrt(X_prop / -X_uu) = 1.54 m/s
i_limit: 5.0                  # N, bound of the integral term
