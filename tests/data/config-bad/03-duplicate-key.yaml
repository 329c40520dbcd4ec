# schema: maneuver
# expect: 5:1: maneuver.duration: duplicate key (first at line 4)
kind: direct
duration: 10
duration: 20
