# schema: disturbance
# expect: 5:10: disturbance.surge.0.end: window end 50 s must be after start 60 s
surge:
  - start: 60
    end: 50
