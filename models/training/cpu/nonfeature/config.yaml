models: [nonfeature]
output_is_final: true
model:
  stem: imagenet
  width: 16
  input_size: 48
  classifier_net: lenet
height_map:
  radius_scale: 5
  frame_center: centroid
data:
  manifest: "build/datasets/train/manifest.tsv"
  patches_per_mesh: 2000
  patches_per_epoch: 36000
  validation_meshes: ["dragknob", "cow", "cad1-0000", "cad1-0001", "cad1-0002", "cad1-0003", "cad1-0004", "cad1-0005", "cad1-0006", "cad1-0007", "cad1-0008", "cad1-0009", "smooth1-0000", "smooth1-0001", "smooth1-0002", "smooth1-0003", "smooth1-0004"]
  validation_fraction: 0.1
  validation_patches_per_mesh: 500
  exclude_prefix: ""
  residual_noise_scale: 0.2
  residual_noise_share: 0.25
augment:
  swap_axes: true
  flip_axes: true
loss:
  feature_target: ordered
  classifier: l2
  membership_weight: 0.25
  sign_invariant: true
optimizer:
  lr: 0.001
  beta1: 0.9
  beta2: 0.999
  weight_decay: 0
  lr_decay: 0.5
  lr_decay_every: 30
run:
  output: "build/runs/nf-share25/nonfeature"
  epochs: 100
  batch_size: 64
  seed: 1
  threads: 0
  loader_threads: 0
  max_steps: 0
  max_minutes: 0
