# schema: maneuver
# expect: 3:25: maneuver.initial: nesting deeper than 16 levels
initial: [[[[[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]]]]
