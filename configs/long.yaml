# o4a's navigation recipe: demo.yaml with a collection that covers the goals, h trained for 32,000 steps (`train
# all` takes 38 min on the apartment here, h in bfloat16; an hour in float32), a few steps on within the stop threshold, the repulsors at twice the paper's
# weight, and the graph's registrations checked for cycle consistency (wormholes between look-alike places had
# trapped the agents). What each key buys: BENCHMARKS.md, "What the recipe's departures from demo.yaml buy".
# Only the keys that differ from demo.yaml are here.
#   o4a collect --map apartment --config configs/long.yaml --seed 1 --out data.h5
#   o4a train all --data data.h5 --config configs/long.yaml --out bundle/
# bench/navigation_recipe.sh runs both and the evaluation for one map.
base: demo.yaml
collect:
  trajectories: 80         # 40,000 frames: goals with fewer than 10 frames' cover 0.157 (40) -> 0.079 (60) -> 0.034
                           # (office_loop, the largest map, is collected with 160: its hard bin)
  waypoint_max_m: 3        # shorter legs: more arrivals, so more turns in place
  wall_waypoint_prob: 0.5  # half the waypoints along the walls, where goals lie too
  arrival_turn_prob: 1     # look around at every waypoint
  coverage_candidates: 4   # start and aim where the data is thinnest: office_loop's poses with fewer than 10
                           # frames 0.089 -> 0.031, its east corridor's 0.272 -> 0.047
train_local:
  steps: 32000             # the budget is what limits navigation (demo: 11,000 at batch 64)
  batch_size: 128
graph:
  cycle_check: true        # drop registrations the others disagree with: office_loop's false edges 3,633 -> 101
train_geodesic:
  steps: 48000
  motion_closure_factor: 3 # labels weigh f†'s motion closures 3 × d_h (about a quarter are near misses)
nav:
  stop_descent_steps: 4    # within thresh, up to 4 steps to a waypoint nearer the goal in d_h by 0.1 before the
  stop_descent_margin: 0.1 # STOP (chosen on seed 2000: SR 0.948 -> 0.956; the STOPs short are most failures)
  repulsor_weight: 2       # chosen on seed 2000 among 1 / 1.5 / 2 / 2.5 / 3: house SR 0.882 -> 0.935,
                           # apartment 0.956 -> 0.964
