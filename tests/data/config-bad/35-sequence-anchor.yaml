# schema: disturbance
# expect: 4:5: disturbance.surge: anchors (&t) are not supported
surge:
  - &t {start: 1, end: 2}
