# schema: maneuver
# expect: 4:10: maneuver.duration: expected a number in s, got an empty value
kind: direct
duration:
