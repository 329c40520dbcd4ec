# schema: scenario
# expect: 3:1: scenario.depth: required key is missing
name: x
duration: 100
heading:
  - {start: 0, kind: step, value_deg: 10}
