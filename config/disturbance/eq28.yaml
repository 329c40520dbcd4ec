# Seed Eq. 28 (Scenario 2): tau_d in surge and sway, N, with MATLAB's randn(1,1) terms as
# seeded standard normals drawn once per sample period and held over it.
seed: 28
surge:
  - {start: 50, end: 60, constant: -5, randn: 7, sin: 3, cos: -2, omega: 0.1}
  - {start: 115, end: 135, constant: 5, randn: -8, sin: 4, cos: -4, omega: 0.1}
sway:
  - {start: 50, end: 60, constant: 8, randn: 8, sin: -3, cos: -3, omega: 0.1}
  - {start: 115, end: 135, constant: 4, randn: -8, sin: 4, cos: 5, omega: 0.1}
