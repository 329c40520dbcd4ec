# schema: scenario
# expect: 8:5: scenario.depth.0.rate: a ramp needs a rate > 0
name: x
duration: 100
heading:
  - {start: 0, kind: step, value_deg: 10}
depth:
  - {start: 0, kind: ramp, value: 40}
