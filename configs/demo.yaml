# o4a demo configuration: sized for a 2-core CPU. Values cite the paper (seed/one4all_paper.tex)
# or the authors' code where they come from; override any key with --set key=value.
sim:
  image_width: 64          # issue default (paper: 96)
  image_height: 64
  hfov_deg: 90             # paper §IV-A: 90° per camera
  camera_height_m: 1.0
  wall_height_m: 2.5
  texture_seed: 0
  forward_step_m: 0.25     # paper §IV-A
  rotate_step_deg: 15      # paper §IV-A
  agent_radius_m: 0.18     # Habitat's default agent radius
  scan_beams: 181
  scan_fov_deg: 180
  scan_range_m: 4.0
  actuation_noise_scale: 0 # each action's executed motion drawn around its nominal one, x this: 1 is the LoCoBot
                           # model habitat-sim ships (PyRobot, ILQR: FORWARD +1.4 ± 7.7 cm along, +0.9 ± 7.1 cm
                           # across, +0.5 ± 3.6 deg; turns +1.3 ± 6.3 deg); 0 exact (the paper's simulator)
  allow_sliding: false      # a FORWARD into a wall at an angle moves along it, still a collision (Habitat's
                            # allow_sliding, on in the authors' config); false: it does not move
  light_intensity: 1.0      # every surface's brightness x this; with light_direction_deg (where the walls are lit
  light_direction_deg: 0    # from, map frame): the collection's light
  navigation_light_gain: 1.0    # navigation under another time of day: the light's intensity x this and its
  navigation_light_turn_deg: 0  # direction turned by this (navigate eval, the demo); 1 and 0: the collection's light
  camera_exposure_sigma: 0  # per frame and camera: an exposure gain e^(sigma N) (0: exact)
  camera_white_balance_sigma: 0  # and a gain per colour channel, e^(sigma N) each
  camera_noise_sigma: 0     # sensor noise, sigma in grey levels
  camera_blur: 0            # motion blur: the share of each pixel mixed with its row neighbours
  scan_range_noise_m: 0     # the laser's range noise, sigma in m (0: exact)
  scan_dropout_prob: 0      # beams that return nothing (read as range_max), per beam and frame
collect:
  trajectories: 40
  steps: 500
  random_action_prob: 0.15 # random actions mixed in: globally sub-optimal exploration (§IV-A)
  waypoint_min_m: 1.0
  waypoint_max_m: 5.0
  planning_margin_m: 0.08
  wall_waypoint_prob: 0.0  # waypoints drawn from the band along the walls (o4a's addition; goals lie there too)
  wall_band_m: 0.25        # the band: clearance within this of the planning margin's
  arrival_turn_prob: 0.0   # on reaching a waypoint, turn to a random heading (o4a's addition)
  coverage_candidates: 0   # > 1: each start and waypoint the least covered of this many draws (o4a's addition)
  coverage_cell_m: 0.5     # the cells coverage seeking counts frames in
  # trajectories: auto sizes the collection from the map: rounds of 8 trajectories until fewer than
  # auto_thin_share of the goal poses (every 0.25 m x 12 headings) have under auto_min_cover frames within
  # 0.5 m and 30 degrees, or auto_max_frames_per_m2 x the navigable area (o4a's addition).
  auto_min_cover: 10
  auto_thin_share: 0.001
  auto_max_frames_per_m2: 1000
  seed: 0
model:
  encoder: small           # small (CPU, 64x64) | resnet18 (paper §IV-A, 96x96)
  embedding_dim: 64        # n (authors' Habitat runs: 256)
  feature_dim: 128
  encoder_width: 16        # small encoder channels: 16, 32, 32, 32 (width 32 at half the steps was worse)
  ik_hidden: 512           # f†: 512-512-512-5 (authors' code)
  fk_hidden: 512           # f: 4 linear layers (paper §IV-A)
  geo_hidden: 512          # p+: 6 linear layers (paper §IV-A)
  geo_code_dim: 64
train:
  seed: 0
  dead_reckoning_span: 0   # labels integrate at most this many actions (0: any span of one trajectory). Where actions
                           # do not execute exactly (sim.actuation_noise_scale > 0, a real robot) dead reckoning holds a
                           # few steps only: revisits, registrations and the odometry check then use pieces this long
  join_pieces: false       # true: the cycle checks also place each piece after the one before it, by dead reckoning
                           # across the cut, so that one recorded trajectory's pieces stay in line
  refine_placement: false  # true: the cycle checks refine their placement by robust least squares (a pose graph over
                           # registrations and joins) and relate any two pieces of one placed set through it, registered
                           # or not (realistic apartment: false edges 19,320 -> 17,574 of 0.61 -> 0.93 M closures)
