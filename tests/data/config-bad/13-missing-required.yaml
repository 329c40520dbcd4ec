# schema: maneuver
# expect: 3:1: maneuver.kind: required key is missing
duration: 200
