# schema: maneuver
# expect: 3:5: maneuver: invalid trailing UTF-8 octet (at byte offset 97)
kinÃ(: direct
