#pragma once
/// \file
/// A small RGB raster for the pictures dfnf writes (loss curves, renders): lines, filled
/// rectangles, discs, and text from a real font (FreeType), saved as PNG (stb_image_write)
/// atomically.
#include <cstdint>
#include <string>
#include <vector>

namespace dfnf {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
};

class Canvas {
 public:
  Canvas(int width, int height, Rgb background = {255, 255, 255});

  int width() const { return width_; }
  int height() const { return height_; }
  void set(int x, int y, Rgb color);
  /// Blends `color` over the pixel with opacity `alpha` in [0, 1].
  void blend(int x, int y, Rgb color, float alpha);
  Rgb get(int x, int y) const;

  void line(double x0, double y0, double x1, double y1, Rgb color, int thickness = 1);
  void fill_rect(int x0, int y0, int x1, int y1, Rgb color);
  void disc(double cx, double cy, double radius, Rgb color, float alpha = 1.0f);
  /// UTF-8 text with its top-left corner at (x, y), drawn anti-aliased from a real font
  /// (render/font.h) at 11 × `scale` pixels. Returns the width drawn, in pixels. Throws
  /// dfnf::Error when no font can be opened or the text is not UTF-8.
  int text(int x, int y, const std::string& s, Rgb color, int scale = 1);
  static int text_width(const std::string& s, int scale = 1);

  /// Throws dfnf::Error naming the file if it cannot be written.
  void save_png(const std::string& path) const;

 private:
  int width_, height_;
  std::vector<uint8_t> pixels_;  // RGB, row-major, top row first
};

}  // namespace dfnf
