# A minute-scale config: 32x32 views and small networks, for trying the pipeline end to end
# and for the notebook test. Results are not meaningful; use configs/demo.yaml for those.
# Keys not listed take the library defaults (the paper's values).
sim:
  image_width: 32
  image_height: 32
collect:
  trajectories: 4
  steps: 120
  seed: 0
model:
  encoder: small
  embedding_dim: 16
  feature_dim: 32
  encoder_width: 8
  ik_hidden: 64
  fk_hidden: 64
  geo_hidden: 64
  geo_code_dim: 8
train:
  seed: 0
train_local:
  steps: 150
  batch_size: 32
  checkpoint_every: 50
  log_every: 10
  validation_fraction: 0.2
graph:
  radius: 10
train_ik:
  steps: 100
  batch_size: 256
train_fk:
  steps: 100
  batch_size: 64
train_geodesic:
  steps: 150
  batch_size: 64
  sources: 8
