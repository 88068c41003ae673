// learning.batch: gathers labelled samples from experts and, each time a round's quota is met,
// publishes everything gathered so far (balanced 1:1) for the classifier to retrain on
// (Algorithm 1 of Yan et al. 2020: batch-incremental training from all samples since the start).

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "core/round_schedule.h"
#include "core/validation_split.h"
#include "pnlidar/learning/sample_files.h"
#include "pnlidar/plugin.h"
#include "pnlidar/types/model.h"
#include "pnlidar/types/samples.h"
#include "pnlidar/sequence_range.h"
#include "sample_recorder.h"

namespace pnlidar::plugins {

namespace {

constexpr std::array<const char*, 3> kPorts = {"initial", "positive", "negative"};
constexpr std::size_t kFile = 3;  // the seed file, after the ports
constexpr std::array<const char*, 4> kSources = {"initial", "positive", "negative", "file"};

struct PortTotals {
  std::uint64_t batches = 0, positives = 0, negatives = 0;
};

// When and where a pooled sample arrived, for its line in the origins file.
struct Arrival {
  std::int64_t frame = -1;  // -1: from the seed file
  std::uint8_t source = 0;  // index in kSources
  bool hand_label() const { return source == 0 || source == kFile; }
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
    c.publishes<TrainingSet>(
        "training_set", "each round's set, as many positives as negatives, the oldest first (round_growth)");
    c.reads<ClassifierModel>("model", "the classifier's model in use (await_model)");
    c.reads<ModelVerdict>("gate", "the classifier's decision on each round's model: a round it did not use "
                                  "is not waited for (await_model)");
    c.param<std::int64_t>("initial_positives", 5).at_least(1).doc("positives needed for round 0");
    c.param<std::int64_t>("initial_negatives", 5).at_least(1).doc("negatives needed for round 0");
    c.param<std::int64_t>("round_positives", 100).at_least(1).doc("new positives needed for each later round");
    c.param<std::int64_t>("round_negatives", 100).at_least(1).doc("new negatives needed for each later round");
    c.param<std::int64_t>("max_rounds", 11)
        .at_least(1)
        .doc("rounds published in all, round 0 included; collecting stops after the last");
    c.param("round_growth", "quota")
        .choices({"quota", "all"})
        .doc(
            "quota: each later round's set grows by its quota of each class (the paper's 105, 205, ..., 1,005), the "
            "rest waits for later rounds; all: it takes every sample arrived (balanced 1:1)");
    c.param("round_pick", "oldest")
        .choices({"oldest", "spread"})
        .doc(
            "which new samples a round adds to its set: oldest, the first to arrive (the surplus of a class that "
            "comes in bursts then waits, and the sets hold its first seconds); spread, evenly spaced over those "
            "that arrived since the round before (the scarcer class: all of them, then the oldest waiting)");
    c.param<bool>("await_model", true)
        .doc(
            "give round k+1 out only once the classifier uses round k's model (the 'model' resource), so every "
            "round's samples were gathered under the model before it, as in Algorithm 1; false: as soon as the "
            "quota is met. Before any model is published it does not wait");
    c.param<bool>("validation", false)
        .doc(
            "keep every validation_every-th track out of training; its samples with enough evidence "
            "(SampleOrigin::evidence), with the hand labels, are each round's validation set, on which the "
            "classifier judges a new model against the one in use (its gate). false: every sample is trained on");
    c.param<double>("validation_positive_evidence", 5.0)
        .at_least(0)
        .unit("s")
        .doc("a held-out positive judges models only with this much evidence (the P-expert's: s of unbroken "
             "human-like motion)");
    c.param<double>("validation_negative_evidence", 60.0)
        .at_least(0)
        .unit("s")
        .doc("a held-out negative judges models only with this much evidence (the N-expert's: s still since the "
             "track's birth)");
    c.param<std::int64_t>("validation_every", 4)
        .at_least(2)
        .doc("with validation: the tracks whose id is divisible by this are held out of training");
    declare_sequence_range(c, "sequence_range")
        .doc("[first, last] frames (SampleOrigin::sequence, inclusive; last -1: no end) whose samples are learned "
             "from or judge models; the others are counted as outside_range and dropped. Set it to the training "
             "scans, so that a run whose rounds outlast them never trains on its held-out scans");
    c.path("samples").doc(
        "LIBSVM file of initial labelled samples (with its <file>.json sidecar), read at open and "
        "counted toward round 0");
  }

