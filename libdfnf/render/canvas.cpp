#include "render/canvas.h"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/atomic_file.h"
#include "core/error.h"
#include "render/font.h"

namespace dfnf {

namespace {

constexpr int kTextPixels = 11;  // the em size of text at scale 1

}  // namespace

Canvas::Canvas(int width, int height, Rgb background) : width_(width), height_(height) {
  if (width < 1 || height < 1) throw Error("canvas: width and height must be positive");
  pixels_.resize(static_cast<size_t>(width) * height * 3);
  for (size_t i = 0; i < pixels_.size(); i += 3) {
    pixels_[i] = background.r;
    pixels_[i + 1] = background.g;
    pixels_[i + 2] = background.b;
  }
}

void Canvas::set(int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  uint8_t* p = &pixels_[(static_cast<size_t>(y) * width_ + x) * 3];
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
}

void Canvas::blend(int x, int y, Rgb c, float alpha) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  uint8_t* p = &pixels_[(static_cast<size_t>(y) * width_ + x) * 3];
  const uint8_t src[3] = {c.r, c.g, c.b};
  for (int k = 0; k < 3; ++k) p[k] = static_cast<uint8_t>(std::lround(p[k] + alpha * (src[k] - p[k])));
}

Rgb Canvas::get(int x, int y) const {
  const uint8_t* p = &pixels_[(static_cast<size_t>(y) * width_ + x) * 3];
  return {p[0], p[1], p[2]};
}

void Canvas::line(double x0, double y0, double x1, double y1, Rgb color, int thickness) {
  const double length = std::max(std::abs(x1 - x0), std::abs(y1 - y0));
  const int steps = std::max(1, static_cast<int>(std::ceil(length)));
  const int half = thickness / 2;
  for (int s = 0; s <= steps; ++s) {
    const double t = static_cast<double>(s) / steps;
    const int x = static_cast<int>(std::lround(x0 + t * (x1 - x0)));
    const int y = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
    for (int dy = -half; dy <= thickness - 1 - half; ++dy)
      for (int dx = -half; dx <= thickness - 1 - half; ++dx) set(x + dx, y + dy, color);
  }
}

void Canvas::fill_rect(int x0, int y0, int x1, int y1, Rgb color) {
  for (int y = std::max(0, y0); y < std::min(height_, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(width_, x1); ++x) set(x, y, color);
}

void Canvas::disc(double cx, double cy, double radius, Rgb color, float alpha) {
  const int x0 = static_cast<int>(std::floor(cx - radius)), x1 = static_cast<int>(std::ceil(cx + radius));
  const int y0 = static_cast<int>(std::floor(cy - radius)), y1 = static_cast<int>(std::ceil(cy + radius));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= radius * radius) blend(x, y, color, alpha);
}

int Canvas::text_width(const std::string& s, int scale) {
  int width = 0;
  for (const GlyphBitmap* g : shape_text(s, kTextPixels * scale)) width += g->advance;
  return width;
}

int Canvas::text(int x, int y, const std::string& s, Rgb color, int scale) {
  int ascender = 0;
  const std::vector<const GlyphBitmap*> glyphs = shape_text(s, kTextPixels * scale, &ascender);
  const int baseline = y + ascender;
  int pen = x;
  for (const GlyphBitmap* g : glyphs) {
    for (int r = 0; r < g->rows; ++r)
      for (int c = 0; c < g->width; ++c)
        if (const uint8_t ink = g->coverage[r * g->width + c])
          blend(pen + g->left + c, baseline - g->top + r, color, ink / 255.0f);
    pen += g->advance;
  }
  return pen - x;
}

void Canvas::save_png(const std::string& path) const {
  write_file_atomically(path, [&](std::ostream& out) {
    auto sink = [](void* context, void* data, int size) {
      static_cast<std::ostream*>(context)->write(static_cast<const char*>(data), size);
    };
    if (!stbi_write_png_to_func(sink, &out, width_, height_, 3, pixels_.data(), width_ * 3))
      throw Error(path + ": PNG encoding failed");
  });
}

}  // namespace dfnf
