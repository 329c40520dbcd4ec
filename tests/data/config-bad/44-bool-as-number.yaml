# schema: maneuver
# expect: 7:19: maneuver.plant.uncertainty.scale_weight: expected true or false, got '1'
kind: direct
duration: 10
plant:
  uncertainty:
    scale_weight: 1
