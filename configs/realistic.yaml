# A world that is not perfect: the navigation recipe (long.yaml) on a robot whose wheels slip, whose cameras
# flicker and whose laser drops beams, navigating at another time of day than it collected. Only the keys that
# differ from long.yaml are here; each level says where it comes from.
#   o4a collect --map apartment --config configs/realistic.yaml --seed 1 --out data.h5
#   o4a train all --data data.h5 --config configs/realistic.yaml --out bundle/
#   o4a navigate eval --bundle bundle --maps apartment --data data.h5
base: long.yaml
sim:
  actuation_noise_scale: 1      # the LoCoBot ILQR model habitat-sim ships (PyRobot noisy actuation), as measured
  allow_sliding: true           # the authors' Habitat config turns sliding on
  camera_exposure_sigma: 0.1    # auto-exposure flicker: a gain within ±10 % on two frames in three
  camera_white_balance_sigma: 0.03  # auto white balance: ±3 % per channel
  camera_noise_sigma: 2.0       # an 8-bit webcam's read and shot noise in indoor light, grey levels
  camera_blur: 0.15             # a turn's smear at a 1/30 s exposure
  scan_range_noise_m: 0.03      # a Hokuyo UTM-30LX's stated accuracy, ±30 mm within 10 m
  scan_dropout_prob: 0.01       # dark or glancing surfaces that return nothing
  navigation_light_gain: 0.7    # navigation later in the day: 30 % dimmer,
  navigation_light_turn_deg: 60 # and the light from elsewhere
train:
  dead_reckoning_span: 16       # what the data shows: on this collection dead reckoning agrees with f†'s closures
                                # within trajectories on 0.32 of them 8-16 actions apart, 0.16 at 16-32, 0.05 at
                                # 32-64 (exact world: 0.92, 0.84, 0.82), so `train ik` reports "holds over 16 actions"
  join_pieces: true             # the pieces placed in line by dead reckoning across the cuts, and that placement
  refine_placement: true        # refined by robust least squares: every closure checked against it. Chosen on
                                # validation seed 2000: O4A SR +0.107 ± 0.061, o4a_graph +0.155 (BENCHMARKS.md)
nav:
  stop_threshold: 2.5      # chosen on validation seed 2000 among 3.5 / 3.0 / 2.5 / 2.0 on three realistic apartment
                           # bundles: O4A SR +0.048 ± 0.039 against long.yaml's 3.5 (BENCHMARKS.md, "Robustness")
