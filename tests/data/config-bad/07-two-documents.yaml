# schema: maneuver
# expect: 5:1: maneuver: a second YAML document in one file is not supported
kind: direct
duration: 10
---
kind: zigzag
