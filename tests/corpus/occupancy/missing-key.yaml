image: x.pgm
origin: [0.0, 0.0, 0.0]
