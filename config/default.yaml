# HIRE run configuration (hire_explore --config FILE); each key: value  # allowed values, meaning

run:  # what to run and where to write
  world: "corridor"  # a string; built-in world (corridor, office, maze), SDF .world, OctoMap .bt or YAML world file
  planner: hire  # hire, hire-paper, hire-uniform, nbvp, frontier or tour; exploration planner
  seed: 1  # an integer in [0, 2147483647]; random seed of the world generator and the planner
  start: null  # 3 numbers, each in [-1000000, 1000000]; take-off position x, y, z (m); null: the world's own start
  time_limit: 1800  # [0.001, 1000000]; simulated mission time limit (s)
  control_period: 0.05  # (0, 1]; exploration loop period (s), at least simulator.dt
  progress_period: 1  # [0.1, 600]; coverage sampling period (s)
  picture_every: 0  # [0, 1000000]; picture period (simulated s); 0: only at the end
  video_every: 0  # [0, 1000000]; video frame period (simulated s); 0: no video
  video_fps: 10  # [1, 120]; frames per second of exploration.avi
  out: ""  # a string; output directory; empty: write nothing
  pictures: true  # true or false; write pictures
  reference_tour: true  # true or false; compute the known-map reference tour (summary.json reference_length_m, efficiency)
  roadmap_graphml: false  # true or false; write roadmap.graphml, the planner's final PlannerData as GraphML
  replay_every: 0  # [0, 600]; replay.json frame period (simulated s) for the browser replay (scripts/view); 0: no replay

planner:  # OMPL parameters of run.planner (hire); its seed is run.seed
  alpha: 0.5  # [0, 1]; candidates while IG >= alpha * IG_max
  beam_width_voxels: 2  # [1, 8]; occlusion beam width: a shadow edge is placed to within it (voxels)
  extension_distance: 1  # [0.05, 20]; delta: a sample farther from its nearest node is moved this close (m; ours)
  forget_unseen: true  # true or false; unknown voxels still unseen after a look from a goal no longer count (ours; false: eq. 2)
  frontier_failures: 100  # an integer in [1, 100000]; N_max of the frontier sampling stage
  gain_calibration_floor: 0.2  # (0, 1]; least share of that calibration (the threshold grows at most 1/floor)
  gain_calibration_window: 10  # an integer in [0, 1000]; goals whose gain got over gain predicted scales the candidate threshold (ours; 0: off)
  gain_update_radius: 1  # [0, 50]; nodes this close to the flown path get their gain re-evaluated (m)
  global_failures: 100  # an integer in [1, 100000]; N_max of the global sampling stage
  heuristic_sampling: true  # true or false; frontier sampling stage on (false: the hire-uniform ablation)
  local_failures: 200  # an integer in [1, 100000]; N_max of the local sampling stage
  local_region_xy: 5  # [0.5, 100]; half side of the local sampling box in x, y (m)
  local_region_z: 2  # [0.1, 100]; half side of the local sampling box in z (m)
  max_candidates: 10  # an integer in [1, 1000]; candidates scored (Alg. 2)
  max_edge_length: 1.5  # [0.1, 20]; d_max: longest roadmap edge (m)
  max_gain_refresh: 30  # an integer in [0, 10000]; stale candidates re-evaluated per selection
  max_goal_visits: 3  # an integer in [1, 1000]; nodes reached this often as goals are retired
  max_velocity: 1  # [0.01, 20]; linear speed of t_est (m/s)
  max_yaw_rate: 0.8  # [0.01, 20]; yaw rate of t_est (rad/s)
  min_information_gain: 500  # [0, 1000000]; IG (voxels) below which a node is no candidate
  min_node_distance: 0.8  # [0.05, 10]; d_min: least distance between nodes (m)
  min_path_time: 0.1  # [0.001, 10]; lower bound of t_est (s)
  near_candidates: 10  # an integer in [0, 1000]; goals nearest by roadmap distance also scored; 0 = Alg. 2 (ours)
  neighbours: 15  # an integer in [1, 100]; k nearest nodes for extension and connection
  path_shortcut: true  # true or false; fly straight shortcuts between the path's nodes (ours; false: node to node)
  ray_jitter: 0.5  # [0, 0.5]; jitter of the occlusion rays against aliasing (cell widths)
  reconnect_failures: 500  # an integer in [0, 100000]; failed samples of the start-component expansion; 0 = off (ours)
  reconnect_goal_bias: 0  # [0, 1]; share of those samples stepping towards a goal outside the component
  reconnect_horizontal: 0.5  # [0, 1]; share of those samples moved to the height of their node
  shortcut_clearance: 0.5  # [0, 5]; clearance a shortcut keeps, at most the replaced nodes' own (m)
  surface_gap_depth: 2  # an integer in [0, 126]; unknown voxels a ray counts past a hole in a mapped surface; 0 = eq. 2 (ours)
  tour_local_radius: 3  # [0, 50]; goals this close along the roadmap come before the tour (m; 0: off)
  tour_max_regions: 40  # an integer in [2, 500]; regions in that tour at most
  tour_min_share: 0.1  # [0, 1]; a region enters the tour when its seed's IG is this share of IG_max
  tour_order: true  # true or false; goals in the order of a tour over goal regions (ours; false: Alg. 2)
  tour_region_radius: 6  # [0.1, 50]; radius of a goal region of that tour (m)
  waypoint_gain_weight: 1  # [0, 1]; weight of the waypoints' gains before the goal in S; 1 = eq. 3 (ours)
  yaw_bins: 32  # an integer in [1, 4096]; stored view directions B

