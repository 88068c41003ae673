// sinks.samples: labelled feature rows to a LIBSVM-format file with its JSON sidecar, the files
// `pnlidar train` and a classifier's `training_samples` read. The format is pnlidar::sample_files
// (plugins/learning/batch), the project's one reader and writer of it.

#include <cmath>
#include <fstream>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "pnlidar/executor.h"
#include "pnlidar/learning/sample_files.h"
#include "pnlidar/plugin.h"
#include "pnlidar/types/samples.h"

namespace pnlidar::plugins {

namespace fs = std::filesystem;

class SamplesSink : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Writes labelled samples to a LIBSVM-format file with its <file>.json sidecar (for pnlidar train)")
        .category(Category::Sink);
    c.input<SampleBatch>("samples", "labelled rows of one feature set, e.g. experts.truth's");
    c.param("file", "").doc(
        "sample file, relative to the run's output folder (default: <instance>.libsvm); the sidecar is "
        "<file>.json");
  }

  void open(StageContext& ctx, const Params& p) override {
    if (ctx.output_dir().empty())
      throw std::runtime_error(
          "no output folder: sinks.samples writes its sample file under the run's --output folder; give one");
    const std::string file = p.get<std::string>("file");
    path_ = ctx.output_dir() / (file.empty() ? ctx.name() + ".libsvm" : file);
    std::error_code ec;
    fs::create_directories(path_.parent_path(), ec);
    if (ec) throw ParamError("file", fmt::format("{}: cannot create its folder: {}", path_.string(), ec.message()));

    if (const auto samples = ctx.input_features("samples")) {
      expected_ = {samples->signature, samples->dimension};
      expected_from_ = "the announcement of input 'samples'";
    }

    const bool append = ctx.resuming() && fs::exists(path_);
    if (append) read_back_earlier_rows(ctx.log());
    if (expected_ && written_) {
      try {
        check_signature(*expected_, expected_from_, *written_, written_from_);
      } catch (const std::exception& e) {
        throw ParamError("file", e.what());
      }
    }
    out_.open(path_, std::ios::binary | (append ? std::ios::app : std::ios::trunc));
    if (!out_) throw ParamError("file", fmt::format("{}: cannot be written", path_.string()));
  }

  void process(FrameContext& f) override {
    const SampleBatch& batch = f.in<SampleBatch>("samples");
    if (batch.rows() == 0) return;
    const std::string from = fmt::format("input 'samples' (frame {})", batch.header.sequence);
    check_rows(batch, from);
    if (!written_) {
      if (expected_) check_signature({batch.signature, batch.dimension}, from, *expected_, expected_from_);
      written_ = sample_files::Sidecar{batch.signature, batch.dimension};
      written_from_ = from;
      write_file_atomically(sample_files::sidecar_path(path_), sample_files::sidecar_text(*written_));
    } else {
      check_signature({batch.signature, batch.dimension}, from, *written_, written_from_);
    }
    text_.clear();
    for (std::size_t k = 0; k < batch.rows(); ++k) {
      sample_files::append_row(text_, batch.labels[k], batch.row(k));
      ++(batch.labels[k] > 0 ? positives_ : negatives_);
    }
    // One flush per frame: a run cut short keeps every sample it wrote.
    out_ << text_;
    out_.flush();
    if (!out_) throw std::runtime_error(fmt::format("{}: writing failed", path_.string()));
  }

  void close(StageContext& ctx) override {
    if (out_.is_open()) out_.close();
    if (!written_ && !path_.empty())
      ctx.log().warn("no samples arrived: {} is empty and has no sidecar", path_.string());
  }

  nlohmann::json metrics() const override {
    return {{"kind", "samples_written"},
            {"rows", positives_ + negatives_},
            {"positives", positives_},
            {"negatives", negatives_},
            {"file", path_.string()},
            {"signature", written_ ? nlohmann::json(written_->signature) : nlohmann::json(nullptr)}};
  }

 private:
  // The reader refuses what the writer must never write: labels other than +-1, non-finite values.
  static void check_rows(const SampleBatch& batch, const std::string& from) {
    if (batch.values.size() != batch.rows() * std::size_t(batch.dimension))
      throw std::runtime_error(fmt::format("{}: {} values are not {} rows of dimension {}", from,
                                           batch.values.size(), batch.rows(), batch.dimension));
    for (std::size_t k = 0; k < batch.rows(); ++k) {
      if (batch.labels[k] != 1 && batch.labels[k] != -1)
        throw std::runtime_error(fmt::format("{}: row {} has label {}, not +1 or -1", from, k, int(batch.labels[k])));
      for (float v : batch.row(k))
        if (!std::isfinite(v)) throw std::runtime_error(fmt::format("{}: row {} has a non-finite feature value", from, k));
    }
  }

  void check_signature(const sample_files::Sidecar& got, const std::string& from, const sample_files::Sidecar& has,
                       const std::string& has_from) const {
    if (got.signature == has.signature && got.dimension == has.dimension) return;
    throw std::runtime_error(fmt::format(
        "{} has features '{}' (dimension {}), but {} has '{}' (dimension {}): one sample file ({}) holds one "
        "feature set",
        from, got.signature, got.dimension, has_from, has.signature, has.dimension, path_.string()));
  }

  // A resumed run appends to the file of the run it continues: its rows count, and its sidecar
  // fixes the feature set. A last line without its newline is a write the earlier run was killed
  // in: it is dropped (the file rewritten without it) before anything is appended.
  void read_back_earlier_rows(const Logger& log) {
    if (!fs::exists(sample_files::sidecar_path(path_))) {
      if (fs::file_size(path_) == 0) return;  // the earlier run wrote nothing
      throw ParamError("file", fmt::format("{}: cannot resume: the file has rows but no sidecar {}", path_.string(),
                                           sample_files::sidecar_path(path_).string()));
    }
    sample_files::SampleTable earlier;
    sample_files::TornTail torn;
    try {
      earlier = sample_files::read(path_, {.drop_torn_tail = true}, &torn);
    } catch (const std::exception& e) {
      throw ParamError("file", fmt::format("cannot resume: {}", e.what()));
    }
    if (torn.line != 0) {
      write_file_atomically(path_, sample_files::rows_text(earlier));
      log.warn("{}: dropped line {} ({} bytes), a row the resumed run was writing when it stopped", path_.string(),
               torn.line, torn.bytes);
    }
    written_ = earlier.about;
    written_from_ = "the sidecar of the run resumed";
    for (std::int8_t label : earlier.labels) ++(label > 0 ? positives_ : negatives_);
  }

  fs::path path_;
  std::ofstream out_;
  std::optional<sample_files::Sidecar> expected_, written_;
  std::string expected_from_, written_from_;
  std::uint64_t positives_ = 0, negatives_ = 0;
  std::string text_;  // reused
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(io_samples, "LIBSVM-format sample files with a JSON sidecar, for offline training") {
  registrar.add<pnlidar::plugins::SamplesSink>("sinks.samples");
}
