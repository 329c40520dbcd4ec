# schema: scenario
# expect: 7:12: scenario.heading.1.start: 10 s: pieces must start in increasing order (previous: 20 s)
name: x
duration: 100
heading:
  - {start: 20, kind: step, value_deg: 10}
  - start: 10
    kind: step
depth:
  - {start: 0, kind: step, value: 30}
