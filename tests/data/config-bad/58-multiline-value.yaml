# schema: scenario
# expect: 6:26: scenario.depth.0.kind: expected one of step, ramp, sine, got 's\n\ntep'
name: x
duration: 10
heading: [{start: 0, kind: step, value_deg: 1}]
depth: [{start: 0, kind: "s\n\ntep", value: 3}]
