# A set-up that trains all three models in seconds: for tests and smoke runs.
# Build its data first:  build/train/dfnf-dataset --split datasets/splits/tiny.txt \
#                          --output build/datasets/tiny --num-points 3000 --levels 0.01
models: [classifier, feature, nonfeature]
model:
  stem: imagenet
  width: 8
  input_size: 32
data:
  manifest: build/datasets/tiny/manifest.tsv
  patches_per_mesh: 128
  validation_meshes: []        # hold out a fraction of the points instead of whole meshes
  validation_fraction: 0.2
  validation_patches_per_mesh: 64
run:
  output: build/runs/tiny
  epochs: 2
  batch_size: 32
  seed: 1
  threads: 0
