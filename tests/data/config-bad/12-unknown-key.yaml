# schema: maneuver
# expect: 4:1: maneuver.duraton: unknown key (known keys here: kind, duration, start,
kind: direct
duraton: 200
