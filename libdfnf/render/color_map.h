#pragma once
/// \file
/// Colour scales for the pictures: a perceptually ordered heat map (dark blue → teal →
/// yellow → red) for per-point errors, and a labelled colour bar to read it by.
#include <string>
#include <vector>

#include "render/canvas.h"

namespace dfnf {

/// t in [0, 1] (clamped).
Rgb heat_color(double t);

/// A vertical bar at (x, y), `width`×`height` pixels, low values at the bottom, with the labels
/// `low` and `high` beside its ends and `title` above it.
void draw_color_bar(Canvas& canvas, int x, int y, int width, int height, const std::string& low, const std::string& high,
                    const std::string& title);

/// A canvas with `panels` side by side, each with its caption above it.
Canvas side_by_side(const std::vector<Canvas>& panels, const std::vector<std::string>& captions, int caption_scale = 2);

}  // namespace dfnf