map:  # the occupancy map (bounds come from the world)
  resolution: 0.1  # (0, 10]; voxel edge (m)
  distance_field: true  # true or false; maintain the Euclidean distance field (dynamicEDT3D)
  max_distance: 2  # (0, 20]; distance field saturation (m)
  unknown_as_occupied_in_distance: false  # true or false; the distance field treats unknown voxels as obstacles
  map_beyond_bounds: false  # true or false; insertion also maps voxels beyond the bounds (as OctoMap does)
  max_grid_voxels: 67108864  # an integer in [1, 2147483648]; largest dense grid (voxels in the bounds) of the map and the ground truth; about 25 bytes per voxel; a larger world is refused at the start
  prob_hit: 0.7  # (0.5, 1); P(occupied | hit) of OctoMap's sensor model
  prob_miss: 0.35  # (0, 0.5); P(occupied | pass-through)
  clamp_min: 0.12  # (0, 0.5); lower clamping probability
  clamp_max: 0.97  # (0.5, 1); upper clamping probability
  occupancy_threshold: 0.8  # (0.5, 1); a voxel is occupied above this probability (below clamp_max)
  grazing_incidence_deg: 75  # [0, 90]; a depth ray meeting its surface more obliquely (deg from the normal) frees no occupied voxel; 90: every ray does, as OctoMap

robot:  # the robot's collision box and how unknown space is treated
  size: [0.5, 0.5, 0.3]  # 3 numbers, each in (0, 10]; collision box edges x, y, z (m), axis-aligned
  planning_margin: 0.05  # [0, 0.5]; the planner's state and motion checks grow the box by this on every side (m; a voxel a wall reaches partly into may be mapped free)
  unknown_space: occupied  # occupied or free; unknown voxels block (occupied) or not (free)
  floor_clearance: 0.3  # [0, 5]; planned states keep the robot box this far above the floor (m)

sensor:  # the simulated depth camera
  width: 96  # an integer in [1, 640]; image width (pixels)
  height: 64  # an integer in [1, 480]; image height (pixels)
  hfov_deg: 86  # [1, 179]; full horizontal field of view (deg)
  vfov_deg: 57  # [1, 179]; full vertical field of view (deg)
  range: 5  # (0, 100]; farthest return along a ray (m)
  rate_hz: 10  # (0, 1000]; frames per simulated second
  noise_std: 0  # [0, 1]; std. dev. of Gaussian depth noise (m)
  seed: 1  # an integer in [0, 4294967295]; seed of the noise stream

