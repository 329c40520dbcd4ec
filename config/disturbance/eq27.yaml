# Seed Eq. 27 (Scenario 1): tau_d in surge and sway, N. Each term acts for start < t < end
# and adds constant + sin*sin(omega t) + cos*cos(omega t) + randn*n_k (n_k standard normal,
# drawn once per sample and held).
seed: 27
surge:
  - {start: 60, end: 70, constant: 5, sin: 3, cos: -7, omega: 0.1}
  - {start: 130, end: 150, constant: 3, sin: -5, cos: -7, omega: 0.1}
sway:
  - {start: 60, end: 70, constant: 4, sin: -3, cos: -5, omega: 0.1}
  - {start: 130, end: 150, constant: -4, sin: 3, cos: 5, omega: 0.1}
