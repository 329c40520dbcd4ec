# schema: maneuver
# expect: 4:11: maneuver.duration: tags (tag:yaml.org,2002:float) are not supported
kind: direct
duration: !!float 10
