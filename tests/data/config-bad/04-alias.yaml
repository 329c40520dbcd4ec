# schema: maneuver
# expect: 4:11: maneuver.duration: aliases (*d) are not supported
kind: direct
duration: *d