detector:  # the simulated people detector
  range: 5  # (0, 100]; farthest detected person centre (m)
  hfov_deg: 86  # [1, 179]; full horizontal field of view (deg)
  vfov_deg: 57  # [1, 179]; full vertical field of view (deg)
  occlusion: true  # true or false; static geometry on the line of sight hides a person
  body_fractions: [0.5, 0.9, 0.1]  # 3 numbers, each in [0, 1]; points on the body axis (fractions of height) any of which seen detects
  position_noise_std: 0  # [0, 10]; per-axis noise on the centre (m)
  velocity_noise_std: 0  # [0, 10]; per-axis noise on the velocity (m/s)
  latency: 0  # [0, 10]; age of a detection when delivered (s)
  seed: 1  # an integer in [0, 4294967295]; seed of the noise stream

uav:  # the simulated UAV's limits and tracking gains
  max_velocity: 1  # (0, 20]; speed limit of the simulated UAV (m/s)
  max_acceleration: 2  # (0, 50]; acceleration limit (m/s^2)
  max_yaw_rate: 0.8  # (0, 10]; yaw rate limit (rad/s)
  kp: 4  # [0, 400]; position gain (1/s^2)
  kd: 4  # [0, 100]; velocity gain (1/s)
  yaw_gain: 2  # [0, 100]; yaw error gain (1/s)

simulator:  # the simulation loop and collision accounting
  dt: 0.01  # (0, 0.1]; physics step (s)
  static_clearance_horizon: 5  # (0, 100]; static clearance is computed exactly up to this distance (m)

world:  # loading the world and placing the start
  takeoff_height: 1  # (0, 20]; take-off height of the start pose (m)
  unknown_is_obstacle: true  # true or false; OctoMap worlds: unknown voxels are obstacles (else free)
  start_search_step: 0.1  # (0, 1]; grid step of the search for a free start (m)
  start_search_radius: 10  # (0, 100]; farthest the start may be moved (m)

