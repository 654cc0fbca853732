# The CPU default: what scripts/demo.sh and the shipped models use. Chosen by the study in
# docs/training.md ("Choosing the CPU default", scripts/network_study.sh): the ImageNet stem
# (7x7/2 conv + max-pool) at width 16 on 48x48 maps trains 53x faster than the paper's
# CIFAR-stem width-64 form here and reached a lower validation angle in the same 4 minutes.
# Beyond the paper (configs/paper.yaml keeps its formulation): the feature net's unordered pair
# target, a ResNet classifier, procedural CAD-like and smooth training shapes, a fixed epoch size and a
# halving lr schedule.
# Train with:  scripts/train_default.sh   (the dataset, then build/train/dfnf-train --config configs/cpu.yaml)
models: [classifier, feature, nonfeature]
model:
  stem: imagenet
  width: 16
  input_size: 48
height_map:
  radius_scale: 5.0
data:
  manifest: build/datasets/train/manifest.tsv   # scripts/train_default.sh: the train split + 400 procedural shapes
  patches_per_epoch: 36000             # drawn from uniformly chosen training meshes
  # Held out from training, never test meshes: two real meshes, ten procedural CAD-like shapes
  # and five smooth ones (no feature points: they only validate the classifier and the
  # non-feature net, and keep the classifier's threshold from marking thin smooth parts).
  validation_meshes: [dragknob, cow, cad1-0000, cad1-0001, cad1-0002, cad1-0003, cad1-0004,
                      cad1-0005, cad1-0006, cad1-0007, cad1-0008, cad1-0009,
                      smooth1-0000, smooth1-0001, smooth1-0002, smooth1-0003, smooth1-0004]
  validation_patches_per_mesh: 500
augment:
  swap_axes: true
  flip_axes: true
optimizer:
  lr: 0.001
  beta1: 0.9
  beta2: 0.999
  lr_decay: 0.5        # halve the lr every 30 epochs
  lr_decay_every: 30
run:
  output: build/runs/cpu
  epochs: 100
  batch_size: 64
  seed: 1
  threads: 0
# The feature net learns the unordered pair of face normals and which face the point lies on
# (nn/losses.h, pair_normal_loss): the ordered target of the paper is ill-posed near an edge.
feature:
  loss: {feature_target: pair}
  run: {epochs: 100}
# The classifier is the same ResNet with two softmax outputs: after 4 epochs its validation
# loss is 0.248 and its recall 0.36 at precision 0.86, where LeNet (configs/paper.yaml) had
# 0.299 and 0.22 (docs/learning.md, "The classifier").
classifier:
  model: {classifier_net: resnet}
  run: {epochs: 60}
# The non-feature net's maps use the PCA frame about the patch's centroid, not about p (paper
# Eq. 1): on the smooth training meshes at 1 % noise the point-centred frame alone scores
# surface-GT MSAE 0.366 and the centroid frame 0.135 (docs/training.md, "The non-feature net's frame"),
# and a net can only refine the frame it is given. The feature net keeps the paper's frame: on
# its validation patches the centroid frame's normal is 38.0 deg off the dominant normal, the
# point-centred one 31.3 deg. 100 epochs: at 50 its validation loss was still falling, and on
# procedural shapes no network had seen, 100 epochs lower RMSE on the CAD-like and the smooth
# ones alike (docs/tuning/smooth_negatives.md, "Shapes no network has seen"). Each training
# cloud also trains as clean + 0.2 × its noise: after a pass the filter hands the net points
# far cleaner than any training cloud, and these copies teach it that range. They take a
# quarter of each mesh's patches: on the held-out shapes that beats half on the CAD-like and
# the smooth ones alike (MSAE after filtering 0.0784 and 0.0376, against 0.0821 and 0.0395;
# docs/tuning/residual_noise.md).
nonfeature:
  height_map: {frame_center: centroid}
  data: {residual_noise_scale: 0.2, residual_noise_share: 0.25}
  run: {epochs: 100}
