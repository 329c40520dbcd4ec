# schema: maneuver
# expect: 6:3: maneuver.initial.z: duplicate key (first at line 5)
kind: direct
initial:
  z: 30
  z: 40
duration: 10
