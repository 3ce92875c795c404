image: room.pgm
resolution: 0.050
origin: [0.000, 0.000, 0.000]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