explorer:  # the exploration loop
  depth_min_range: 0.1  # [0, 10]; depth pixels closer are ignored (m)
  depth_max_range: 5  # [0.1, 50]; camera range used for mapping (m)
  planner_time_budget: 10  # [0.001, 60]; wall-clock safety net of one planning iteration (s)
  max_velocity: 1  # [0.01, 20]; speed limit of the reference (m/s)
  max_acceleration: 1  # [0.01, 50]; acceleration limit (m/s^2)
  max_yaw_rate: 0.8  # [0.01, 20]; yaw rate limit (rad/s)
  initial_spin: true  # true or false; turn a full circle at take-off
  optimize_trajectory: true  # true or false; optimise a B-spline (else fly the polyline)
  check_period: 0.1  # [0.01, 10]; period of trajectory-vs-map/people checks (s)
  replan_ahead: 1  # [0, 10]; a goal flight asks the planner again this long before it arrives, flying on to a new goal without stopping (s; HIRE's planners; 0: at the arrival)
  blind_turn: 0.6  # [0, 3.2]; turn on the spot first when the first heading is farther off (rad)
  lead_in_max_speed: 0.3  # [0, 20]; turning on the spot first only below this speed (m/s)
  blind_turn_when: near_people  # always or near_people; that turn before every trajectory (always) or once people are seen, unless flying over them (near_people)
  look_offset: 0.55  # [0, 3.2]; once people are seen, the flight direction stays this close to the camera axis (rad; pi or more: off)
  look_speed: 0.2  # [0, 20]; speed above which that holds (m/s)
  escape_gap: 0.3  # [0, 5]; a hover closer than this to a person's prediction side-steps (m)
  escape_distance: 1  # [0.1, 5]; length of the side-step (m)
  escape_directions: 16  # an integer in [4, 64]; horizontal directions tried for the side-step
  escape_climb: 0.3  # [0, 2]; height change also tried for the side-step (m)
  escape_margin: 0.15  # [0, 1]; clearance of the side-step's path beyond the robot box (m)
  escape_horizon: 8  # [0.1, 60]; side-steps are compared by their gap to the people in view predicted this long (s)
  escape_min_gain: 0.01  # [0, 1]; a side-step must widen that gap by more than this over staying (m)
  refuge_clearance: 0  # [0, 2]; a hovering robot may escape a person by climbing until its box is this far above the tallest person seen (m); 0 = off
  overfly_clearance: 0.1  # [0, 2]; once people are seen, plan with the robot box this far above the tallest person, where the bounds leave room (m); 0 = off
  overfly_reach: 3  # [0, 10]; farthest horizontal move of the climb to that altitude (m)
  overfly_release: true  # true or false; when the planner finds nothing more above the people, explore on below their heads, away from where people were seen
  people_zone_radius: 2  # [0, 20]; with overfly_release: below the people's heads, keep this far from where any person was detected (m); 0 = no zone
  recover_after: 3  # an integer in [1, 1000]; consecutive 'path blocked' replans before moving away from a contact
  hover_scan_rate: 0.4  # [0, 20]; yaw rate of a hovering robot looking for people, none tracked (rad/s)
  informative_check_period: 1  # [0.05, 60]; period of goal-still-informative checks (s)
  max_reselections: 5  # an integer in [0, 100]; path re-selections when people block the trajectory
  avoid_conflict_points: true  # true or false; re-selection also avoids where the refused trajectories met a person
  conflict_repeats: 3  # an integer in [1, 100]; person conflicts in a row on one goal that put it on cool-down
  conflict_cooldown: 30  # [0, 600]; time a goal on cool-down is not flown to (s; 0: off)
  freeze_timeout: 30  # [0, 600]; after this long without a trajectory to a goal, the next is checked against the people's own boxes, not the out-of-view reachable sets (s; 0: off)
  stall_fraction: 0.25  # [0, 1]; a goal adding less than this fraction of its predicted gain is unproductive
  stall_volume: 0.3  # [0, 1000]; a goal adding less known volume is unproductive (m^3)
  stall_radius: 2  # [0, 20]; views this close to an unproductive goal are retired (m)
  view_note_period: 0  # [0, 60]; while flying, tell the planner what the camera just saw this often (s; 0: only at goals)
  complete_after: 3  # an integer in [1, 100]; consecutive empty iterations (the planner reporting completion) that end exploration
  completion_check: true  # true or false; before ending, search known free space for a reachable view with the planner's minimum gain and fly there
  completion_check_spacing: 0.2  # [0.1, 2]; lattice spacing of that search (m)
  completion_check_views: 4000  # an integer in [2, 1000000]; views one completion check evaluates at most: the nearest half, the other half spread over the reachable space beyond
  completion_check_time_budget: 60  # [0.1, 600]; wall-clock safety net of one completion check (s); a check it stops is a budget hit
  completion_check_tries: 3  # an integer in [1, 100]; unproductive completion-check flights in a row after which it flies only to views predicting completion_check_gain_ratio times what they did
  completion_check_gain_ratio: 4  # [1, 1000000]; that search still flies to a view near a retired one when it predicts more than this many times the retired goal's gain
  completion_check_gate_distance: 1  # [0, 5]; when no view is left, fly this far short of the unknown voxels that close the way to an informative view and look at them (m; 0: off)
  idle_replan_period: 0.5  # [0.01, 60]; wait between iterations that found no path (s)
  takeoff_clearance: [0.35, 0.35, 0.25]  # 3 numbers, each in [0, 100]; half extents of the box set free around the start at take-off, M_init (m)

