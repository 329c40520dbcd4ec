# schema: maneuver
# expect: 5:3: maneuver.duration: expected a number in s, got a mapping
kind: direct
duration:
  value: 200
