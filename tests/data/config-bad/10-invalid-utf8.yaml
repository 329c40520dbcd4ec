# schema: maneuver
# expect: 4:7: maneuver: invalid leading UTF-8 octet (at byte offset 112)
kind: direct
name: ÿþ
