image: gallery.pgm
resolution: 0.050
origin: [-0.500, -0.500, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
