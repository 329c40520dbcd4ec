# schema: maneuver
# expect: 4:11: maneuver.duration: anchors (&d) are not supported
kind: direct
duration: &d 10
