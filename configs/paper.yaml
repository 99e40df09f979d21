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
  seed: 0
