# schema: scenario
# expect: 6:5: scenario.heading.0.period: a sine needs a period > 0
name: x
duration: 100
heading:
  - {start: 0, kind: sine, amplitude_deg: 45}
depth:
  - {start: 0, kind: step, value: 30}
