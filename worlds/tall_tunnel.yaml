# Tall L-shaped tunnel (scripts/make-worlds): 4 m wide, 8 m high, a ledge, alcoves,
# hanging blocks: a level camera sees its ceiling only from high up.
name: tall_tunnel
bounds: {min: [0, 0, 0], max: [34, 20, 8]}
floor: true
start: {position: [2, 2, 1], yaw: 0}
boxes:
  - {name: s_wall, center: [17, 0.1, 4], size: [34, 0.2, 8]}
  - {name: n_wall_east_leg, center: [15.1, 3.9, 4], size: [30.2, 0.2, 8]}
  - {name: w_end, center: [0.1, 2, 4], size: [0.2, 3.6, 8]}
  - {name: e_wall, center: [33.9, 10.1, 4], size: [0.2, 19.8, 8]}
  - {name: w_wall_north_leg, center: [30.1, 12, 4], size: [0.2, 16, 8]}
  - {name: n_end, center: [32, 19.9, 4], size: [3.6, 0.2, 8]}
  - {name: fill_nw, center: [15, 12, 4], size: [30, 16, 8]}
  - {name: ledge, center: [12, 3.4, 1.5], size: [12, 0.8, 3]}
  - {name: alcove_roof_0, center: [9, 0.5, 5.25], size: [2, 0.6, 5.5]}
  - {name: alcove_roof_1, center: [21, 0.5, 5.25], size: [2, 0.6, 5.5]}
  - {name: hang_1, center: [12.5, 1.75, 6.75], size: [1, 1.5, 2.5]}
  - {name: hang_2, center: [24.5, 2.25, 6.25], size: [1, 1.5, 3.5]}
  - {name: arch_low, center: [32, 10.5, 6], size: [2, 1, 4]}
  - {name: pillar, center: [31.9, 15.4, 4], size: [0.8, 0.8, 8]}
