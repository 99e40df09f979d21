# o4a paper-scale configuration (96x96 views, larger collection). Values cite the paper (seed/one4all_paper.tex)
# or the authors' code where they come from; override any key with --set key=value.
sim:
  image_width: 96          # paper §IV-A
  image_height: 96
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
collect:
  trajectories: 200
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
  seed: 0
model:
  encoder: resnet18        # paper §IV-A
  embedding_dim: 256       # authors' Habitat runs
  feature_dim: 128
  encoder_width: 32        # small encoder channels: 32, 64, 64, 64
  ik_hidden: 512           # f†: 512-512-512-5 (authors' code)
  fk_hidden: 512           # f: 4 linear layers (paper §IV-A)
  geo_hidden: 512          # p+: 6 linear layers (paper §IV-A)
  geo_code_dim: 64
train:
  seed: 0
train_local:
  steps: 30000
  batch_size: 512          # paper §IV-A
  learning_rate: 5.0e-4    # paper §IV-A (Adam)
  lr_schedule: constant    # the paper
  margin_pos: 1.0          # m+ (paper §IV-A)
  margin_neg: 10.0         # m- (paper §IV-A)
  ce_weight: 1.0
  snippet_length: 2        # consecutive pairs from runs of this many frames (2: independent pairs, the paper)
  rank_weight: 0           # ranking within a snippet (o4a's addition, 0 = the paper): d_h(p, q) + rank_margin <= d_h(p, r)
                           # when dead reckoning puts r at least one action further from p than q
  rank_margin: 0.5
  stop_fraction: 0.125
  hard_negative_fraction: 0.5   # pairs 2-8 steps apart, labelled by dead reckoning of the actions
  hard_negative_min_offset: 2
  hard_negative_max_offset: 8
  revisit_fraction: 0.0      # o4a's mined revisits through h: off (the paper)
  revisit_far_m: 1.0
  revisit_radius: 0          # mined within this d_h; 0: train_ik.revisit_radius (the graph's candidate radius)
  revisit_label_weight: 1.0
  mine_every: 900
  mine_registered: false
  augment: true
  validation_fraction: 0.05
  checkpoint_every: 100
  log_every: 10
graph:
  candidates: radius       # radius (k-d tree) | exhaustive (the paper's all pairs)
  radius: 0                # 0: m+ + (m- - m+)/4, see docs/LEARNING.md
  batch_pairs: 65536
  scoring: auto            # f†: float32 | bfloat16 (AVX512-BF16 CPUs; near ties again in float32: the same graph) | auto
  odometry_check_m: 0        # o4a's addition (0 = the paper): drop closures the trajectories' registration
  odometry_check_deg: 30     # through the closures puts further apart than this (docs/LEARNING.md)
  registration_support: 20   # closures that must agree to register two trajectories
  weights: latent            # latent: d_h (the paper; better navigation) | metric: metres (chain steps, registered
                             # closures; turns free): p+ nearer true geodesics, blind to heading (docs/LEARNING.md)
  keep_unregistered: true    # closures between trajectories that do not register: kept unchecked
  cycle_check: false         # true: drop registrations that disagree with one placement of all trajectories
train_ik:
  steps: 0                 # the paper trains f† only jointly with h (o4a's refinement off)
train_fk:
  steps: 2000
  batch_size: 512          # paper §IV-A
  learning_rate: 5.0e-4
  edges: graph             # every edge of the graph with the action f† names (paper §III-C)
  checkpoint_every: 500
  log_every: 20
train_geodesic:
  steps: 3000
  batch_size: 512
  learning_rate: 5.0e-4
  precision: float32       # float32 (the paper) | bfloat16 matrix products (AVX512-BF16 CPUs) | auto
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
  distance_unit: margin    # m_r, thresh as raw d_h (the paper); step: in units of the learned step (demo.yaml)
  buffer: visited          # visited (Algorithm 1) | predicted (the authors' code keeps f(x, a))
  stop_on_ik_connected: false  # also STOP when f† says (x, x_g) connected (authors' code)
  stop_on_reversed_goal: false  # also STOP near the goal seen the other way round (its views swapped; o4a's addition)
  stop_descent_steps: 0    # within thresh, step on while a waypoint is nearer the goal (o4a's addition)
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
