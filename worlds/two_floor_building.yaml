# Two-storey building (scripts/make-worlds): a slab with a stairwell opening, stairs,
# rooms off a hall on both floors. Explored in 3-D: the upper floor is reached only
# through the stairwell.
name: two_floor_building
bounds: {min: [0, 0, 0], max: [16, 10, 6.2]}
floor: true
start: {position: [1.5, 5, 1], yaw: 0}
boxes:
  - {name: outer_s_end, center: [8, 0.1, 3.1], size: [16, 0.2, 6.2]}
  - {name: outer_n_end, center: [8, 9.9, 3.1], size: [16, 0.2, 6.2]}
  - {name: outer_w_end, center: [0.1, 5, 3.1], size: [0.2, 9.6, 6.2]}
  - {name: outer_e_end, center: [15.9, 5, 3.1], size: [0.2, 9.6, 6.2]}
  - {name: slab_w, center: [6.5, 5, 3.1], size: [12.6, 9.6, 0.2]}
  - {name: slab_e, center: [14.3, 6.25, 3.1], size: [3, 7.1, 0.2]}
  - {name: step_0, center: [13.05, 0.8, 0.225], size: [0.5, 1.2, 0.45]}
  - {name: step_1, center: [13.55, 0.8, 0.45], size: [0.5, 1.2, 0.9]}
  - {name: step_2, center: [14.05, 0.8, 0.675], size: [0.5, 1.2, 1.35]}
  - {name: step_3, center: [14.55, 0.8, 0.9], size: [0.5, 1.2, 1.8]}
  - {name: step_4, center: [15.05, 0.8, 1.125], size: [0.5, 1.2, 2.25]}
  - {name: step_5, center: [15.55, 0.8, 1.35], size: [0.5, 1.2, 2.7]}
  - {name: g_hall_s_0, center: [1.1, 4, 1.5], size: [1.8, 0.2, 3]}
  - {name: g_hall_s_0_lintel, center: [2.6, 4, 2.55], size: [1.2, 0.2, 0.9]}
  - {name: g_hall_s_1, center: [5.6, 4, 1.5], size: [4.8, 0.2, 3]}
  - {name: g_hall_s_1_lintel, center: [8.6, 4, 2.55], size: [1.2, 0.2, 0.9]}
  - {name: g_hall_s_end, center: [10.9, 4, 1.5], size: [3.4, 0.2, 3]}
  - {name: g_hall_n_0, center: [1.6, 6, 1.5], size: [2.8, 0.2, 3]}
  - {name: g_hall_n_0_lintel, center: [3.6, 6, 2.55], size: [1.2, 0.2, 0.9]}
  - {name: g_hall_n_1, center: [6.6, 6, 1.5], size: [4.8, 0.2, 3]}
  - {name: g_hall_n_1_lintel, center: [9.6, 6, 2.55], size: [1.2, 0.2, 0.9]}
  - {name: g_hall_n_2, center: [11.85, 6, 1.5], size: [3.3, 0.2, 3]}
  - {name: g_hall_n_2_lintel, center: [14.1, 6, 2.55], size: [1.2, 0.2, 0.9]}
  - {name: g_hall_n_end, center: [15.25, 6, 1.5], size: [1.1, 0.2, 3]}
  - {name: g_div_s_end, center: [6.4, 2.1, 1.5], size: [0.2, 3.8, 3]}
  - {name: g_div_n_end, center: [7, 7.9, 1.5], size: [0.2, 3.8, 3]}
  - {name: g_stair_0, center: [12.6, 1.5, 1.5], size: [0.2, 2.6, 3]}
  - {name: g_stair_0_lintel, center: [12.6, 3.4, 2.55], size: [0.2, 1.2, 0.9]}
  - {name: g_table_1, center: [3.6, 1.5, 0.4], size: [1.2, 1, 0.8]}
  - {name: g_table_2, center: [10.75, 8, 0.4], size: [1.5, 1, 0.8]}
  - {name: u_hall_s_0, center: [1.1, 4, 4.7], size: [1.8, 0.2, 3]}
  - {name: u_hall_s_0_lintel, center: [2.6, 4, 5.75], size: [1.2, 0.2, 0.9]}
  - {name: u_hall_s_1, center: [5.6, 4, 4.7], size: [4.8, 0.2, 3]}
  - {name: u_hall_s_1_lintel, center: [8.6, 4, 5.75], size: [1.2, 0.2, 0.9]}
  - {name: u_hall_s_end, center: [10.9, 4, 4.7], size: [3.4, 0.2, 3]}
  - {name: u_hall_n_0, center: [1.6, 6, 4.7], size: [2.8, 0.2, 3]}
  - {name: u_hall_n_0_lintel, center: [3.6, 6, 5.75], size: [1.2, 0.2, 0.9]}
  - {name: u_hall_n_1, center: [6.6, 6, 4.7], size: [4.8, 0.2, 3]}
  - {name: u_hall_n_1_lintel, center: [9.6, 6, 5.75], size: [1.2, 0.2, 0.9]}
  - {name: u_hall_n_2, center: [11.85, 6, 4.7], size: [3.3, 0.2, 3]}
  - {name: u_hall_n_2_lintel, center: [14.1, 6, 5.75], size: [1.2, 0.2, 0.9]}
  - {name: u_hall_n_end, center: [15.25, 6, 4.7], size: [1.1, 0.2, 3]}
  - {name: u_div_s_end, center: [6.4, 2.1, 4.7], size: [0.2, 3.8, 3]}
  - {name: u_div_n_end, center: [7, 7.9, 4.7], size: [0.2, 3.8, 3]}
  - {name: u_stair_0, center: [12.6, 1.5, 4.7], size: [0.2, 2.6, 3]}
  - {name: u_stair_0_lintel, center: [12.6, 3.4, 5.75], size: [0.2, 1.2, 0.9]}
  - {name: u_table_1, center: [3.6, 1.5, 3.6], size: [1.2, 1, 0.8]}
  - {name: u_table_2, center: [10.75, 8, 3.6], size: [1.5, 1, 0.8]}
