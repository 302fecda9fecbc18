#include "core/png.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"

namespace nvh {
namespace render_png_test {

std::filesystem::path OutputDir() {
  const std::filesystem::path dir = std::filesystem::path(NVH_TEST_OUTPUT_DIR) / "png";
  std::filesystem::create_directories(dir);
  return dir;
}

Image Gradient(int w, int h) {
  Image img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.Pixel(x, y);
      p[0] = static_cast<std::uint8_t>(x * 7);
      p[1] = static_cast<std::uint8_t>(y * 11);
      p[2] = static_cast<std::uint8_t>((x ^ y) * 3);
      p[3] = static_cast<std::uint8_t>(255 - x);
    }
  }
  return img;
}

TEST(Png, RoundTripKeepsEveryByte) {
  const Image img = Gradient(37, 23);
  const auto path = OutputDir() / "round_trip.png";
  WritePng(img, path);
  const Image back = ReadPng(path);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 23);
  EXPECT_EQ(back.rgba, img.rgba);
}

TEST(Png, EncodingIsDeterministicAndHasNoTimeChunk) {
  const Image img = Gradient(16, 16);
  const auto a = EncodePng(img);
  const auto b = EncodePng(img);
  EXPECT_EQ(a, b);
  const std::string text(a.begin(), a.end());
  EXPECT_EQ(text.find("tIME"), std::string::npos);
  EXPECT_EQ(text.find("tEXt"), std::string::npos);
}

TEST(Png, CorruptFileNamesThePath) {
  const auto path = OutputDir() / "corrupt.png";
  {
    // A valid signature and header followed by garbage: the decoder must fail, not crash.
    const auto good = EncodePng(Gradient(8, 8));
    std::ofstream f(path, std::ios::binary);
    f.write(reinterpret_cast<const char*>(good.data()), 40);
    f << "this is not zlib data at all";
  }
  try {
    ReadPng(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  const auto text_path = OutputDir() / "text.png";
  std::ofstream(text_path) << "hello";
  EXPECT_THROW(ReadPng(text_path), InputError);
  EXPECT_THROW(ReadPng(OutputDir() / "missing.png"), InputError);
}

TEST(Png, EmptyImageIsRejected) {
  EXPECT_THROW(EncodePng(Image()), InputError);
  EXPECT_THROW(WritePng(Gradient(4, 4), OutputDir() / "no_such_dir" / "x.png"), InputError);
}

}  // namespace render_png_test
}  // namespace nvh