train_local:
  steps: 11000            # with the rest of train all: within 15 min here (803.5 s, BENCHMARKS.md, Learning)
  batch_size: 64           # 1.7x the steps of 128 in the same time: f† held-out 0.878 -> 0.919, p+ Spearman 0.896 ->
                           # 0.920; O4A's SR within the noise (BENCHMARKS.md, demo.yaml's departures)
  learning_rate: 1.0e-3    # peak of the cosine schedule (paper §IV-A: 5e-4, constant)
  lr_schedule: cosine      # constant (the paper) | cosine (to 0 over the run: more from a short CPU budget)
  precision: auto          # h and f† under bfloat16 autocast where the CPU has AVX512-BF16 (a step 1.3× faster here;
                           # weights, Adam and the losses float32) | float32 | bfloat16
  margin_pos: 1.0          # m+ (paper §IV-A)
  margin_neg: 10.0         # m- (paper §IV-A)
  ce_weight: 1.0
  snippet_length: 9        # consecutive pairs from runs of 9 frames: 112 frames a step through h instead of 200
                           # (2: independent pairs, the paper); O4A SR 0.26 -> 0.45 (BENCHMARKS.md, demo.yaml's departures)
  rank_weight: 1           # ranking within a snippet (o4a's addition, 0 = the paper): d_h(p, q) + rank_margin <= d_h(p, r)
                           # when dead reckoning puts r at least one action further from p than q; O4A SR 0.44 -> 0.53,
                           # closure precision 0.615 -> 0.678 (BENCHMARKS.md, demo.yaml's departures)
  rank_margin: 0.5
  stop_fraction: 0.125
  hard_negative_fraction: 0.5   # pairs 2-8 steps apart, labelled by dead reckoning of the actions
  hard_negative_min_offset: 2
  hard_negative_max_offset: 8
  revisit_fraction: 0.25     # mined revisits through h (o4a's addition, 0 = the paper): pairs of one trajectory
                             # > hard_negative_max_offset apart within revisit_radius, dead-reckoned labels
  revisit_far_m: 1.0         # mined pairs further apart than this are pushed beyond m- (look-alike places)
  revisit_radius: 0          # mined within this d_h; 0: train_ik.revisit_radius (the graph's candidate radius)
  revisit_label_weight: 1.0  # their weight in f†'s cross-entropy (0: they train h only)
  mine_every: 900            # steps between minings (all frames re-embedded, ~10 s)
  mine_registered: false     # each mining also adds cross-trajectory look-alikes: pairs the registration of the
                             # trajectories through f†'s closures puts > train_ik.registered_far_m apart
  mine_registered_near: false  # with mine_registered, also its pairs within registered_far_m, labelled through the
                               # registration as revisits are through dead reckoning (cross-trajectory revisits;
                               # realistic apartment: O4A SR 0.700 -> 0.565 on the validation seed, BENCHMARKS.md)
  augment: true
  validation_fraction: 0.05
  checkpoint_every: 100
  log_every: 10
graph:
  candidates: radius       # radius (k-d tree) | exhaustive (the paper's all pairs)
  radius: 6                # ~3 learned steps: 0.994 of the exhaustive edges at N = 5,000, 43 s at N = 20,000, and a
                           # better p+ and navigation than 0: m+ + (m- - m+)/4 = 3.25 (BENCHMARKS.md, demo.yaml's departures)
  batch_pairs: 65536
  scoring: auto            # f†: float32 | bfloat16 (AVX512-BF16 CPUs; near ties again in float32: the same graph) | auto
  odometry_check_m: 0.5      # o4a's addition (0 = the paper): drop closures the trajectories' registration
  odometry_check_deg: 30     # through the closures puts further apart than this (docs/LEARNING.md)
  registration_support: 20   # closures that must agree to register two trajectories
  weights: latent            # latent: d_h (the paper; better navigation) | metric: metres (chain steps, registered
                             # closures; turns free): p+ nearer true geodesics, blind to heading (docs/LEARNING.md)
  keep_unregistered: false   # closures between trajectories that do not register: left out (true: kept unchecked)
  cycle_check: false         # true: drop registrations that disagree with one placement of all trajectories
