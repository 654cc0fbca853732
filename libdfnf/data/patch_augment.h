#pragma once
/// \file
/// Training augmentation in the patch frame (paper §7.1, "swapping the axles of the
/// eigenspace"): swapping μ1 ↔ μ2 and flipping the signs of μ1, μ2 and μ3, applied to the
/// height map and to its eigen-space labels alike, so that the pair stays consistent.
///
/// A random rotation of the whole cloud, the paper's other augmentation, changes nothing
/// here: the PCA frame is intrinsic to the patch (geometry/pca_frame.h), so maps and
/// eigen-space labels are already rotation invariant. The frame augmentations are what
/// teach the nets not to depend on the frame's sign convention.
#include <cstdint>

#include "core/types.h"

namespace dfnf {

struct FrameAugmentation {
  bool swap = false;    ///< μ1 ↔ μ2: map transposed, label (x, y, z) → (y, x, z)
  bool flip_x = false;  ///< μ1 → −μ1: columns mirrored, label x → −x
  bool flip_y = false;  ///< μ2 → −μ2: rows mirrored, label y → −y
  bool flip_z = false;  ///< μ3 → −μ3: heights negated, label z → −z
};

/// Draws each enabled operation with probability 1/2 from `seed`.
FrameAugmentation draw_frame_augmentation(uint64_t seed, bool swap, bool flip);

/// In place on an m×m row-major map (row = μ2 cell, column = μ1 cell).
void augment_map(const FrameAugmentation& a, float* map, int m);
/// The label in the augmented frame, re-flipped to z ≥ 0.
Vec3 augment_label(const FrameAugmentation& a, Vec3 local);

}  // namespace dfnf
