# schema: maneuver
# expect: 3:1: maneuver: syntax error: did not find expected key
: 5
