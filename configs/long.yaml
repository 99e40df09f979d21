# o4a's navigation recipe: demo.yaml with a collection that covers the goals and h trained about an hour here
# (BENCHMARKS.md, session 18: O4A SR 0.92 / 0.89 on 2 × 800 episodes of the apartment). Only the keys that
# differ from demo.yaml are here.
#   o4a collect --map apartment --config configs/long.yaml --seed 1 --out data.h5
#   o4a train all --data data.h5 --config configs/long.yaml --out bundle/
base: demo.yaml
collect:
  trajectories: 60         # 30,000 frames: goals with fewer than 10 frames' cover 0.157 -> 0.079 (40 trajectories)
  waypoint_max_m: 3        # shorter legs: more arrivals, so more turns in place
  wall_waypoint_prob: 0.5  # half the waypoints along the walls, where goals lie too
  arrival_turn_prob: 1     # look around at every waypoint
train_local:
  steps: 32000             # the budget is what limits navigation (demo: 11,000 at batch 64)
  batch_size: 128
train_geodesic:
  steps: 48000
  motion_closure_factor: 3 # labels weigh f†'s motion closures 3 × d_h (about a quarter are near misses)
