bounds: {min: [0, 0, 0], max: [2, 2, 2]}
floor: false
boxes: [{center: [1, 1, 0.5], size: [0.5, 0.5, 1]}]
