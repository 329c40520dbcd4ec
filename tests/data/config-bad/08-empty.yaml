# schema: maneuver
# expect: 1:1: maneuver: the file is empty
