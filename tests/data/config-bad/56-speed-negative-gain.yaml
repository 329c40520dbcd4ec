# schema: speed
# expect: 3:5: speed.kp: -1 N s/m is out of range: must be >= 0 N s/m
kp: -1
ki: 1
