// FreeType lives in this translation unit alone.
#include "render/font.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

#include "core/error.h"

namespace dfnf {

namespace {

// The code points of UTF-8 `text`; throws for a malformed sequence.
std::vector<char32_t> decode_utf8(const std::string& text) {
  std::vector<char32_t> out;
  for (size_t i = 0; i < text.size();) {
    const auto byte = static_cast<unsigned char>(text[i]);
    int extra = 0;
    if (byte >= 0x80) {
      if ((byte >> 5) == 0x6) extra = 1;
      else if ((byte >> 4) == 0xE) extra = 2;
      else if ((byte >> 3) == 0x1E) extra = 3;
      else throw Error("text: '" + text + "' is not UTF-8");
    }
    if (i + static_cast<size_t>(extra) >= text.size()) throw Error("text: '" + text + "' is not UTF-8");
    char32_t code = extra == 0 ? byte : byte & (0x3F >> extra);
    for (int k = 1; k <= extra; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      if ((next >> 6) != 0x2) throw Error("text: '" + text + "' is not UTF-8");
      code = (code << 6) | (next & 0x3F);
    }
    out.push_back(code);
    i += static_cast<size_t>(extra) + 1;
  }
  return out;
}

class Font {
 public:
  explicit Font(const std::string& path) : path_(path) {
    if (FT_Init_FreeType(&library_) != 0) throw Error("font: FreeType could not start");
    if (FT_New_Face(library_, path.c_str(), 0, &face_) != 0) {
      FT_Done_FreeType(library_);
      throw Error("font: cannot open " + path + " (install fonts-dejavu-core, or set DFNF_FONT to a TrueType file)");
    }
  }
  ~Font() {
    FT_Done_Face(face_);
    FT_Done_FreeType(library_);
  }
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  // Called with mutex_ held.
  const GlyphBitmap& glyph(char32_t code, int pixels) {
    const auto key = std::make_pair(pixels, code);
    if (const auto found = cache_.find(key); found != cache_.end()) return found->second;
    select_size(pixels);
    GlyphBitmap g;
    if (FT_Load_Char(face_, code, FT_LOAD_RENDER) == 0) {
      const FT_GlyphSlot slot = face_->glyph;
      g.width = static_cast<int>(slot->bitmap.width);
      g.rows = static_cast<int>(slot->bitmap.rows);
      g.left = slot->bitmap_left;
      g.top = slot->bitmap_top;
      g.advance = static_cast<int>(slot->advance.x >> 6);
      g.coverage.resize(static_cast<size_t>(g.width) * g.rows);
      for (int r = 0; r < g.rows; ++r)
        for (int c = 0; c < g.width; ++c) g.coverage[r * g.width + c] = slot->bitmap.buffer[r * slot->bitmap.pitch + c];
    }
    return cache_.emplace(key, std::move(g)).first->second;
  }
  int ascender(int pixels) {
    select_size(pixels);
    return static_cast<int>(face_->size->metrics.ascender >> 6);
  }
  std::mutex mutex_;

 private:
  void select_size(int pixels) {
    if (pixels == size_) return;
    if (FT_Set_Pixel_Sizes(face_, 0, static_cast<FT_UInt>(pixels)) != 0)
      throw Error("font: " + path_ + " has no size of " + std::to_string(pixels) + " pixels");
    size_ = pixels;
  }
  std::string path_;
  FT_Library library_ = nullptr;
  FT_Face face_ = nullptr;
  int size_ = 0;
  std::map<std::pair<int, char32_t>, GlyphBitmap> cache_;
};

Font& default_font() {
  static Font font(default_font_path());
  return font;
}

}  // namespace

std::string default_font_path() {
  if (const char* env = std::getenv("DFNF_FONT"); env && *env) return env;
  return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
}

std::vector<const GlyphBitmap*> shape_text(const std::string& text, int pixels, int* ascender) {
  if (pixels < 1) throw Error("text: a size of " + std::to_string(pixels) + " pixels");
  const std::vector<char32_t> codes = decode_utf8(text);
  Font& font = default_font();
  const std::lock_guard<std::mutex> lock(font.mutex_);
  if (ascender) *ascender = font.ascender(pixels);
  std::vector<const GlyphBitmap*> glyphs;
  for (char32_t code : codes) glyphs.push_back(&font.glyph(code, pixels));
  return glyphs;
}

}  // namespace dfnf
