// Reading back what a killed learner left: torn last lines of the sample and origins files, the two
// cut to the same rows, the last frame dropped whole when its write was cut short, and a bad line
// elsewhere still refused with its file and line. Plus the origins format itself.

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "pnlidar/learning/sample_files.h"

namespace pnlidar::sample_files {
namespace {

namespace fs = std::filesystem;

const Sidecar kTwo{"test/1:a,b", 2};

// Rows of frames 3 (two rows), 5 (two) and 8 (one), as the learner writes them.
struct Files {
  fs::path dir, samples, origins;
  std::string rows, lines;

  Files() {
    static int count = 0;
    dir = fs::temp_directory_path() /
          ("pnlidar-recorded-" + std::to_string(::getpid()) + "-" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name() + "-" + std::to_string(count++));
    fs::create_directories(dir);
    samples = dir / "learner.libsvm";
    origins = origins_path(samples);
    std::ofstream(sidecar_path(samples)) << sidecar_text(kTwo);
    lines = origins_header();
    const std::int64_t frames[] = {3, 3, 5, 5, 8};
    for (int k = 0; k < 5; ++k) {
      append_row(rows, k % 2 ? -1 : 1, std::vector<float>{float(frames[k]), float(k) + 0.25f});
      append_origin(lines, {frames[k], k < 2 ? "initial" : "positive", std::uint64_t(frames[k]), k, -1, "truth"});
    }
  }
  ~Files() { fs::remove_all(dir); }
  // Writes the two files, each cut to its first `rows_bytes` / `origins_bytes` (npos: whole).
  Recorded read(std::size_t rows_bytes = std::string::npos, std::size_t origins_bytes = std::string::npos) const {
    std::ofstream(samples, std::ios::binary) << rows.substr(0, rows_bytes);
    std::ofstream(origins, std::ios::binary) << lines.substr(0, origins_bytes);
    return read_recorded(samples);
  }
  // Byte offset of the end of line `n` (1-based) of `text`.
  static std::size_t line_end(const std::string& text, int n) {
    std::size_t at = 0;
    for (int i = 0; i < n; ++i) at = text.find('\n', at) + 1;
    return at;
  }
};

std::string all(const std::vector<std::string>& warnings) {
  std::string out;
  for (const auto& w : warnings) out += w + "\n";
  return out;
}

TEST(OriginsFile, WritesAHeaderAndOneLinePerRowAndReadsThemBack) {
  std::string text = origins_header();
  append_origin(text, {12, "positive", 10, 4, 77, "p, from tracks", 61.3f});
  append_origin(text, {-1, "file", 0, -1, -1, "file"});
  EXPECT_EQ(text,
            "frame,port,sequence,cluster,track,evidence,expert\n12,positive,10,4,77,61.3,p, from tracks\n"
            "-1,file,0,-1,-1,0,file\n");
  const auto back = parse_origins(text, "o.csv");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].frame, 12);
  EXPECT_EQ(back[0].port, "positive");
  EXPECT_EQ(back[0].sequence, 10u);
  EXPECT_EQ(back[0].cluster, 4);
  EXPECT_EQ(back[0].track, 77);
  EXPECT_EQ(back[0].expert, "p, from tracks");  // the last column may hold commas
  EXPECT_EQ(back[0].evidence, 61.3f);             // bit for bit
  EXPECT_EQ(back[1].frame, -1);
  EXPECT_EQ(back[1].evidence, 0.0f);
  EXPECT_EQ(origins_path("/x/learner.libsvm"), fs::path("/x/learner.origins.csv"));
  EXPECT_TRUE(parse_origins("", "o.csv").empty());
  std::string bad;
  EXPECT_THROW(append_origin(bad, {1, "a,b", 0, -1, -1, "x"}), std::runtime_error);
  EXPECT_THROW(append_origin(bad, {1, "p", 0, -1, -1, "x\ny"}), std::runtime_error);
  EXPECT_THROW(append_origin(bad, {1, "p", 0, -1, -1, "x", -1.0f}), std::runtime_error);
}

TEST(OriginsFile, ReadsFilesOfEarlierVersionsWithoutTheEvidenceColumn) {
  const auto back =
      parse_origins("frame,port,sequence,cluster,track,expert\n12,positive,10,4,77,p, from tracks\n", "o.csv");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].track, 77);
  EXPECT_EQ(back[0].evidence, 0.0f);
  EXPECT_EQ(back[0].expert, "p, from tracks");
}

