models: [nonfeature]
output_is_final: true
model:
  stem: imagenet
  width: 16
  input_size: 48
height_map:
  radius_scale: 5
  frame_center: centroid
data:
  manifest: "build/datasets/train/manifest.tsv"
  patches_per_mesh: 2000
  validation_meshes: ["dragknob", "cow"]
  validation_fraction: 0.1
  validation_patches_per_mesh: 500
augment:
  swap_axes: true
  flip_axes: true
optimizer:
  lr: 0.001
  beta1: 0.9
  beta2: 0.999
  weight_decay: 0
  lr_decay: 0.9
  lr_decay_every: 100
run:
  output: "build/runs/centroid/nonfeature"
  epochs: 50
  batch_size: 64
  seed: 1
  threads: 0
  loader_threads: 0
  max_steps: 0
  max_minutes: 0
