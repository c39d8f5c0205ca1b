run:
  planner: hire
  seed: 3
  time_limit: 120
planner:
  alpha: 0.6
  tour_order: false
sensor:
  range: 3
  hfov_deg: 70
