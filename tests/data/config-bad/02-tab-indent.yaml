# schema: maneuver
# expect: 4:1: maneuver.initial: syntax error
initial:
	z: 30
