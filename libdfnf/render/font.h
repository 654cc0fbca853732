#pragma once
/// \file
/// Text for the pictures, drawn from a real font through FreeType: DejaVu Sans (Debian's
/// fonts-dejavu-core), or the TrueType/OpenType file that $DFNF_FONT names. The strings are
/// UTF-8, so labels such as "σ̂", "×" and "°" draw as they read; a character the font lacks
/// draws as the font's own missing-glyph box, never as nothing.
#include <cstdint>
#include <string>
#include <vector>

namespace dfnf {

/// One rendered glyph: an 8-bit coverage bitmap and where it sits relative to the pen on the
/// baseline.
struct GlyphBitmap {
  int width = 0, rows = 0;
  int left = 0, top = 0;  ///< bitmap's left edge right of the pen; its top row above the baseline
  int advance = 0;        ///< pixels to the next pen position
  std::vector<uint8_t> coverage;  ///< rows × width, top row first
};

/// The default font file: $DFNF_FONT when set, else DejaVu Sans under /usr/share/fonts.
std::string default_font_path();

/// The glyphs of UTF-8 `text` at a pixel height of `pixels` (the em size), and the
/// ascender (pixels above the baseline) into `ascender` when given. Glyphs are cached and
/// the call is safe from several threads. Throws dfnf::Error naming the font file when it
/// cannot be opened, and for text that is not UTF-8.
std::vector<const GlyphBitmap*> shape_text(const std::string& text, int pixels, int* ascender = nullptr);

}  // namespace dfnf
