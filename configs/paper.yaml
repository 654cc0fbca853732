# The paper-faithful set-up (Lu et al. 2020, §7.1): LeNet classifier for 100 epochs; ResNet18
# normal nets with the CIFAR stem (3x3, stride 1), width 64, 48x48 maps, for 300 epochs;
# 2,000 patches per mesh per epoch; Adam, lr 1e-3, x0.9 every 100 epochs.
# On 2 CPU cores the normal nets run at about 10 samples/s: roughly 100 CPU-hours each.
# Train with:  build/train/dfnf-train --config configs/paper.yaml
models: [classifier, feature, nonfeature]
model:
  stem: cifar
  width: 64
  input_size: 48
height_map:
  radius_scale: 5.0
data:
  manifest: build/datasets/train/manifest.tsv
  patches_per_mesh: 2000
  validation_meshes: [dragknob, cow]   # held-out training meshes, never test meshes
  validation_patches_per_mesh: 500
augment:
  swap_axes: true
  flip_axes: true
loss:
  feature_target: ordered   # the paper's (dominant, secondary) l2 target
optimizer:
  lr: 0.001
  beta1: 0.9
  beta2: 0.999
  lr_decay: 0.9
  lr_decay_every: 100
run:
  output: build/runs/paper
  epochs: 100
  batch_size: 64
  seed: 1
  threads: 0
feature:
  run: {epochs: 300}
nonfeature:
  run: {epochs: 300}
# LeNet alone is cheap: a background loader on 1 thread hides the height maps (measured:
# 10,790 against 9,563 samples/s, loader share 1 % against 35 %, docs/training.md, "Training speed").
classifier:
  run: {loader_threads: 1}
