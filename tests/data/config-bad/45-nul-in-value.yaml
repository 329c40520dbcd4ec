# schema: maneuver
# expect: 4:11: maneuver.duration: NUL character in a value
kind: direct
duration: "1\0"