  static void validate(const Params& p, std::vector<ParamIssue>& issues) {
    check_sequence_range(p, "sequence_range", issues);
  }

  void open(StageContext& ctx, const Params& p) override {
    rules_ = {std::uint64_t(p.get<std::int64_t>("initial_positives")),
              std::uint64_t(p.get<std::int64_t>("initial_negatives")),
              std::uint64_t(p.get<std::int64_t>("round_positives")),
              std::uint64_t(p.get<std::int64_t>("round_negatives")), std::uint64_t(p.get<std::int64_t>("max_rounds")),
              p.get<std::string>("round_growth") == "quota"};
    name_ = ctx.name();
    log_ = &ctx.log();
    training_set_ = ctx.resource<TrainingSet>("training_set");
    model_ = ctx.resource<ClassifierModel>("model");
    gate_ = ctx.resource<ModelVerdict>("gate");
    split_ = {p.get<bool>("validation"), p.get<double>("validation_positive_evidence"),
              p.get<double>("validation_negative_evidence"), p.get<std::int64_t>("validation_every")};
    await_model_ = p.get<bool>("await_model");
    spread_ = p.get<std::string>("round_pick") == "spread";
    const auto range = p.get<std::vector<std::int64_t>>("sequence_range");
    first_sequence_ = std::uint64_t(range[0]);
    last_sequence_in_range_ = range[1] < 0 ? std::nullopt : std::optional<std::uint64_t>(std::uint64_t(range[1]));
    RecordedRun earlier;
    if (!ctx.output_dir().empty()) {
      const auto dir = ctx.output_dir() / "samples";
      if (ctx.resuming())
        earlier = recorder_.resume(dir, name_);
      else
        recorder_.start(dir, name_);
    }
    // What was recorded fixes the feature set first, so a mismatch never touches its files.
    if (earlier.found) restore_samples(earlier);
    for (const char* port : kPorts) {
      if (const auto samples = ctx.input_features(port))
        adopt(samples->signature, samples->dimension, fmt::format("the announcement of input '{}'", port));
    }
    std::optional<sample_files::SampleTable> seed;
    if (const auto file = p.get<std::string>("samples"); !file.empty()) {
      try {
        seed = sample_files::read(file);
        adopt(seed->about.signature, seed->about.dimension, "samples file " + file);
      } catch (const std::exception& e) {
        throw ParamError("samples", e.what());
      }
    }
    if (pool_.rows() == 0 && seed) {  // a resumed run already has the seed file's rows first in its files
      for (std::size_t k = 0; k < seed->rows(); ++k)
        add(seed->row(k), seed->labels[k], {0, -1, -1, "file"}, {-1, kFile});
      totals_[kFile] = {1, pool_.positives(), pool_.negatives()};
    }
    schedule_ = learning::RoundSchedule(rules_);
    if (earlier.found)
      schedule_ = restore_schedule(earlier.rounds);
    else
      for (std::int8_t label : pool_.labels) schedule_.arrived(label);
    base_rows_ = pool_.rows();
    base_held_out_ = held_out_.rows();
    base_schedule_ = schedule_;
    record_new_samples();
    // Values published in open() are visible from the first frame: a file that fills round 0
    // gives the classifier a model before the first scan (and a resumed run gives out a round that
    // fell due just before the earlier one stopped).
    // A resumed run gives its last round out again, for a classifier killed before it trained it
    // (a classifier that has that round's model skips it); a round due since replaces it.
    if (earlier.found && !rounds_.empty()) republish_last_round();
    publish_due_round(replayed_until_.value_or(0));
  }

