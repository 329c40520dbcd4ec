# schema: maneuver
# expect: 4:11: maneuver.duration: expected a number in s, got a quoted string
kind: direct
duration: "200"
