#pragma once
/// \file
/// Bilinear resizing of height maps, for the classifier's 32×32 input (paper §5).
#include <cstddef>
#include <vector>

namespace dfnf {

/// `in` B×n×n → `out` B×k×k, bilinear with half-pixel centres (the convention of
/// torch.nn.functional.interpolate(align_corners=False) and OpenCV): output cell j samples the
/// input at (j + 0.5)·n/k − 0.5, clamped to the border.
void resize_maps(const float* in, size_t count, int in_size, int out_size, float* out);

/// Convenience form returning a new buffer.
std::vector<float> resize_maps(const std::vector<float>& in, int in_size, int out_size);

}  // namespace dfnf