  void process(FrameContext& f) override {
    for (const char* port : kPorts) {
      auto batch = f.in_ptr<SampleBatch>(port);
      if (!batch) continue;
      if (replayed_until_ && batch->header.sequence <= *replayed_until_) {
        skipped_replayed_ += batch->rows();  // learned from before the resumed run stopped
        continue;
      }
      take(*batch, port);
      last_sequence_ = batch->header.sequence;
    }
    record_new_samples();
    publish_due_round(last_sequence_);
  }

  void close(StageContext&) override {
    record_new_samples();
    recorder_.close();
  }

  // Back to the state after open(): the seed file's samples (or, resumed, everything read back) and
  // the rounds given out by then. The files and the metrics keep what happened before.
  void reset() override {
    pool_.labels.resize(base_rows_);
    pool_.values.resize(base_rows_ * pool_.dimension);
    pool_.origins.resize(base_rows_);
    arrivals_.resize(base_rows_);
    held_out_.labels.resize(base_held_out_);
    held_out_.values.resize(base_held_out_ * held_out_.dimension);
    held_out_.origins.resize(base_held_out_);
    held_out_arrivals_.resize(base_held_out_);
    schedule_ = base_schedule_;
    recorded_ = pool_.rows();
    held_out_recorded_ = held_out_.rows();
  }

  nlohmann::json metrics() const override {
    nlohmann::json totals = nlohmann::json::object();
    for (std::size_t i = 0; i < kSources.size(); ++i)
      totals[kSources[i]] = {
          {"batches", totals_[i].batches}, {"positives", totals_[i].positives}, {"negatives", totals_[i].negatives}};
    const std::uint64_t used = schedule_.used_per_class();
    return {{"kind", "learning_batches"},
            {"rounds", to_json(rounds_)},
            {"totals", totals},
            {"collecting", schedule_.collecting()},
            {"waiting",
             {{"positives", schedule_.arrived_positives() - std::min(used, schedule_.arrived_positives())},
              {"negatives", schedule_.arrived_negatives() - std::min(used, schedule_.arrived_negatives())}}},
            {"ignored", ignored_},
            {"outside_range", outside_range_},
            {"validation",
             {{"active", split_.active()},
              {"held_out_positives", held_out_.positives()},
              {"held_out_negatives", held_out_.negatives()},
              {"dropped", dropped_}}},
            {"resumed", resumed_},
            {"skipped_replayed", skipped_replayed_}};
  }

