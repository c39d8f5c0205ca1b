robot:
  size: [0.4, 0.4, 0.2]
uav:
  max_velocity: 1.5
explorer:
  completion_check_tries: 2
  depth_max_range: 4
people:
  blocked_radius: 0.8
