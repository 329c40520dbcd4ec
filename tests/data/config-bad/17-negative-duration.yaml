# schema: maneuver
# expect: 4:11: maneuver.duration: -5 s is out of range: must be > 0 s
kind: direct
duration: -5
