#include "render/text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/error.h"

namespace nvh {
namespace {

constexpr int kAtlasWidth = 512;
constexpr int kPadding = 1;  // empty texels around each glyph so linear filtering never bleeds

std::u32string CharacterSet() {
  std::u32string set;
  for (char32_t c = 32; c < 127; ++c) set.push_back(c);
  // Degree, micro, superscripts 2 and 3, plus-minus, middle dot, multiplication sign, Greek
  // letters used in labels, minus, en dash, approx, less/greater-or-equal, replacement char.
  for (char32_t c :
       {0xB0,  0xB5,  0xB2,  0xB3,  0xB1,  0xB7,   0xD7,   0x394,  0x3A9,  0x3B1,  0x3B7,
        0x3C0, 0x3C6, 0x3C9, 0x3BB, 0x3C3, 0x2212, 0x2013, 0x2248, 0x2264, 0x2265, 0xFFFD}) {
    set.push_back(c);
  }
  return set;
}

struct Bitmap {
  char32_t c;
  Glyph glyph;
  std::vector<std::uint8_t> pixels;
};

}  // namespace

const Glyph& GlyphAtlas::Find(char32_t c) const {
  auto it = glyphs.find(c);
  if (it == glyphs.end()) it = glyphs.find(U'?');
  return it->second;
}

struct FontLibrary::Impl {
  FT_Library library = nullptr;
  FT_Face faces[2] = {nullptr, nullptr};
  std::map<int, std::unique_ptr<GlyphAtlas>> atlases;

  GlyphAtlas Build(int face_index, int size, int key);
};

GlyphAtlas FontLibrary::Impl::Build(int face_index, int size, int key) {
  FT_Face face = faces[face_index];
  FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(size));
  std::vector<Bitmap> bitmaps;
  for (char32_t c : CharacterSet()) {
    const FT_UInt index = FT_Get_Char_Index(face, c);
    if (index == 0 && c != U' ') continue;
    if (FT_Load_Glyph(face, index, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) != 0) continue;
    const FT_GlyphSlot slot = face->glyph;
    Bitmap b{c, {}, {}};
    b.glyph.advance = static_cast<float>(slot->advance.x) / 64.0f;
    b.glyph.left = static_cast<float>(slot->bitmap_left);
    b.glyph.top = static_cast<float>(slot->bitmap_top);
    b.glyph.width = static_cast<int>(slot->bitmap.width);
    b.glyph.height = static_cast<int>(slot->bitmap.rows);
    for (int y = 0; y < b.glyph.height; ++y) {
      const unsigned char* row = slot->bitmap.buffer + y * slot->bitmap.pitch;
      b.pixels.insert(b.pixels.end(), row, row + b.glyph.width);
    }
    bitmaps.push_back(std::move(b));
  }
  // Shelf packing in character-set order: deterministic placement.
  GlyphAtlas atlas;
  atlas.key = key;
  atlas.width = kAtlasWidth;
  int x = kPadding, y = kPadding, shelf = 0;
  std::vector<std::pair<int, int>> origin;
  for (const Bitmap& b : bitmaps) {
    if (x + b.glyph.width + kPadding > kAtlasWidth) {
      x = kPadding;
      y += shelf + kPadding;
      shelf = 0;
    }
    origin.emplace_back(x, y);
    x += b.glyph.width + kPadding;
    shelf = std::max(shelf, b.glyph.height);
  }
  atlas.height = y + shelf + kPadding;
  atlas.coverage.assign(static_cast<size_t>(atlas.width) * atlas.height, 0);
  for (size_t i = 0; i < bitmaps.size(); ++i) {
    Bitmap& b = bitmaps[i];
    const auto [ox, oy] = origin[i];
    for (int r = 0; r < b.glyph.height; ++r) {
      std::copy_n(b.pixels.begin() + static_cast<std::ptrdiff_t>(r) * b.glyph.width, b.glyph.width,
                  atlas.coverage.begin() + static_cast<std::ptrdiff_t>(oy + r) * atlas.width + ox);
    }
    b.glyph.u0 = static_cast<float>(ox) / atlas.width;
    b.glyph.v0 = static_cast<float>(oy) / atlas.height;
    b.glyph.u1 = static_cast<float>(ox + b.glyph.width) / atlas.width;
    b.glyph.v1 = static_cast<float>(oy + b.glyph.height) / atlas.height;
    atlas.glyphs[b.c] = b.glyph;
  }
  atlas.ascender = static_cast<float>(face->size->metrics.ascender) / 64.0f;
  atlas.descender = static_cast<float>(face->size->metrics.descender) / 64.0f;
  return atlas;
}

FontLibrary::FontLibrary(const std::string& font_dir) : impl_(std::make_unique<Impl>()) {
  if (FT_Init_FreeType(&impl_->library) != 0) throw InputError("FreeType", "initialisation failed");
  const char* const* files = kDejaVuFiles;
  for (int i = 0; i < 2; ++i) {
    const std::string path = (std::filesystem::path(font_dir) / files[i]).string();
    if (FT_New_Face(impl_->library, path.c_str(), 0, &impl_->faces[i]) != 0) {
      for (FT_Face f : impl_->faces) {
        if (f != nullptr) FT_Done_Face(f);
      }
      FT_Done_FreeType(impl_->library);
      throw InputError(path, "font missing or unreadable (Debian package fonts-dejavu-core)");
    }
  }
}

FontLibrary::~FontLibrary() {
  for (FT_Face f : impl_->faces) FT_Done_Face(f);
  FT_Done_FreeType(impl_->library);
}

const GlyphAtlas& FontLibrary::Atlas(bool bold, float size_px) {
  const int size = std::clamp(static_cast<int>(std::lround(size_px)), 6, 96);
  const int key = size * 2 + (bold ? 1 : 0);
  auto& slot = impl_->atlases[key];
  if (!slot) slot = std::make_unique<GlyphAtlas>(impl_->Build(bold ? 1 : 0, size, key));
  return *slot;
}

float FontLibrary::TextWidth(std::string_view utf8, bool bold, float size_px) {
  const GlyphAtlas& atlas = Atlas(bold, size_px);
  float width = 0;
  for (char32_t c : DecodeUtf8(utf8)) width += atlas.Find(c).advance;
  return width;
}

std::u32string DecodeUtf8(std::string_view s) {
  std::u32string out;
  for (size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    int extra = b < 0x80 ? 0 : (b >> 5) == 6 ? 1 : (b >> 4) == 14 ? 2 : (b >> 3) == 30 ? 3 : -1;
    if (extra < 0 || i + static_cast<size_t>(extra) >= s.size()) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    char32_t c = extra == 0 ? b : b & (0x3F >> extra);
    bool ok = true;
    for (int k = 1; k <= extra; ++k) {
      const auto cont = static_cast<unsigned char>(s[i + static_cast<size_t>(k)]);
      if ((cont >> 6) != 2) ok = false;
      c = (c << 6) | (cont & 0x3F);
    }
    out.push_back(ok ? c : 0xFFFD);
    i += ok ? static_cast<size_t>(extra) + 1 : 1;
  }
  return out;
}

}  // namespace nvh
