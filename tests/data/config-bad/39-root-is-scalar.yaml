# schema: maneuver
# expect: 3:1: maneuver: the document must be a mapping of keys
hello
