# corridor_static.world (the authors' corridor, /work/shared/worlds/sdf) with one box moved
# across the corridor mid-mission: issue 5's moved-obstacle scenario. Exported with
#   hire_world corridor_static.world --export-yaml corridor_moved_box.yaml
# and the events section added. At t = 60 s (the robot has explored the first 20 m and flown on,
# x > 24 m in every seed of the static sweep) the 1 x 1 x 2 m box at x = 5.2 m on the +y side
# moves to the -y side at x = 6.6 m: its old place becomes free space, the new one blocks
# roadmap edges that were free.
name: corridor_moved_box
bounds:
  min: [-0.57500945850263951, -2.5750002754730139, 0]
  max: [40.575009458502642, 2.5750002754730139, 2.5]
floor: true
start:
  position: [0, 0, 1]
  yaw: 0
boxes:
  - name: corridor/Wall_0/Wall_0_Collision
    center: [20, 2.5, 1.25]
    size: [41.149999999999999, 0.14999999999999999, 2.5]
    yaw: 0
  - name: corridor/Wall_2/Wall_2_Collision
    center: [20, -2.5, 1.25]
    size: [41.149999999999999, 0.14999999999999999, 2.5]
    yaw: 0
  - name: corridor/Wall_4/Wall_4_Collision
    center: [-0.50000000000000355, -1.7763437895422503e-15, 1.25]
    size: [5.1500000000000004, 0.14999999999999999, 2.5]
    yaw: -1.5708000000000002
  - name: corridor/Wall_6/Wall_6_Collision
    center: [40.500000000000007, 1.7763437895422503e-15, 1.25]
    size: [5.1500000000000004, 0.14999999999999999, 2.5]
    yaw: -1.5708000000000002
  - name: box_1_1_2/Wall_0/Wall_0_Collision
    center: [5.1916200000000003, 1.03199, 1]
    size: [1.01, 1, 2]
    yaw: 0
  - name: box_1.8_1_2/Wall_0/Wall_0_Collision
    center: [9.5970999999999993, -0.99129100000000003, 1]
    size: [1.8, 1, 2]
    yaw: 0
  - name: box_1_1_2_0/Wall_0/Wall_0_Collision
    center: [22.581499999999998, 1.10399, 1]
    size: [1.01, 1, 2]
    yaw: 0
  - name: box_1_1_2_1/Wall_0/Wall_0_Collision
    center: [22.528099999999998, -1.28701, 1]
    size: [1.01, 1, 2]
    yaw: 0
  - name: box_1_1_2_2/Wall_0/Wall_0_Collision
    center: [30.283200000000001, -0.24129999999999999, 1]
    size: [1.01, 1, 2]
    yaw: 0
  - name: box_1.8_1_2_1/Wall_0/Wall_0_Collision
    center: [36.087400000000002, 0.92218, 1]
    size: [1.8, 1, 2]
    yaw: 0
  - name: box_1_1_2_3/Wall_0/Wall_0_Collision
    center: [3.3217300000000001, -1.21045, 1]
    size: [1.01, 1, 2]
    yaw: 0
  - name: box_1_1_2_4/Wall_0/Wall_0_Collision
    center: [26.5002, 0.75131000000000003, 1]
    size: [1.01, 1, 2]
    yaw: 0
  - name: box_1_1_2_5/Wall_0/Wall_0_Collision
    center: [16.651700000000002, 0.039530000000000003, 1]
    size: [1.01, 1, 2]
    yaw: 0
events:
  - time: 60
    kind: move
    target: box_1_1_2/Wall_0/Wall_0_Collision
    box:
      center: [6.6, -1.1, 1]
      size: [1.01, 1, 2]
      yaw: 0
