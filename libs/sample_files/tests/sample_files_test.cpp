// The LIBSVM sample files and their sidecars: exact text, bit-exact round trips, sparse lines,
// and every bad line or sidecar refused with its file and line.

#include "pnlidar/learning/sample_files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cfloat>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace pnlidar::sample_files {
namespace {

const Sidecar kThree{"test/1:a,b,c", 3};

std::string error_of(const std::string& text, const Sidecar& about = kThree) {
  try {
    parse_rows(text, about, "s.libsvm");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(SampleFiles, WritesEveryDimensionAsPercentNineG) {
  std::string out;
  append_row(out, 1, std::vector<float>{0.5f, -2.0f, 1.0f / 3.0f});
  append_row(out, -1, std::vector<float>{0.0f, 1e-7f, 123456789.0f});
  EXPECT_EQ(out, "+1 1:0.5 2:-2 3:0.333333343\n-1 1:0 2:1.00000001e-07 3:123456792\n");
  for (float v : {3.14159274f, -1e30f, 7.0f, 0.1f}) {
    char expected[64];
    std::snprintf(expected, sizeof expected, "%.9g", double(v));
    std::string line;
    append_row(line, 1, std::span<const float>(&v, 1));
    EXPECT_EQ(line, std::string("+1 1:") + expected + "\n");
  }
}

TEST(SampleFiles, ReadsBackBitForBit) {
  SampleTable t;
  t.about = {"test/1:x", 4};
  t.values = {1.0f / 3.0f, FLT_MIN / 8, -FLT_MAX, -0.0f, 1e-30f, 2.5f, 16777217.0f, 0.1f};
  t.labels = {1, -1};
  const SampleTable back = parse_rows(rows_text(t), t.about, "t");
  ASSERT_EQ(back.rows(), 2u);
  EXPECT_EQ(back.labels, t.labels);
  ASSERT_EQ(back.values.size(), t.values.size());
  EXPECT_EQ(0, std::memcmp(back.values.data(), t.values.data(), t.values.size() * sizeof(float)));
  const Sidecar about = parse_sidecar(sidecar_text(t.about), "t.json");
  EXPECT_EQ(about.signature, "test/1:x");
  EXPECT_EQ(about.dimension, 4u);
}

TEST(SampleFiles, ReadsSparseLinesLabelsWithoutPlusAndSkipsBlankLines) {
  // The last line is a label alone: a row of zeros, with no newline after it.
  const SampleTable t = parse_rows("1 2:3.5\r\n\n   \n-1 1:+2 3:-1e2\n+1", kThree, "t");
  ASSERT_EQ(t.rows(), 3u);
  EXPECT_EQ(t.labels, (std::vector<std::int8_t>{1, -1, 1}));
  EXPECT_EQ(t.values, (std::vector<float>{0, 3.5f, 0, 2, 0, -100, 0, 0, 0}));
}

TEST(SampleFiles, NamesTheFileAndLineOfABadRow) {
  EXPECT_EQ(error_of("+1 1:1\n\n-1 4:2\n"), "s.libsvm:3: feature index 4 is outside 1..3 (the sidecar's dimension)");
  EXPECT_EQ(error_of("2 1:1\n"), "s.libsvm:1: label '2' is not +1 or -1");
  EXPECT_EQ(error_of("+1 0:1\n"), "s.libsvm:1: feature index 0 is outside 1..3 (the sidecar's dimension)");
  EXPECT_EQ(error_of("+1 2:1 1:1\n"), "s.libsvm:1: feature indices must increase (1 after 2)");
  EXPECT_EQ(error_of("+1 2:1 2:1\n"), "s.libsvm:1: feature indices must increase (2 after 2)");
  EXPECT_EQ(error_of("+1 1:nan\n"), "s.libsvm:1: value 'nan' of feature 1 is not a finite number");
  EXPECT_EQ(error_of("+1 1:1e99\n"), "s.libsvm:1: value '1e99' of feature 1 is not a finite number");
  EXPECT_EQ(error_of("+1 1:2x\n"), "s.libsvm:1: value '2x' of feature 1 is not a finite number");
  EXPECT_EQ(error_of("-1 1:1 0.5\n"), "s.libsvm:1: '0.5' is not index:value");
  EXPECT_EQ(error_of("-1 1:\n"), "s.libsvm:1: '1:' is not index:value");
  EXPECT_EQ(error_of("-1 a:1\n"), "s.libsvm:1: 'a:1' is not index:value");
}

TEST(SampleFiles, RefusesABadSidecar) {
  auto error = [](const std::string& text) {
    try {
      parse_sidecar(text, "s.libsvm.json");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("{\"signature\": \"x\", ").find("s.libsvm.json: not a JSON sidecar"), std::string::npos);
  // Found by fuzzing: a number too large for a double is JSON's out_of_range, not a parse error.
  EXPECT_NE(error("{\"signature\": \"x\", \"dimension\": 1e399}").find("s.libsvm.json: not a JSON sidecar"),
            std::string::npos);
  EXPECT_EQ(error("{\"dimension\": 3}"),
            "s.libsvm.json: the sidecar needs a non-empty string \"signature\" (the feature set of the rows)");
  EXPECT_EQ(error("{\"signature\": \"x\"}"), "s.libsvm.json: the sidecar needs a positive integer \"dimension\"");
  EXPECT_EQ(error("{\"signature\": \"x\", \"dimension\": 0}"),
            "s.libsvm.json: the sidecar needs a positive integer \"dimension\"");
  EXPECT_EQ(error("{\"signature\": \"x\", \"dimension\": \"3\"}"),
            "s.libsvm.json: the sidecar needs a positive integer \"dimension\"");
  EXPECT_NE(error("{\"signature\": \"\", \"dimension\": 3}").find("non-empty"), std::string::npos);
  EXPECT_EQ(error("[1, 2]"),
            "s.libsvm.json: the sidecar needs a non-empty string \"signature\" (the feature set of the rows)");
}

TEST(SampleFiles, ReadsAFileWithItsSidecarAndNamesAMissingOrBadOne) {
  const auto dir = std::filesystem::temp_directory_path() / ("pnlidar-sample-files-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "s.libsvm";
  auto read_error = [&] {
    try {
      read(file);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::ofstream(file) << "+1 1:1 2:2 3:3\n-1 1:4 2:5 3:6\n";
  EXPECT_EQ(read_error(),
            (dir / "s.libsvm.json").string() + ": cannot open the sidecar (it says which features the rows are)");
  std::ofstream(sidecar_path(file)) << R"({"signature": "test/1:a,b,c"})";
  EXPECT_EQ(read_error(), (dir / "s.libsvm.json").string() + ": the sidecar needs a positive integer \"dimension\"");
  std::ofstream(sidecar_path(file)) << sidecar_text(kThree);
  const SampleTable t = read(file);
  EXPECT_EQ(t.about.signature, kThree.signature);
  EXPECT_EQ(t.values, (std::vector<float>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(sidecar_path(file).filename(), "s.libsvm.json");
  // A bad row is named by the file's full path and its line.
  std::ofstream(file) << "+1 1:1 2:2 3:3\n-1 1:4 4:5\n";
  EXPECT_EQ(read_error(), file.string() + ":2: feature index 4 is outside 1..3 (the sidecar's dimension)");
  std::filesystem::remove(file);
  EXPECT_EQ(read_error(), file.string() + ": cannot open the sample file");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pnlidar::sample_files
