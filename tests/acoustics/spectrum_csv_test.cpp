// Spectrum CSV reading: accepted layouts, and errors that name the file and line.
#include "acoustics/spectrum_csv.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "core/error.h"

namespace nvh {
namespace acoustics_spectrum_csv_test {

const std::string kData = std::string(NVH_TEST_DATA_DIR) + "/acoustics/";

Spectrum Parse(const std::string& text, SpectrumCsvOptions options = {}) {
  std::istringstream in(text);
  return ParseSpectrumCsv(in, "mem.csv", options);
}

// The InputError's `where` (file:line) and message of parsing `text`.
std::pair<std::string, std::string> ErrorOf(const std::string& text) {
  try {
    Parse(text);
  } catch (const InputError& e) {
    return {e.where(), e.problem()};
  }
  return {"no error", ""};
}

TEST(SpectrumCsv, ReadsHeaderCommentsBlankLinesAndCrLf) {
  const Spectrum s = ReadSpectrumCsv(kData + "psd_header.csv");
  ASSERT_EQ(s.frequency_hz.size(), 4u);
  EXPECT_EQ(s.frequency_hz[0], 1.0);
  EXPECT_EQ(s.value[1], 0.5);
  EXPECT_EQ(s.value[2], 1e-3);
  EXPECT_EQ(s.value[3], 0.25);
  EXPECT_EQ(s.line[0], 4);  // after a comment, the header and a blank line
  EXPECT_EQ(s.line[3], 7);
}

TEST(SpectrumCsv, ReadsWhitespaceSeparatedRows) {
  const Spectrum s = ReadSpectrumCsv(kData + "lines_whitespace.txt");
  ASSERT_EQ(s.frequency_hz.size(), 3u);
  EXPECT_EQ(s.frequency_hz[1], 20.0);
  EXPECT_EQ(s.value[2], 0.3);
}

TEST(SpectrumCsv, ErrorsNameFileAndLine) {
  EXPECT_EQ(ErrorOf("f,v\n1,2\n2,abc\n").first, "mem.csv:3");
  EXPECT_NE(ErrorOf("f,v\n1,2\n2,abc\n").second.find("'abc' is not a number"), std::string::npos);
  EXPECT_EQ(ErrorOf("1,2\nx,3\n").first, "mem.csv:2");  // only the first row may be a header
  EXPECT_EQ(ErrorOf("1,2\n# c\n3,1\n2,1\n").first, "mem.csv:4");
  EXPECT_NE(ErrorOf("1,2\n3,1\n2,1\n").second.find("strictly increasing"), std::string::npos);
  EXPECT_EQ(ErrorOf("1,2\n2,-1\n").first, "mem.csv:2");
  EXPECT_NE(ErrorOf("1,2\n2,-1\n").second.find("negative"), std::string::npos);
  EXPECT_EQ(ErrorOf("-1,2\n").first, "mem.csv:1");
  EXPECT_EQ(ErrorOf("1,nan\n").first, "mem.csv:1");
  EXPECT_NE(ErrorOf("1,nan\n").second.find("finite"), std::string::npos);
  EXPECT_EQ(ErrorOf("1,2\n2,inf\n").first, "mem.csv:2");
  EXPECT_EQ(ErrorOf("1,2\n2,1,7\n").first, "mem.csv:2");
  EXPECT_EQ(ErrorOf("1,2\n2\n").first, "mem.csv:2");
  EXPECT_EQ(ErrorOf("1,2\n2,\n").first, "mem.csv:2");
}

TEST(SpectrumCsv, EmptyFileIsAnError) {
  EXPECT_EQ(ErrorOf("").first, "mem.csv");
  EXPECT_EQ(ErrorOf("# only a comment\n\nfrequency,value\n").first, "mem.csv");
  EXPECT_NE(ErrorOf("").second.find("no data rows"), std::string::npos);
}

TEST(SpectrumCsv, FileErrorsNameThePath) {
  const std::string bad = kData + "bad_repeated_frequency.csv";
  try {
    ReadSpectrumCsv(bad);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), bad + ":4");
  }
  EXPECT_THROW(ReadSpectrumCsv(kData + "does_not_exist.csv"), InputError);
  EXPECT_THROW(ReadSpectrumCsv(kData), InputError);  // a directory
}

TEST(SpectrumCsv, SkipsAByteOrderMark) {
  const Spectrum s = Parse(
      "\xEF\xBB\xBF"
      "frequency,value\n1,2\n");
  ASSERT_EQ(s.value.size(), 1u);
  EXPECT_EQ(s.line[0], 2);
}

TEST(SpectrumCsv, NegativeValuesWhenAllowed) {
  SpectrumCsvOptions options;
  options.allow_negative_values = true;
  EXPECT_EQ(Parse("1,-2\n", options).value[0], -2.0);
}

}  // namespace acoustics_spectrum_csv_test
}  // namespace nvh
