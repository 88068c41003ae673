// learning.batch: gathers labelled samples from experts and, each time a round's quota is met,
// publishes everything gathered so far (balanced 1:1) for the classifier to retrain on
// (Algorithm 1 of Yan et al. 2020: batch-incremental training from all samples since the start).

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "core/round_schedule.h"
#include "pnlidar/executor.h"
#include "pnlidar/learning/sample_files.h"
#include "pnlidar/plugin.h"
#include "pnlidar/types/samples.h"

namespace pnlidar::plugins {

namespace {

constexpr std::array<const char*, 3> kPorts = {"initial", "positive", "negative"};

struct PortTotals {
  std::uint64_t batches = 0, positives = 0, negatives = 0;
};

}  // namespace

class BatchLearner : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc(
         "Gathers labelled samples and publishes a balanced training set each time a round's quota is met "
         "(Algorithm 1)")
        .category(Category::Learner);
    c.input<SampleBatch>("initial", "labelled seed samples (e.g. experts.truth)").optional_port();
    c.input<SampleBatch>("positive", "a P-expert's samples (any label; the port only records provenance)")
        .optional_port();
    c.input<SampleBatch>("negative", "an N-expert's samples (any label; the port only records provenance)")
        .optional_port();
    c.publishes<TrainingSet>("training_set", "each round's set: every sample so far, as many positives as negatives");
    c.param<std::int64_t>("initial_positives", 5).at_least(1).doc("positives needed for round 0");
    c.param<std::int64_t>("initial_negatives", 5).at_least(1).doc("negatives needed for round 0");
    c.param<std::int64_t>("round_positives", 100).at_least(1).doc("new positives needed for each later round");
    c.param<std::int64_t>("round_negatives", 100).at_least(1).doc("new negatives needed for each later round");
    c.param<std::int64_t>("max_rounds", 11)
        .at_least(1)
        .doc("rounds published in all, round 0 included; collecting stops after the last");
    c.path("samples").doc(
        "LIBSVM file of initial labelled samples (with its <file>.json sidecar), read at open and "
        "counted toward round 0");
  }

  void open(StageContext& ctx, const Params& p) override {
    rules_ = {std::uint64_t(p.get<std::int64_t>("initial_positives")),
              std::uint64_t(p.get<std::int64_t>("initial_negatives")),
              std::uint64_t(p.get<std::int64_t>("round_positives")),
              std::uint64_t(p.get<std::int64_t>("round_negatives")), std::uint64_t(p.get<std::int64_t>("max_rounds"))};
    name_ = ctx.name();
    log_ = &ctx.log();
    training_set_ = ctx.resource<TrainingSet>("training_set");
    if (!ctx.output_dir().empty()) open_outputs(ctx.output_dir() / "samples");
    for (const char* port : kPorts) {
      const nlohmann::json& about = ctx.input_description(port);
      if (about.is_object() && about.value("signature", nlohmann::json()).is_string() &&
          about.value("dimension", nlohmann::json()).is_number_integer() && about["dimension"].get<std::int64_t>() > 0)
        adopt(about["signature"].get<std::string>(), about["dimension"].get<std::uint32_t>(),
              fmt::format("the announcement of input '{}'", port));
    }
    if (const auto file = p.get<std::string>("samples"); !file.empty()) {
      try {
        seed_samples_ = sample_files::read(file);
        adopt(seed_samples_->about.signature, seed_samples_->about.dimension, "samples file " + file);
      } catch (const std::exception& e) {
        throw ParamError("samples", e.what());
      }
    }
    reset();
    recorded_ = 0;  // the sample file starts with the seed file's samples
    record_new_samples();
    // Values published in open() are visible from the first frame: a file that fills round 0
    // gives the classifier a model before the first scan.
    publish_due_round(0);
  }

  void process(FrameContext& f) override {
    for (const char* port : kPorts)
      if (auto batch = f.in_ptr<SampleBatch>(port)) take(*batch, port), last_sequence_ = batch->header.sequence;
    record_new_samples();
    publish_due_round(last_sequence_);
  }

  void close(StageContext&) override {
    record_new_samples();
    if (samples_out_.is_open()) samples_out_.close();
  }

  // Back to the state after open(): only the file's samples, no round given out yet. The files
  // and the metrics keep what happened before.
  void reset() override {
    schedule_ = learning::RoundSchedule(rules_);
    pool_.values.clear();
    pool_.labels.clear();
    pool_.origins.clear();
    if (seed_samples_) {
      for (std::size_t k = 0; k < seed_samples_->rows(); ++k)
        add(seed_samples_->row(k), seed_samples_->labels[k], {0, -1, -1, "file"});
      totals_[3] = {1, pool_.positives(), pool_.negatives()};
    }
    recorded_ = pool_.rows();
  }

  nlohmann::json metrics() const override {
    nlohmann::json totals = nlohmann::json::object();
    static const char* names[] = {"initial", "positive", "negative", "file"};
    for (std::size_t i = 0; i < 4; ++i)
      totals[names[i]] = {
          {"batches", totals_[i].batches}, {"positives", totals_[i].positives}, {"negatives", totals_[i].negatives}};
    const std::uint64_t used = schedule_.used_per_class();
    return {{"kind", "learning_batches"},
            {"rounds", rounds_},
            {"totals", totals},
            {"collecting", schedule_.collecting()},
            {"waiting",
             {{"positives", schedule_.arrived_positives() - std::min(used, schedule_.arrived_positives())},
              {"negatives", schedule_.arrived_negatives() - std::min(used, schedule_.arrived_negatives())}}},
            {"ignored", ignored_}};
  }

 private:
  // Every sample must be of the one feature set the first (announcement, file or batch) named.
  void adopt(const std::string& signature, std::uint32_t dimension, const std::string& from) {
    if (!signature_) {
      signature_ = signature, pool_.signature = signature, pool_.dimension = dimension, signature_from_ = from;
      if (!samples_path_.empty())
        write_file_atomically(sample_files::sidecar_path(samples_path_),
                              sample_files::sidecar_text({signature, dimension}));
      return;
    }
    if (signature != *signature_ || dimension != pool_.dimension)
      throw std::runtime_error(
          fmt::format("{} has features '{}' (dimension {}), but {} has '{}' (dimension {}): "
                      "samples of two feature sets cannot train one model",
                      from, signature, dimension, signature_from_, *signature_, pool_.dimension));
  }

  void take(const SampleBatch& batch, const char* port) {
    const std::uint64_t seq = batch.header.sequence;
    if (batch.rows() == 0) return;
    const std::string from = fmt::format("input '{}' (frame {})", port, seq);
    if (batch.values.size() != batch.rows() * batch.dimension ||
        (!batch.origins.empty() && batch.origins.size() != batch.rows()))
      throw std::runtime_error(fmt::format("{}: {} values and {} origins for {} rows of dimension {}", from,
                                           batch.values.size(), batch.origins.size(), batch.rows(), batch.dimension));
    adopt(batch.signature, batch.dimension, from);
    for (std::size_t k = 0; k < batch.rows(); ++k) {
      const std::int8_t label = batch.labels[k];
      if (label != 1 && label != -1)
        throw std::runtime_error(fmt::format("{}: row {} has label {}, not +1 or -1", from, k, int(label)));
      for (float v : batch.row(k))
        if (!std::isfinite(v))
          throw std::runtime_error(fmt::format("{}: row {} has a non-finite feature value", from, k));
    }
    PortTotals& totals = totals_[port_index(port)];
    ++totals.batches;
    if (!schedule_.collecting()) {
      ignored_ += batch.rows();
      return;
    }
    for (std::size_t k = 0; k < batch.rows(); ++k) {
      add(batch.row(k), batch.labels[k], batch.origins.empty() ? SampleOrigin{seq, -1, -1, port} : batch.origins[k]);
      ++(batch.labels[k] > 0 ? totals.positives : totals.negatives);
    }
  }

  void add(std::span<const float> row, std::int8_t label, SampleOrigin origin) {
    pool_.values.insert(pool_.values.end(), row.begin(), row.end());
    pool_.labels.push_back(label);
    pool_.origins.push_back(std::move(origin));
    schedule_.arrived(label);
  }

  static std::size_t port_index(const char* port) {
    for (std::size_t i = 0; i < kPorts.size(); ++i)
      if (std::string_view(port) == kPorts[i]) return i;
    return 3;
  }

  void publish_due_round(std::uint64_t sequence) {
    const auto round = schedule_.next();
    if (!round) return;
    learning::balanced_rows(pool_.labels, round->per_class, rows_);
    auto set = std::make_shared<TrainingSet>();
    set->signature = pool_.signature;
    set->dimension = pool_.dimension;
    set->round = round->number;
    set->sequence = sequence;
    set->values.reserve(rows_.size() * pool_.dimension);
    for (std::uint32_t k : rows_) {
      const auto row = pool_.row(k);
      set->values.insert(set->values.end(), row.begin(), row.end());
      set->labels.push_back(pool_.labels[k]);
      set->origins.push_back(pool_.origins[k]);
    }
    rounds_.push_back({{"round", set->round},
                       {"sequence", sequence},
                       {"positives", set->positives()},
                       {"negatives", set->negatives()},
                       {"rows", set->rows()}});
    log_->info("round {} at frame {}: {} positives and {} negatives ({} and {} collected)", set->round, sequence,
               set->positives(), set->negatives(), schedule_.arrived_positives(), schedule_.arrived_negatives());
    training_set_.publish(std::move(set));
    if (!rounds_path_.empty()) write_file_atomically(rounds_path_, rounds_.dump(2) + "\n");
  }

  void open_outputs(const std::filesystem::path& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    samples_path_ = dir / (name_ + ".libsvm");
    rounds_path_ = dir / (name_ + "_rounds.json");
    samples_out_.open(samples_path_, std::ios::binary | std::ios::trunc);
    if (!samples_out_) throw std::runtime_error(fmt::format("cannot write the sample file {}", samples_path_.string()));
  }

  // Appends the samples that arrived since the last call to the sample file, and flushes it, so
  // that a run cut short keeps every sample it gathered.
  void record_new_samples() {
    if (!samples_out_.is_open()) return;
    text_.clear();
    for (; recorded_ < pool_.rows(); ++recorded_)
      sample_files::append_row(text_, pool_.labels[recorded_], pool_.row(recorded_));
    if (text_.empty()) return;
    samples_out_ << text_;
    samples_out_.flush();
    if (!samples_out_)
      throw std::runtime_error(fmt::format("writing the sample file {} failed", samples_path_.string()));
  }

  learning::RoundRules rules_;
  learning::RoundSchedule schedule_;
  std::string name_;
  const Logger* log_ = nullptr;
  Resource<TrainingSet> training_set_;
  std::optional<sample_files::SampleTable> seed_samples_;
  std::optional<std::string> signature_;
  std::string signature_from_;
  LabelledRows pool_;                   // every sample collected, in arrival order
  std::array<PortTotals, 4> totals_{};  // initial, positive, negative, file
  std::uint64_t ignored_ = 0, last_sequence_ = 0;
  nlohmann::json rounds_ = nlohmann::json::array();
  // Output files.
  std::filesystem::path samples_path_, rounds_path_;
  std::ofstream samples_out_;
  std::size_t recorded_ = 0;  // pool rows already in the sample file
  // Reused.
  std::vector<std::uint32_t> rows_;
  std::string text_;
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(learning_batch, "Batch-incremental sample gathering and retraining rounds (Yan et al. 2020, Alg. 1)") {
  registrar.add<pnlidar::plugins::BatchLearner>("learning.batch");
}
