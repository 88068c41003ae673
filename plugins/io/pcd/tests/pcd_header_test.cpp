#include <sstream>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "pnlidar/io/pcd_header.h"

namespace pnlidar::pcd {
namespace {

using ::testing::HasSubstr;

PcdHeader parse(const std::string& text) {
  std::istringstream in(text);
  return parse_pcd_header(in, "scan.pcd");
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

const std::string kGood =
    "# .PCD v0.7 - Point Cloud Data file format\n"
    "VERSION 0.7\n"
    "FIELDS x y z intensity ring\n"
    "SIZE 4 4 4 1 2\n"
    "TYPE F F F U U\n"
    "COUNT 1 1 1 1 1\n"
    "WIDTH 3\n"
    "HEIGHT 2\n"
    "VIEWPOINT 0 0 0 1 0 0 0\n"
    "POINTS 6\n"
    "DATA binary\n";

TEST(PcdHeader, ReadsFieldsSizesTypesAndCounts) {
  PcdHeader h = parse(kGood);
  ASSERT_EQ(h.fields.size(), 5u);
  EXPECT_EQ(h.fields[3].name, "intensity");
  EXPECT_EQ(h.fields[3].size, 1);
  EXPECT_EQ(h.fields[3].type, 'U');
  EXPECT_EQ(h.points, 6u);
  EXPECT_EQ(h.data, "binary");
  EXPECT_EQ(h.data_line, 11);
  EXPECT_NE(h.find("ring"), nullptr);
  EXPECT_EQ(h.find("time"), nullptr);
}

TEST(PcdHeader, OlderFilesWithoutCountOrHeightAreFine) {
  PcdHeader h = parse("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 2\nDATA ascii\n");
  EXPECT_EQ(h.width, 2u);
  EXPECT_EQ(h.height, 1u);
}

TEST(PcdHeader, NamesTheLineOfAMismatchedSize) {
  std::string bad = kGood;
  bad.replace(bad.find("SIZE 4 4 4 1 2"), 14, "SIZE 4 4 4 1");
  EXPECT_THAT(error_of(bad), HasSubstr("scan.pcd:4: SIZE has 4 values but FIELDS names 5"));
}

TEST(PcdHeader, RejectsAnUnknownEntryAtItsLine) {
  std::string bad = kGood;
  bad.replace(bad.find("WIDTH 3"), 7, "WIDHT 3");
  EXPECT_THAT(error_of(bad), HasSubstr("scan.pcd:7: unknown header entry 'WIDHT'"));
}

// Found by fuzzing: PCL acts on every header line it reads, and allocated 19.5 GB for a
// second POINTS line that the last-one-wins reading here never checked.
TEST(PcdHeader, RejectsAnEntryGivenTwice) {
  std::string points = kGood;
  points.replace(points.find("DATA binary"), 11, "POINTS 888888840\nDATA binary");
  EXPECT_THAT(error_of(points), HasSubstr("scan.pcd:11: POINTS appears twice (first at line 10)"));
  std::string columns = kGood;
  columns.replace(columns.find("SIZE"), 4, "COLUMNS x y z intensity ring\nSIZE");
  EXPECT_THAT(error_of(columns), HasSubstr("scan.pcd:4: FIELDS appears twice (first at line 3)"));
  std::string versions = kGood;
  versions.replace(versions.find("FIELDS"), 6, "VERSION .7\nFIELDS");
  EXPECT_THAT(error_of(versions), HasSubstr("(no error)"));
}

TEST(PcdHeader, RejectsPointsThatDisagreeWithWidthTimesHeight) {
  std::string bad = kGood;
  bad.replace(bad.find("POINTS 6"), 8, "POINTS 7");
  EXPECT_THAT(error_of(bad), HasSubstr("scan.pcd:11: WIDTH 3 x HEIGHT 2 is not POINTS 7"));
}

TEST(PcdHeader, RejectsBadNumbersTypesAndData) {
  std::string bad = kGood;
  bad.replace(bad.find("POINTS 6"), 8, "POINTS six");
  EXPECT_THAT(error_of(bad), HasSubstr("scan.pcd:10: POINTS must be a non-negative integer, not 'six'"));
  bad = kGood;
  bad.replace(bad.find("TYPE F F F U U"), 14, "TYPE F F F U Q");
  EXPECT_THAT(error_of(bad), HasSubstr("scan.pcd:5: TYPE 'Q' is not F, I or U"));
  bad = kGood;
  bad.replace(bad.find("DATA binary"), 11, "DATA zip");
  EXPECT_THAT(error_of(bad), HasSubstr("scan.pcd:11: DATA must be ascii, binary or binary_compressed"));
}

TEST(PcdHeader, NeedsXYZ) {
  EXPECT_THAT(error_of("FIELDS x y\nSIZE 4 4\nTYPE F F\nPOINTS 1\nDATA ascii\n"),
              HasSubstr("scan.pcd:5: no 'z' field"));
}

TEST(PcdHeader, RejectsFilesThatAreNotPcd) {
  EXPECT_THAT(error_of(""), HasSubstr("scan.pcd: the file is empty"));
  EXPECT_THAT(error_of("FIELDS x y z\nSIZE 4 4 4\n"), HasSubstr("the header ends without a DATA line"));
  EXPECT_THAT(error_of(std::string("\x7f" "ELF\x02\x01\x01\0\n", 9)), HasSubstr("scan.pcd:1: binary bytes in the header"));
  EXPECT_THAT(error_of("PNG image\n"), HasSubstr("scan.pcd:1: unknown header entry 'PNG'"));
}

}  // namespace
}  // namespace pnlidar::pcd
