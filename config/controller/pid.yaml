# PID heading autopilot and cascaded depth -> pitch -> elevator loops (the seed's PID baseline).
# Tuning method: pole placement on the design model that init linearises from the vehicle
# at the design speed (auv-design prints the gains and every closed-loop pole). Each loop
# gets a dominant pair at the textbook damping ratio 0.7 and natural frequency omega_n;
# loops with a derivative term also get one real pole at real_pole_ratio * omega_n. The
# outer depth loop, designed on zdot = -U theta, is four times slower than the pitch loop
# so that the cascade separates. Derivative on the measured rates (r, q), filtered.
type: pid
name: PID
pid:
  # design_speed absent: the trim speed sqrt(X_prop / -X_uu) = 1.54 m/s
  derivative_filter: 0.05     # s, first-order filter on the measured r and q
  heading:
    zeta: 0.7
    omega_n: 0.4              # rad/s
    real_pole_ratio: 1.0
  pitch:
    zeta: 0.7
    omega_n: 0.8              # rad/s
    real_pole_ratio: 1.0
  depth:
    zeta: 0.7
    omega_n: 0.2              # rad/s, a quarter of the pitch loop