TEST(OriginsFile, NamesTheFileAndLineOfABadLine) {
  auto error = [](const std::string& text) {
    try {
      parse_origins(text, "o.csv");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("frame,port\n"),
            "o.csv:1: expected the header 'frame,port,sequence,cluster,track,evidence,expert', found 'frame,port'");
  const std::string h = origins_header();
  EXPECT_EQ(error(h + "1,p,1,0,-1,0,t\n1,p,1,0\n"),
            "o.csv:3: has 4 of the 7 columns (frame,port,sequence,cluster,track,evidence,expert)");
  EXPECT_EQ(error(h + "x,p,1,0,-1,0,t\n"), "o.csv:2: frame 'x' is not an integer of at least -1");
  EXPECT_EQ(error(h + "1,p,-3,0,-1,0,t\n"), "o.csv:2: sequence '-3' is not an integer of at least 0");
  EXPECT_EQ(error(h + "1,p,3,-2,-1,0,t\n"), "o.csv:2: cluster '-2' is not an integer of at least -1");
  EXPECT_EQ(error(h + "1,,3,0,-1,0,t\n"), "o.csv:2: the port is empty");
  EXPECT_EQ(error(h + "1,p,3,0,-1,nan,t\n"), "o.csv:2: evidence 'nan' is not a number of seconds >= 0");
  EXPECT_EQ(error(h + "1,p,3,0,-1,-2,t\n"), "o.csv:2: evidence '-2' is not a number of seconds >= 0");
  // Without drop_torn_tail a last line without its newline is read, and refused when it is short.
  EXPECT_EQ(error(h + "1,p,3"), "o.csv:2: has 3 of the 7 columns (frame,port,sequence,cluster,track,evidence,expert)");
  TornTail torn;
  EXPECT_TRUE(parse_origins(h + "1,p,3", "o.csv", {.drop_torn_tail = true}, &torn).empty());
  EXPECT_EQ(torn.line, 2u);
  EXPECT_EQ(torn.bytes, 5u);
}

TEST(SampleFilesTornTail, TheReaderDropsALastLineWithoutItsNewlineOnlyWhenAsked) {
  const std::string text = "+1 1:1 2:2\n-1 1:3 2:4\n+1 1:5 2:";
  EXPECT_THROW(parse_rows(text, kTwo, "s.libsvm"), std::runtime_error);  // "2:" is no index:value
  TornTail torn;
  const SampleTable t = parse_rows(text, kTwo, "s.libsvm", {.drop_torn_tail = true}, &torn);
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.values, (std::vector<float>{1, 2, 3, 4}));
  EXPECT_EQ(torn.line, 3u);
  EXPECT_EQ(torn.bytes, 9u);
  // A torn line that happens to parse (a sparse row cut after a value) is dropped all the same.
  const SampleTable cut = parse_rows("+1 1:1 2:2\n-1 1:3", kTwo, "s.libsvm", {.drop_torn_tail = true}, &torn);
  EXPECT_EQ(cut.rows(), 1u);
  EXPECT_EQ(torn.line, 2u);
  parse_rows("+1 1:1 2:2\n", kTwo, "s.libsvm", {.drop_torn_tail = true}, &torn);
  EXPECT_EQ(torn.line, 0u);
}

TEST(RecordedSamples, ReadsCompleteFilesAsTheyAre) {
  Files f;
  const Recorded r = f.read();
  EXPECT_FALSE(r.repaired);
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(r.samples.about.signature, "test/1:a,b");
  ASSERT_EQ(r.samples.rows(), 5u);
  ASSERT_EQ(r.origins.size(), 5u);
  EXPECT_EQ(r.origins[4].frame, 8);
  EXPECT_EQ(r.origins[1].port, "initial");
  EXPECT_EQ(r.samples.values[9], 4.25f);
}

