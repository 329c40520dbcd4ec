# schema: maneuver
# expect: 4:11: maneuver.duration: value must be finite
kind: direct
duration: .nan
