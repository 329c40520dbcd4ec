# schema: maneuver
# expect: 5:9: maneuver.initial: syntax error: did not find expected
kind: direct
initial: {z: 30
duration: 10