train_ik:                  # f† refined on cached embeddings (o4a's addition; 0 steps = the paper's f†)
  steps: 1000
  batch_size: 1024
  learning_rate: 1.0e-3
  consecutive_fraction: 0.55 # (t, t+1), the recorded action (the mixture: docs/LEARNING.md)
  near_fraction: 0.15        # (t, t+k), 2 <= k <= near_max_offset, labelled by dead reckoning
  reverse_fraction: 0.1      # (t+k, t): the inverse motion (a step forward has none)
  stop_fraction: 0.05        # (t, t)
  revisit_fraction: 0.05     # (s, t) of one trajectory, > near_max_offset apart, within revisit_radius in d_h
  revisit_radius: 3.25       # 0: the graph's candidate radius (m+ + (m- - m+)/4 when graph.radius is 0)
  registered_fraction: 0.1   # pairs of two trajectories within revisit_radius that the trajectories' registration
                             # through f†'s closures (docs/LEARNING.md) puts > registered_far_m apart: NOT_CONNECTED
  registered_far_m: 0.5
  registration_support: 20   # closures that must agree on where one trajectory started in the other's frame
  registration_cycle_check: false  # true: drop registrations others contradict (as graph.cycle_check), for these labels
  near_max_offset: 8         # the rest of a batch: random pairs, NOT_CONNECTED
  label_tolerance_m: 0.1     # dead-reckoned motion within this of an action's takes its label
  label_tolerance_deg: 5
  checkpoint_every: 250
  log_every: 20
train_fk:
  steps: 800              # chain edges converge sooner (error 0.65 of a step at 800, 0.62 at 1,200); keeps train all within 15 min
  batch_size: 512          # paper §IV-A
  learning_rate: 5.0e-4
  edges: chain             # chain: recorded actions on the chain edges | graph: every edge, f†'s action (paper); BENCHMARKS.md
  checkpoint_every: 500
  log_every: 20
train_geodesic:
  steps: 8000              # in bfloat16 95 s here, held-out Spearman 0.900 (2,000 float32 steps: 78 s, 0.873;
                           # BENCHMARKS.md, demo.yaml's departures); a CPU without AVX512-BF16 takes about 4× as long
  batch_size: 512
  learning_rate: 5.0e-4
  precision: auto          # bfloat16 matrix products where the CPU has AVX512-BF16 (3.6× faster here) | float32 | bfloat16
  sources: 64
  resample_every: 250
  motion_closure_factor: 1 # labels on the graph with its motion closures weighed this many times (o4a's addition,
                           # 1 = the graph as built, the paper; o4a_graph weighs them nav.graph_attractor_motion_factor)
  turn_weight: 0           # heading-aware labels (o4a's addition, 0 = d_G, the paper): + this many steps of d_h per
                           # rotation step that faces the shortest path's point turn_lookahead_m on (docs/LEARNING.md)
  turn_lookahead_m: 0.5
  relative_error: false    # squared error relative to the label (o4a's addition, false = Eq. 3, the paper)
  checkpoint_every: 500
  log_every: 20
nav:
  buffer_size: 500         # |B|, paper §IV-A
  repulsor_radius: 2.5     # m_r, paper §IV-A
  stop_threshold: 3.5      # STOP when d_h(x, x_g) < thresh, paper §IV-A
  distance_unit: margin    # margin: m_r, thresh as raw d_h (the paper) | step: × the bundle's step_distance / m+
  buffer: predicted        # predicted (the authors' code keeps f(x, a); SR 0.16 vs 0.03 on an early bundle, BENCHMARKS.md) | visited (Algorithm 1)
  stop_on_ik_connected: false  # also STOP when f† says (x, x_g) connected (authors' code)
  stop_on_reversed_goal: true   # also STOP near the goal seen the other way round (its views swapped; o4a's addition;
                               # office_loop, validation seed: SR 0.880 -> 0.900, BENCHMARKS.md)
  stop_descent_steps: 0    # within thresh, step on to a free waypoint f(x, a) nearer the goal in d_h by
                           # stop_descent_margin, at most this many steps an episode (o4a's addition; 0 = the paper)
  stop_descent_margin: 0.25
  attractor: true          # p+ on (off: the "without p+" ablation)
  repulsor: true           # p- on (off: the "without p-" ablation)
  attractor_weight: 1.0
  repulsor_weight: 1.0
  blocked_after: 24        # FORWARD blocked this many decisions in a row: report "blocked"
  collision_length_m: 0.5  # scan box in front, 0 < x < length (authors' code)
  collision_half_width_m: 0.2  # |y| < half width: authors' 0.17, widened to cover our 0.18 m agent disc
  graph_waypoint_hops: 3   # SPTM/ViNG: steer to the furthest node within this many hops along the plan that f† calls reachable
  graph_stop_probability: 0.5  # SPTM/ViNG: STOP when f† says the goal is reachable this surely
  graph_reach_probability: 0.95  # SPTM/ViNG: a node is reachable (localised to, steered to) when f† says so this surely; none: lost, random motion
  graph_attractor_motion_factor: 8  # o4a_graph (O4A, attractor d_G read off the graph; o4a's variant): closures f† names a
                                    # motion for weigh 8 × d_h (two in five are near misses; STOP closures 95 % right)
  graph_attractor_neighbours: 8     # o4a_graph: d_G averaged over the candidate's 8 nearest nodes (localisation is noisy)
