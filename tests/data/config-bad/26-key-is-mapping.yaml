# schema: maneuver
# expect: 3:3: maneuver: a key must be a plain scalar, not a mapping
? {a: 1}
: 2
