# docs/worlds.md's example, smaller
name: two_rooms
bounds: {min: [0, 0, 0], max: [6, 4, 2.5]}
start:
  position: [1, 1]
  yaw: 0.5
boxes:
  - {name: wall_south, center: [3, 0.05, 1.25], size: [6, 0.1, 2.5]}
  - {name: divider, center: [3, 1, 1.25], size: [0.2, 2, 2.5]}
  - {name: table, center: [4.5, 3, 0.4], size: [1.2, 0.8, 0.8], yaw: 0.3}
cylinders:
  - {name: pillar, center: [1.5, 3, 1.25], radius: 0.3, height: 2.5}
people:
  - name: walker
    waypoints: [[1, 3.5, 0], [4, 3.5, 0]]
    speed: 0.8
    size: [0.4, 0.4, 1.7]
events:
  - {time: 20, kind: move, target: table, box: {center: [5, 2, 0.4], size: [1.2, 0.8, 0.8]}}
  - {time: 30, kind: add, box: {name: crate, center: [2, 2, 0.3], size: [0.6, 0.6, 0.6]}}
  - {time: 40, kind: remove, target: crate}