 private:
  // Every sample must be of the one feature set the first (announcement, file or batch) named.
  void adopt(const std::string& signature, std::uint32_t dimension, const std::string& from) {
    if (!signature_) {
      signature_ = signature, pool_.signature = signature, pool_.dimension = dimension, signature_from_ = from;
      held_out_.signature = signature, held_out_.dimension = dimension;
      if (recorder_.active()) recorder_.write_sidecar({signature, dimension});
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
    const Arrival arrival{std::int64_t(seq), std::uint8_t(port_index(port))};
    for (std::size_t k = 0; k < batch.rows(); ++k) {
      ++(batch.labels[k] > 0 ? totals.positives : totals.negatives);
      SampleOrigin origin = batch.origins.empty() ? SampleOrigin{seq, -1, -1, port} : batch.origins[k];
      if (!std::isfinite(origin.evidence) || origin.evidence < 0)
        throw std::runtime_error(fmt::format("{}: row {} has evidence {}; must be a finite number of seconds >= 0",
                                             from, k, origin.evidence));
      if (!in_range(origin.sequence)) {
        ++outside_range_;
        continue;
      }
      if (add(batch.row(k), batch.labels[k], std::move(origin), arrival)) schedule_.arrived(batch.labels[k]);
    }
  }

  bool in_range(std::uint64_t sequence) const {
    return sequence >= first_sequence_ && (!last_sequence_in_range_ || sequence <= *last_sequence_in_range_);
  }

  // Into the training pool (true) or held out to judge models by (false, or dropped).
  bool add(std::span<const float> row, std::int8_t label, SampleOrigin origin, Arrival arrival) {
    const learning::SampleUse use = split_.use(arrival.hand_label(), origin.track, label, origin.evidence);
    if (use == learning::SampleUse::Drop) {
      ++dropped_;
      return false;
    }
    const bool train = use != learning::SampleUse::Judge;
    LabelledRows& rows = train ? pool_ : held_out_;
    rows.values.insert(rows.values.end(), row.begin(), row.end());
    rows.labels.push_back(label);
    rows.origins.push_back(std::move(origin));
    (train ? arrivals_ : held_out_arrivals_).push_back(arrival);
    return train;
  }

  // A resumed run: the pool and the per-input totals from the files of the earlier one.
  void restore_samples(const RecordedRun& earlier) {
    const sample_files::Recorded& r = earlier.recorded;
    for (const std::string& warning : r.warnings) log_->warn("{}", warning);
    if (r.samples.rows() == 0) return;
    const std::string from = "the samples recorded in " + recorder_.samples_path().string();
    adopt(r.samples.about.signature, r.samples.about.dimension, from);
    for (std::size_t k = 0; k < r.samples.rows(); ++k) {
      const sample_files::Origin& o = r.origins[k];
      const auto source = std::find(kSources.begin(), kSources.end(), std::string_view(o.port));
      if (source == kSources.end())
        throw std::runtime_error(fmt::format("{}:{}: port '{}' is no input of learning.batch",
                                             sample_files::origins_path(recorder_.samples_path()).string(), k + 2,
                                             o.port));  // line 1 is the header
      const Arrival arrival{o.frame, std::uint8_t(source - kSources.begin())};
      if (k == 0 || arrival.frame != arrivals_.back().frame || arrival.source != arrivals_.back().source)
        ++totals_[arrival.source].batches;
      add(r.samples.row(k), r.samples.labels[k], {o.sequence, o.cluster, o.track, o.expert, o.evidence}, arrival);
      ++(r.samples.labels[k] > 0 ? totals_[arrival.source].positives : totals_[arrival.source].negatives);
      if (o.frame >= 0) replayed_until_ = std::max<std::uint64_t>(replayed_until_.value_or(0), std::uint64_t(o.frame));
    }
    recorded_ = pool_.rows();
    held_out_recorded_ = held_out_.rows();
  }

  // A resumed run: the rounds given out before, so that none is given out twice.
  learning::RoundSchedule restore_schedule(const std::vector<GivenRound>& rounds) {
    rounds_ = rounds;
    const std::uint64_t used = rounds.empty() ? 0 : rounds.back().positives;
    learning::RoundSchedule s;
    try {
      s = learning::RoundSchedule::resumed(rules_, pool_.positives(), pool_.negatives(), rounds.size(), used);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(fmt::format("{} does not fit {}: {}", recorder_.rounds_path().string(),
                                           recorder_.samples_path().string(), e.what()));
    }
    resumed_ = {{"samples", pool_.rows()},
                {"rounds", rounds.size()},
                {"after_frame", replayed_until_ ? nlohmann::json(*replayed_until_) : nlohmann::json(nullptr)}};
    log_->info("resumed with {} samples and {} rounds given out; frames up to {} were learned from", pool_.rows(),
               rounds.size(), replayed_until_ ? std::to_string(*replayed_until_) : std::string("none"));
    return s;
  }

  static std::size_t port_index(const char* port) {
    for (std::size_t i = 0; i < kPorts.size(); ++i)
      if (std::string_view(port) == kPorts[i]) return i;
    return kFile;
  }

  // A model is in use, but not yet the last round's: its training is still running, and the
  // samples coming in are about the model before it.
  bool waiting_for_model() const {
    if (!await_model_ || rounds_.empty() || model_.version() == 0) return false;
    const auto last = std::int64_t(rounds_.back().round);
    if (gate_ && gate_.version() > 0)
      if (const auto verdict = gate_.get(); verdict && verdict->round >= last) return false;  // decided, used or not
    const auto model = model_.get();
    return model && model->round >= 0 && model->round < last;
  }

  void publish_due_round(std::uint64_t sequence) {
    if (waiting_for_model()) {
      // A training that failed would hold every later round back: say so once.
      const auto now = std::chrono::steady_clock::now();
      if (!waiting_since_) waiting_since_ = now;
      if (!warned_wait_ && now - *waiting_since_ > kLongWait) {
        warned_wait_ = true;
        log_->warn("round {} has waited {} s for the classifier to use the model of round {} (did its training "
                   "fail?)",
                   rounds_.back().round + 1, kLongWait.count(), rounds_.back().round);
      }
      return;
    }
    waiting_since_.reset();
    warned_wait_ = false;
    const auto round = schedule_.next();
    if (!round) return;
    GivenRound given{round->number, sequence, round->per_class, round->per_class, 0};
    given.arrived_positives = pool_.positives();
    given.arrived_negatives = pool_.negatives();
    rounds_.push_back(given);
    auto set = make_set(round->number, round->per_class, sequence);
    rounds_.back().positives = set->positives();
    rounds_.back().negatives = set->negatives();
    rounds_.back().rows = set->rows();
    log_->info("round {} at frame {}: {} positives and {} negatives ({} and {} collected)", set->round, sequence,
               set->positives(), set->negatives(), schedule_.arrived_positives(), schedule_.arrived_negatives());
    training_set_.publish(std::move(set));
    recorder_.write_rounds(rounds_);
  }

  void republish_last_round() {
    const GivenRound& last = rounds_.back();
    auto set = make_set(last.round, last.positives, last.sequence);
    log_->info("resumed: round {} given out again ({} positives and {} negatives)", set->round, set->positives(),
               set->negatives());
    training_set_.publish(std::move(set));
  }

  // The set of round `number` (the last of rounds_): `per_class` samples of each class from the
  // pool, in arrival order (round_pick).
  std::shared_ptr<TrainingSet> make_set(std::uint64_t number, std::uint64_t per_class, std::uint64_t sequence) {
    if (spread_)
      learning::spread_rows(pool_.labels, spread_arrivals(), rows_);
    else
      learning::balanced_rows(pool_.labels, per_class, rows_);
    auto set = std::make_shared<TrainingSet>();
    set->signature = pool_.signature;
    set->dimension = pool_.dimension;
    set->round = number;
    set->sequence = sequence;
    set->values.reserve(rows_.size() * pool_.dimension);
    for (std::uint32_t k : rows_) {
      const auto row = pool_.row(k);
      set->values.insert(set->values.end(), row.begin(), row.end());
      set->labels.push_back(pool_.labels[k]);
      set->origins.push_back(pool_.origins[k]);
    }
    if (split_.active()) fill_validation(set->validation);
    return set;
  }

  // What spread_rows needs of every round given out; a record without arrival counts (a run
  // before they were written) cannot be spread again the same way.
  std::vector<learning::RoundArrivals> spread_arrivals() const {
    std::vector<learning::RoundArrivals> out;
    for (const GivenRound& r : rounds_) {
      if (!r.arrived_positives || !r.arrived_negatives)
        throw std::runtime_error(fmt::format("{}: round {} has no arrival counts (recorded before round_pick existed); "
                                             "resume it with round_pick: oldest", recorder_.rounds_path().string(),
                                             r.round));
      learning::RoundArrivals a;
      a.per_class = r.positives;
      a.arrived[0] = *r.arrived_negatives;
      a.arrived[1] = *r.arrived_positives;
      out.push_back(a);
    }
    return out;
  }

  // The hand labels in the pool, then every held-out sample arrived so far.
  void fill_validation(LabelledRows& out) const {
    out.signature = pool_.signature;
    out.dimension = pool_.dimension;
    auto append = [&](const LabelledRows& from, std::size_t k) {
      const auto row = from.row(k);
      out.values.insert(out.values.end(), row.begin(), row.end());
      out.labels.push_back(from.labels[k]);
      out.origins.push_back(from.origins[k]);
    };
    for (std::size_t k = 0; k < pool_.rows(); ++k)
      if (arrivals_[k].hand_label()) append(pool_, k);
    for (std::size_t k = 0; k < held_out_.rows(); ++k) append(held_out_, k);
  }

  // Appends the samples that arrived since the last call, with their origins, and flushes both
  // files, so that a run cut short keeps every sample it gathered.
  void record_new_samples() {
    if (!recorder_.active()) return;
    text_.clear();
    origins_text_.clear();
    // Held-out samples go into the same files: read back, the same split sends them to the same place.
    append_records(pool_, arrivals_, recorded_);
    append_records(held_out_, held_out_arrivals_, held_out_recorded_);
    recorder_.append(text_, origins_text_);
  }

  void append_records(const LabelledRows& rows, const std::vector<Arrival>& arrivals, std::size_t& recorded) {
    for (; recorded < rows.rows(); ++recorded) {
      sample_files::append_row(text_, rows.labels[recorded], rows.row(recorded));
      const SampleOrigin& o = rows.origins[recorded];
      const Arrival& a = arrivals[recorded];
      sample_files::append_origin(origins_text_, {a.frame, kSources[a.source], o.sequence, o.cluster, o.track,
                                                  o.expert, o.evidence});
    }
  }

  learning::RoundRules rules_;
  learning::RoundSchedule schedule_, base_schedule_;
  std::string name_;
  const Logger* log_ = nullptr;
  Resource<TrainingSet> training_set_;
  Resource<ClassifierModel> model_;
  Resource<ModelVerdict> gate_;
  learning::ValidationSplit split_;
  bool spread_ = false;
  bool await_model_ = true;
  static constexpr std::chrono::seconds kLongWait{300};
  std::optional<std::chrono::steady_clock::time_point> waiting_since_;
  bool warned_wait_ = false;
  std::optional<std::string> signature_;
  std::string signature_from_;
  LabelledRows pool_;                   // every sample collected, in arrival order
  std::vector<Arrival> arrivals_;       // per pool row
  std::size_t base_rows_ = 0;           // the pool after open(), where reset() goes back to
  LabelledRows held_out_;               // samples kept out of training to judge models by (validation_evidence)
  std::vector<Arrival> held_out_arrivals_;
  std::size_t base_held_out_ = 0, held_out_recorded_ = 0;
  std::uint64_t dropped_ = 0;           // held out, but with too little evidence to judge by
  std::array<PortTotals, 4> totals_{};  // initial, positive, negative, file
  std::uint64_t ignored_ = 0, last_sequence_ = 0, skipped_replayed_ = 0, outside_range_ = 0;
  std::uint64_t first_sequence_ = 0;                     // sequence_range
  std::optional<std::uint64_t> last_sequence_in_range_;  // none: no end
  std::vector<GivenRound> rounds_;
  // Resumed: the last frame the earlier run learned from (batches up to it are replays).
  std::optional<std::uint64_t> replayed_until_;
  nlohmann::json resumed_;  // null unless resumed
  SampleRecorder recorder_;
  std::size_t recorded_ = 0;  // pool rows already in the files
  // Reused.
  std::vector<std::uint32_t> rows_;
  std::string text_, origins_text_;
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(learning_batch, "Batch-incremental sample gathering and retraining rounds (Yan et al. 2020, Alg. 1)") {
  registrar.add<pnlidar::plugins::BatchLearner>("learning.batch");
}
