# schema: maneuver
# expect: 3:7: maneuver.kind: expected one of direct, zigzag, turning, got 'spiral'
kind: spiral
duration: 10