TEST(RecordedSamples, ATornSampleLineDropsTheRestOfItsFrame) {
  Files f;
  // Killed while writing row 4 (frame 5's second): rows 1-3 whole, origins complete.
  const Recorded r = f.read(Files::line_end(f.rows, 3) + 6);
  EXPECT_TRUE(r.repaired);
  // Frame 5 is dropped whole (its first row too), so that its replay brings all of it back.
  ASSERT_EQ(r.samples.rows(), 2u);
  ASSERT_EQ(r.origins.size(), 2u);
  EXPECT_EQ(r.origins[1].frame, 3);
  const std::string w = all(r.warnings);
  EXPECT_NE(w.find(f.samples.string() + ":4: dropped an incomplete last line (6 bytes)"), std::string::npos) << w;
  EXPECT_NE(w.find("has 3 rows but " + f.origins.string() + " has 5 origins: keeping the first 3"), std::string::npos)
      << w;
  EXPECT_NE(w.find("dropped the 1 rows of frame 5"), std::string::npos) << w;
}

TEST(RecordedSamples, ATornOriginsLineCutsTheSamplesToMatch) {
  Files f;
  // Every row written, and the origins of frames 3 and 5, with frame 8's line cut short.
  const Recorded r = f.read(std::string::npos, Files::line_end(f.lines, 5) + 3);
  EXPECT_TRUE(r.repaired);
  // Cut to 4 rows, then frame 5 goes too: nothing in the files says its write was whole.
  ASSERT_EQ(r.samples.rows(), 2u);
  ASSERT_EQ(r.origins.size(), 2u);
  EXPECT_EQ(r.origins[1].frame, 3);
  EXPECT_EQ(r.samples.values, (std::vector<float>{3, 0.25f, 3, 1.25f}));
  const std::string w = all(r.warnings);
  EXPECT_NE(w.find(f.origins.string() + ":6: dropped an incomplete last line (3 bytes)"), std::string::npos) << w;
  EXPECT_NE(w.find("has 5 rows but " + f.origins.string() + " has 4 origins: keeping the first 4"), std::string::npos)
      << w;
}

TEST(RecordedSamples, BothTornAreCutToTheShorterThenToAWholeFrame) {
  Files f;
  const Recorded r = f.read(Files::line_end(f.rows, 4) + 2, Files::line_end(f.lines, 3) + 1);
  // 4 rows and 2 origins kept (frame 3's): cut to 2, then frame 3 is the cut-short one.
  EXPECT_TRUE(r.repaired);
  EXPECT_EQ(r.samples.rows(), 0u);
  EXPECT_EQ(r.origins.size(), 0u);
  EXPECT_EQ(r.warnings.size(), 4u) << all(r.warnings);
}

TEST(RecordedSamples, RowsWithoutTheirOriginsAreCutEvenWithNoTornLine) {
  Files f;
  // Killed between the two writes of frame 8: its row is in, its origin is not.
  const Recorded r = f.read(std::string::npos, Files::line_end(f.lines, 5));
  EXPECT_TRUE(r.repaired);
  EXPECT_EQ(r.samples.rows(), 2u);  // 4 kept, then frame 5 as the last one written
  EXPECT_EQ(r.samples.labels, (std::vector<std::int8_t>{1, -1}));
}

TEST(RecordedSamples, ABadLineBeforeTheLastIsStillAnError) {
  Files f;
  f.rows.replace(Files::line_end(f.rows, 1), 2, "+7");
  try {
    f.read(Files::line_end(f.rows, 4) + 2);  // a torn tail as well: it does not excuse line 2
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), f.samples.string() + ":2: label '+7' is not +1 or -1");
  }
  Files g;
  g.lines.replace(Files::line_end(g.lines, 2), 1, "z");
  try {
    g.read();
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), g.origins.string() + ":3: frame 'z' is not an integer of at least -1");
  }
}

TEST(RecordedSamples, RowsNeedTheirSidecarAndOriginsButAnEmptyFileNeedsNeither) {
  Files f;
  fs::remove(sidecar_path(f.samples));
  EXPECT_THROW(f.read(), std::runtime_error);
  // Only a torn first row: nothing was recorded, no sidecar needed.
  const Recorded torn = f.read(7);
  EXPECT_EQ(torn.samples.rows(), 0u);
  EXPECT_TRUE(torn.repaired);
  std::ofstream(sidecar_path(f.samples)) << sidecar_text(kTwo);
  std::ofstream(f.samples) << f.rows;
  fs::remove(f.origins);
  try {
    read_recorded(f.samples);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(f.origins.string() + ": cannot open the origins file"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace pnlidar::sample_files