trajectory:  # the B-spline optimiser (limits: explorer section)
  control_spacing: 0.25  # (0, 5]; B-spline control-point spacing at cruise (m); interval = spacing / max_vel
  weight_smoothness: 1  # [0, 1000000]; weight of squared jerk differences
  weight_feasibility: 100  # [0, 1000000]; weight of velocity / acceleration excess
  weight_static: 20  # [0, 1000000]; weight of static clearance shortfall
  weight_dynamic: 20  # [0, 1000000]; weight of clearance shortfall from predicted people
  weight_waypoint: 2  # [0, 1000000]; weight of distance to waypoints
  weight_goal: 20  # [0, 1000000]; weight of the end's distance to the goal
  static_threshold: 0.5  # (0, 5]; static clearance wanted (m)
  dynamic_threshold: 0.5  # (0, 5]; clearance wanted from people (m)
  dynamic_threshold_taper: 0.2  # [0, 1]; taper of the dynamic threshold with prediction age (0: none)
  static_hard_margin: 0.4  # [0, 5]; minimum static distance along the curve (m)
  goal_tolerance: 0.3  # (0, 5]; largest distance of the end from the goal (m)
  people_robot_half_extents: [0.25, 0.25, 0.15]  # 3 numbers, each in (0, 10]; robot box half extents in the people check (m)
  people_margin: 0.1  # [0, 10]; required gap between robot and person box (m)
  people_check_interval: 0.05  # (0, 1]; sampling interval along the trajectory (s)
  people_prediction_horizon: 2  # (0, 60]; constant-velocity prediction horizon of people (s)
  people_hold_beyond_horizon: true  # true or false; beyond the horizon keep a person at its last prediction (else ignore it)
  time_budget_ms: 1000  # (0, 100000]; wall-clock safety net per optimisation (ms)
  max_iterations: 100  # an integer in [1, 100000]; L-BFGS iterations per round
  gradient_tolerance: 0.0001  # (0, 1]; stop when |gradient| falls below
  relative_cost_tolerance: 1e-05  # [0, 1]; stop when the cost fell by less than this fraction over 3 iterations
  memory: 8  # an integer in [1, 100]; L-BFGS correction pairs
  max_retiming_rounds: 2  # an integer in [0, 10]; re-solves after time re-scaling

people:  # the dynamic module: people tracks and the hard check
  track_timeout: 12  # [0, 60]; a track unseen this long is dropped (s)
  blocked_step: 0.5  # [0.05, 10]; spacing of predicted points that block waypoints (s)
  blocked_radius: 0.9  # [0, 10]; roadmap nodes this close to a blocked point are avoided (m)
  arrival_hold: 1  # [0, 10]; hover at a trajectory's end that the people check covers too (s)
  map_mask_margin: 0.3  # [0, 2]; depth points this close to a person box are not mapped (m)
  stale_after: 0.3  # [0, 60]; a person undetected this long is out of view: a growing box (s)
  stale_growth: 0.2  # [0, 10]; growth of an out-of-view box beyond the person's last speed (m/s)
  max_stale_growth: 3  # [0, 10]; cap of that growth on each side (m)
  observe_range: 0  # [0, 50]; out-of-view boxes shrink to what the camera has not seen empty within this range (m); 0 = off
  reach_step: 0.25  # [0.05, 5]; walking time across one cell of an out-of-view person's set (s)
  reach_max_cells: 100  # an integer in [1, 1000]; cells of that set on each side of the last detection
  arrival_horizon: 20  # [0, 60]; goals a tracked person walks into by the robot's arrival are refused, the person followed this long after its detection (s); 0 = off
  robot_half_extents: [0.25, 0.25, 0.15]  # 3 numbers, each in (0, 10]; robot box half extents in the people check (m)
  margin: 0.1  # [0, 10]; required gap between robot and person box (m)
  check_interval: 0.05  # (0, 1]; sampling interval along the trajectory (s)
  prediction_horizon: 2  # (0, 60]; constant-velocity prediction horizon of people (s)
  hold_beyond_horizon: true  # true or false; beyond the horizon keep a person at its last prediction (else ignore it)

enclosed:  # the enclosed-unknown filter
  enabled: true  # true or false; fill unknown space enclosed by observed surfaces
  min_occupied_boundary: 0.4  # [0.3, 1]; fraction of boundary faces that must be occupied
  max_volume: 5  # [0, 10000]; largest component filled (m^3)
  period: 10  # [0, 10000]; simulated seconds between runs
