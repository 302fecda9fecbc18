// Glyph atlases rasterised with FreeType from DejaVu Sans (regular and bold). One atlas per
// (face, pixel size), holding a fixed character set (ASCII plus the signs engineering labels
// need: degree, micro, Greek letters, superscripts, minus, plus-minus...), so glyph placement, and
// therefore every rendered pixel, never depends on what was drawn before. No FreeType or GL
// types here; the renderer uploads each atlas's pixels as a texture.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace nvh {

struct Glyph {
  float advance = 0;          // pen advance, pixels
  float left = 0, top = 0;    // bitmap offset from the pen position (top: above the baseline)
  int width = 0, height = 0;  // bitmap size, pixels
  float u0 = 0, v0 = 0, u1 = 0, v1 = 0;  // atlas texture coordinates
};

struct GlyphAtlas {
  int key = 0;                         // unique per (face, size): the renderer's texture cache key
  int width = 0, height = 0;           // texture size, pixels
  std::vector<std::uint8_t> coverage;  // width * height, row 0 at v = 0
  std::map<char32_t, Glyph> glyphs;
  float ascender = 0, descender = 0;  // pixels above / below (negative) the baseline

  // The glyph for `c`, or '?' when the atlas does not hold it.
  const Glyph& Find(char32_t c) const;
};

// Debian's fonts-dejavu-core, and the two faces every figure uses.
inline constexpr char kDejaVuDir[] = "/usr/share/fonts/truetype/dejavu";
inline constexpr const char* kDejaVuFiles[2] = {"DejaVuSans.ttf", "DejaVuSans-Bold.ttf"};

class FontLibrary {
 public:
  // Loads DejaVu Sans and DejaVu Sans Bold from `font_dir`. Throws InputError when missing.
  explicit FontLibrary(const std::string& font_dir = kDejaVuDir);
  ~FontLibrary();
  FontLibrary(const FontLibrary&) = delete;
  FontLibrary& operator=(const FontLibrary&) = delete;

  // The atlas for a face at a pixel size (rounded, clamped to 6..96), built on first request.
  const GlyphAtlas& Atlas(bool bold, float size_px);

  // Width in pixels of a UTF-8 string set in that face and size.
  float TextWidth(std::string_view utf8, bool bold, float size_px);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Decodes UTF-8; malformed bytes become U+FFFD.
std::u32string DecodeUtf8(std::string_view utf8);

}  // namespace nvh
