#include "pnlidar/classifiers/classifier_stage.h"

#include <atomic>
#include <algorithm>
#include <cmath>
#include <deque>
#include <filesystem>
#include <limits>
#include <optional>
#include <stdexcept>

#include "pnlidar/classify/gate.h"
#include "pnlidar/classify/model_file.h"
#include "pnlidar/learning/sample_files.h"
#include "pnlidar/types/detections.h"
#include "pnlidar/types/features.h"
#include "pnlidar/types/samples.h"
#include "saved_models.h"
#include "training.h"

namespace pnlidar::classifiers {

ClassifierBackend::~ClassifierBackend() = default;

void declare_classifier(Contract& c, std::string doc) {
  c.doc(std::move(doc)).category(Category::Classifier);
  c.input<FeatureMatrix>("features", "one feature row per cluster");
  c.output<Detections>("detections",
                       "P(human) and the decision for every row (NaN and not human while there is no model)");
  c.reads<TrainingSet>("training_set", "each new set is trained on; its model replaces the current one when ready");
  c.publishes<ClassifierModel>("model", "every model this stage loads or uses, for learners and evaluators");
  c.publishes<EarlierModels>("earlier_models", "resumed runs: the models the earlier run trained, read back from "
                                                "its round files, for evaluators to score too");
  c.publishes<ModelVerdict>("gate", "the decision on every model trained from a training set: used or not, with "
                                    "both models' scores on the set's validation samples");
  c.path("model").doc("a model file (pnlidar.model/v1) to load at open; empty: none");
  c.path("training_samples")
      .doc("LIBSVM-format samples (\"+1 1:v 2:v ...\") with a sidecar <file>.json {signature, dimension}, "
           "trained on at open; empty: none");
  c.param<double>("threshold", 0.5).range(0, 1).unit("probability").doc("a cluster is human when P(human) > threshold");
  c.param<bool>("save_models", true)
      .doc("with an output folder, write every model to <output>/models/<stage>/round_<k>.json and latest.json");
  c.param<std::int64_t>("model_lag", 1).range(0, 1000000).unit("frames")
      .doc("deterministic runs: a model trained on a set first seen at frame F is used from frame F + model_lag "
           "(waiting for the training if need be); other runs swap it in as soon as it is ready");
  c.param<bool>("gate", true)
      .doc("a model trained on a set that carries validation samples (TrainingSet::validation, of both classes) "
           "replaces the model in use only if it scores no worse on them (gate_score, gate_tolerance); "
           "false: every trained model is used, as in the paper");
  c.param("gate_score", "ap").choices({"ap", "log_likelihood"})
      .doc("what the gate compares: ap, the average precision of P(human) on the validation samples; "
           "log_likelihood, their mean log P(true label), which still tells models apart when both rank them perfectly");
  c.param<double>("gate_tolerance", 0.0).range(0, 1).unit("AP, or nats with log_likelihood")
      .doc("how much lower than the model in use a new model may score on the validation samples and still be used");
  c.param("balance", "subsample").choices({"subsample", "none"})
      .doc("subsample: train on all of the smaller class and a seeded random subset of the larger (1:1); "
           "none: on every sample");
}

void validate_classifier(const Params& p, std::vector<ParamIssue>& issues) {
  if (!p.get<std::string>("model").empty() && !p.get<std::string>("training_samples").empty())
    issues.push_back({"training_samples", "give either model (load a file) or training_samples (train at open), not both"});
}

namespace {

// What a background training hands back to the frame thread.
struct JobResult {
  std::shared_ptr<const ScaledModel> model;
  double score_new = std::numeric_limits<double>::quiet_NaN();  // on the set's validation samples
  double score_against = std::numeric_limits<double>::quiet_NaN();  // the model in use at submission
  nlohmann::json record;
  std::string file_text;  // the model file, made in the task; latest.json gets it if the model is used
  std::string error;
  bool superseded = false;
};

struct Job {
  std::int64_t round = 0;
  std::uint64_t order = 0;      // submission order, for latest.json
  std::uint64_t due_frame = 0;  // deterministic runs: the frame that uses its model
  std::shared_ptr<const TrainingSet> set;
  std::shared_ptr<const ScaledModel> against;  // the model in use when it was submitted
  TaskHandle handle;
  std::shared_ptr<JobResult> result;
};

// What the tasks share with the stage; kept alive by them.
struct Shared {
  std::shared_ptr<const ClassifierBackend> backend;
  classify::Balance balance = classify::Balance::Subsample;
  bool deterministic = true;
  Logger log;
  std::atomic<std::uint64_t> newest_order{0};
  ModelSaver saver;
  bool gate = true;
  bool gate_log_likelihood = false;
  double gate_tolerance = 0;
};

// Average precision of `model` on `rows` (or their mean log-likelihood); NaN without validation
// rows of both classes.
double validation_score(const ClassifierModel* model, const LabelledRows& rows, bool log_likelihood) {
  if (!model || rows.positives() == 0 || rows.negatives() == 0) return std::numeric_limits<double>::quiet_NaN();
  std::vector<float> p(rows.rows());
  model->predict(rows.values, p);
  return log_likelihood ? classify::mean_log_likelihood(p, rows.labels) : classify::average_precision(p, rows.labels);
}

std::string signature_clash(const std::string& what, const std::string& has, const std::string& features) {
  return what + " was made for features '" + has + "', but input 'features' carries '" + features +
         "'; a model of another feature set is never used";
}

}  // namespace

struct ClassifierStage::State {
  std::shared_ptr<ClassifierBackend> backend;
  std::shared_ptr<Shared> shared;
  std::string name;
  std::uint64_t seed = 0;
  float threshold = 0.5f;
  std::uint64_t lag = 1;
  bool deterministic = true;

  // The feature set this stage serves: announced by the producer at open, else the first
  // FeatureMatrix's.
  std::string signature;
  std::uint32_t dimension = 0;
  bool announced = false;

  std::shared_ptr<const ScaledModel> model, initial_model;
  std::string source = "none", initial_source = "none";
  Resource<TrainingSet> training_set;
  Resource<ClassifierModel> model_out;
  Resource<ModelVerdict> verdict_out;
  std::uint64_t seen_version = 0;
  std::deque<Job> jobs;
  std::uint64_t next_order = 1;

  nlohmann::json rounds = nlohmann::json::array();
  nlohmann::json failures = nlohmann::json::array();
  std::uint64_t rounds_rejected = 0;
  // Resumed: the round of the model read back; sets of no later round are not trained again.
  std::optional<std::int64_t> resumed_round;
  nlohmann::json skipped_rounds = nlohmann::json::array();
  std::uint64_t frames = 0, frames_without_model = 0;
  std::shared_ptr<const ModelVerdict> last_verdict;

  void read_settings(StageContext& ctx, const Params& p) {
    backend->configure(p);
    name = ctx.name();
    seed = ctx.seed();
    threshold = p.get<float>("threshold");
    lag = p.get<std::uint64_t>("model_lag");
    deterministic = ctx.deterministic();
    training_set = ctx.resource<TrainingSet>("training_set");
    model_out = ctx.resource<ClassifierModel>("model");
    verdict_out = ctx.resource<ModelVerdict>("gate");

    shared = std::make_shared<Shared>();
    shared->backend = backend;
    shared->balance = classify::parse_balance(p.get<std::string>("balance"));
    shared->deterministic = deterministic;
    shared->gate = p.get<bool>("gate");
    shared->gate_tolerance = p.get<double>("gate_tolerance");
    shared->gate_log_likelihood = p.get<std::string>("gate_score") == "log_likelihood";
    shared->log = ctx.log();
    if (p.get<bool>("save_models") && !ctx.output_dir().empty())
      shared->saver.open(ctx.output_dir() / "models" / ctx.name(), ctx.log());
  }

  void read_announcement(StageContext& ctx) {
    if (const auto features = ctx.input_features("features")) {
      signature = features->signature;
      dimension = features->dimension;
      announced = true;
    }
  }

  // Why a model or samples of `has` (dimension `dim`) cannot serve the announced features; empty if they can.
  std::string announced_clash(const std::string& what, const std::string& has, std::uint32_t dim) const {
    if (!announced) return {};  // checked against the first FeatureMatrix instead
    if (has != signature) return signature_clash(what, has, signature) + " (as its producer announced)";
    if (dimension != 0 && dim != dimension)
      return what + " has dimension " + std::to_string(dim) + ", but input 'features' has " + std::to_string(dimension);
    return {};
  }

  // The newest model the earlier run saved replaces what `model` or `training_samples` would give.
  void resume_from(StageContext& ctx, const std::filesystem::path& latest) {
    const std::string what = "the model to resume from, " + latest.string();
    std::shared_ptr<ScaledModel> m;
    try {
      m = load_model_file(*backend, latest);
    } catch (const std::exception& e) {
      throw std::runtime_error("resuming: " + std::string(e.what()));
    }
    if (std::string clash = announced_clash(what, m->signature, m->dimension); !clash.empty())
      throw std::runtime_error(clash);
    resumed_round = m->round;
    initial_source = "resumed:" + latest.string();
    shared->log.info("resumed from the model of round {} ({})", m->round, latest.string());
    use(m, initial_source);
    publish_earlier_models(ctx);
  }

  void load_model(const std::string& file) {
    std::shared_ptr<ScaledModel> m;
    try {
      m = load_model_file(*backend, file);
    } catch (const std::exception& e) {
      throw ParamError("model", e.what());
    }
    if (std::string clash = announced_clash("model file '" + file + "'", m->signature, m->dimension); !clash.empty())
      throw ParamError("model", clash);
    shared->saver.save(*m, 0);
    initial_source = "file:" + file;
    use(m, initial_source);
  }

  void train_on_samples(const std::string& file) {
    TrainingResult t;
    try {
      const sample_files::SampleTable samples = sample_files::read(file);
      const sample_files::Sidecar& about = samples.about;
      if (std::string clash = announced_clash("training samples '" + file + "'", about.signature, about.dimension);
          !clash.empty())
        throw ParamError("training_samples", clash);
      TrainingSource src{"training samples '" + file + "'", about.signature, about.dimension, samples.values,
                         samples.labels};
      t = train_model(*backend, src, shared->balance, classify::mix_seed(seed, 0), 0, {});
    } catch (const ParamError&) {
      throw;
    } catch (const std::exception& e) {
      throw ParamError("training_samples", e.what());
    }
    shared->saver.save(*t.model, 0);
    nlohmann::json record = round_record(*t.model, t.train_ms);
    record["used_from_frame"] = 0;
    rounds.push_back(std::move(record));
    initial_source = "training_samples:" + file;
    use(t.model, initial_source);
  }

  void use(std::shared_ptr<const ScaledModel> m, std::string from) {
    model = std::move(m);
    source = std::move(from);
    if (model_out) model_out.publish(model);
  }

  void finish(Job& job, std::optional<std::uint64_t> frame) {
    job.handle.wait();
    const JobResult& r = *job.result;
    if (job.handle.cancelled() && !r.model) {
      failures.push_back({{"round", job.round}, {"reason", "cancelled before it ran"}});
      shared->log.warn("training of round {} was cancelled; the current model stays", job.round);
      return;
    }
    if (r.superseded) {
      failures.push_back({{"round", job.round}, {"reason", "superseded by a newer training set before it started"}});
      return;
    }
    if (!r.error.empty() || !r.model) {
      const std::string why = r.error.empty() ? "no model" : r.error;
      failures.push_back({{"round", job.round}, {"reason", why}});
      shared->log.warn("training of round {} failed; the current model stays: {}", job.round, why);
      return;
    }
    const ModelVerdict& verdict = judge(job, r);
    nlohmann::json record = r.record;
    record["accepted"] = verdict.accepted;
    record["gate"] = verdict.to_json();
    record["used_from_frame"] = frame && verdict.accepted ? nlohmann::json(*frame) : nlohmann::json(nullptr);
    rounds.push_back(std::move(record));
    if (verdict.accepted) {
      if (std::string err = shared->saver.save_latest(r.model->round, r.file_text, job.order); !err.empty())
        rounds.back()["save_error"] = err;
      use(r.model, "training_set");
    } else {
      ++rounds_rejected;
      shared->log.info("round {} not used: its model scores {:.4f} on {} validation samples, the one in use (round {}) "
                       "{:.4f}",
                       job.round, verdict.score_new, verdict.validation_positives + verdict.validation_negatives,
                       verdict.round_in_use, verdict.score_old);
    }
    if (verdict_out) verdict_out.publish(last_verdict);
  }

  // The gate's decision on a trained model, against the model in use now.
  const ModelVerdict& judge(const Job& job, const JobResult& r) {
    auto v = std::make_shared<ModelVerdict>();
    v->round = job.round;
    v->candidate = r.model;
    const LabelledRows& validation = job.set->validation;
    v->validation_positives = validation.positives();
    v->validation_negatives = validation.negatives();
    if (shared->gate) {
      v->score_new = r.score_new;
      // Scored in the task against the model of its submission; another one may have come in since.
      v->score_old = model == job.against ? r.score_against : validation_score(model.get(), validation, shared->gate_log_likelihood);
      const classify::GateDecision d = classify::decide(v->score_old, v->score_new, shared->gate_tolerance);
      v->accepted = d.accepted;
      v->reason = d.reason;
    } else {
      v->reason = "gate off";
    }
    v->round_in_use = v->accepted ? job.round : (model ? model->round : -1);
    last_verdict = v;
    return *v;
  }

  // Every round file of the earlier run. One that cannot be read is left out with a warning: it
  // only costs that round's report, never the run.
  void publish_earlier_models(StageContext& ctx) {
    auto earlier = std::make_shared<EarlierModels>();
    for (const auto& [round, file] : shared->saver.round_files()) {
      try {
        earlier->models.push_back(load_model_file(*backend, file));
      } catch (const std::exception& e) {
        shared->log.warn("the earlier run's model of round {} is left out of its report: {}", round, e.what());
      }
    }
    ctx.resource<EarlierModels>("earlier_models").publish(std::move(earlier));
  }

  void install_finished(std::uint64_t frame) {
    while (!jobs.empty() && jobs.front().handle.done()) {
      finish(jobs.front(), frame);
      jobs.pop_front();
    }
  }

  void install_due(std::uint64_t frame) {
    while (!jobs.empty() && jobs.front().due_frame <= frame) {
      finish(jobs.front(), frame);
      jobs.pop_front();
    }
  }

  void finish_all(bool use_models) {
    while (!jobs.empty()) {
      if (use_models) {
        finish(jobs.front(), std::nullopt);
      } else {
        jobs.front().handle.wait();
      }
      jobs.pop_front();
    }
  }

  void settle_signature(const FeatureMatrix& f) {
    if (signature.empty()) signature = f.signature;
    if (dimension == 0) dimension = f.dimension;
    if (f.signature != signature || f.dimension != dimension) {
      throw std::runtime_error("input 'features' carries '" + f.signature + "' (dimension " +
                               std::to_string(f.dimension) + ") but " +
                               (announced ? "its producer announced '" : "earlier frames carried '") + signature +
                               "' (dimension " + std::to_string(dimension) + ")");
    }
    if (model && (model->signature != f.signature || model->dimension != f.dimension))
      throw std::runtime_error(signature_clash("the model (" + source + ", round " + std::to_string(model->round) + ")",
                                               model->signature, f.signature));
  }

  void take_new_training_set(TaskQueue& tasks, std::uint64_t frame) {
    if (!training_set || training_set.version() == seen_version) return;
    seen_version = training_set.version();
    std::shared_ptr<const TrainingSet> set = training_set.get();
    if (!set) return;
    if (set->signature != signature || set->dimension != dimension)
      throw std::runtime_error(signature_clash("training set round " + std::to_string(set->round), set->signature,
                                               signature));
    if (resumed_round && std::int64_t(set->round) <= *resumed_round) {
      skipped_rounds.push_back(set->round);
      shared->log.info("training set round {} is not trained: the resumed model is of round {}", set->round,
                       *resumed_round);
      return;
    }
    Job job;
    job.round = std::int64_t(set->round);
    job.order = next_order++;
    job.due_frame = frame + lag;
    job.result = std::make_shared<JobResult>();
    job.set = set;
    job.against = model;
    shared->newest_order = job.order;
    const std::uint64_t round_seed = classify::mix_seed(seed, set->round);
    job.handle = tasks.submit(
        name + ": train round " + std::to_string(set->round),
        [sh = shared, set, against = model, result = job.result, order = job.order, round_seed](std::stop_token stop) {
          if (!sh->deterministic && sh->newest_order.load() > order) {
            result->superseded = true;
            return;
          }
          try {
            std::vector<std::int64_t> groups;
            if (set->origins.size() == set->rows())
              for (std::size_t k = 0; k < set->rows(); ++k)  // a row of no track is an object of its own
                groups.push_back(set->origins[k].track >= 0 ? set->origins[k].track : -1 - std::int64_t(k));
            TrainingSource src{"training set round " + std::to_string(set->round), set->signature, set->dimension,
                               set->values, set->labels, groups};
            TrainingResult t = train_model(*sh->backend, src, sh->balance, round_seed, std::int64_t(set->round), stop);
            result->record = round_record(*t.model, t.train_ms);
            if (sh->gate) {
              result->score_new = validation_score(t.model.get(), set->validation, sh->gate_log_likelihood);
              result->score_against = validation_score(against.get(), set->validation, sh->gate_log_likelihood);
            }
            // Every trained model is kept; latest.json names only a model that was used.
            if (sh->saver.enabled()) result->file_text = ModelSaver::file_text(*t.model);
            if (std::string err = sh->saver.save_round(t.model->round, result->file_text); !err.empty())
              result->record["save_error"] = err;
            result->model = std::move(t.model);
          } catch (const std::exception& e) {
            result->error = e.what();
          }
        },
        OnClose::Finish);
    jobs.push_back(std::move(job));
  }
};

ClassifierStage::ClassifierStage(std::shared_ptr<ClassifierBackend> backend) : s_(std::make_unique<State>()) {
  s_->backend = std::move(backend);
}

ClassifierStage::~ClassifierStage() {
  // Normally close() did this; tasks keep only shared state, but never leave one running.
  if (s_) s_->finish_all(false);
}

void ClassifierStage::open(StageContext& ctx, const Params& p) {
  State& s = *s_;
  s.read_settings(ctx, p);
  s.read_announcement(ctx);
  if (!ctx.resuming()) s.shared->saver.remove_earlier_models();
  const std::filesystem::path latest = s.shared->saver.latest_path();
  if (ctx.resuming() && s.shared->saver.enabled() && std::filesystem::exists(latest)) s.resume_from(ctx, latest);
  else if (const std::string file = p.get<std::string>("model"); !file.empty()) s.load_model(file);
  else if (const std::string file = p.get<std::string>("training_samples"); !file.empty()) s.train_on_samples(file);
  s.initial_model = s.model;
}

void ClassifierStage::process(FrameContext& f) {
  State& s = *s_;
  std::shared_ptr<const FeatureMatrix> features = f.in_ptr<FeatureMatrix>("features");
  if (!features) throw std::runtime_error("no FeatureMatrix on input 'features'");
  const std::uint64_t frame = f.index();
  s.settle_signature(*features);
  if (!s.deterministic) s.install_finished(frame);
  s.take_new_training_set(f.stage().tasks(), frame);
  if (s.deterministic) s.install_due(frame);
  s.settle_signature(*features);  // a model swapped in now must fit this frame too

  const std::size_t n = features->rows();
  if (features->values.size() != n * features->dimension)
    throw std::runtime_error("input 'features': " + std::to_string(features->values.size()) +
                             " values are not whole rows of dimension " + std::to_string(features->dimension));
  auto& out = f.emplace<Detections>("detections");
  out.header = features->header;
  out.clusters = features->clusters;
  out.features = features;
  out.threshold = s.threshold;
  out.classifier = std::string(s.backend->family());
  out.human.assign(n, 0);
  ++s.frames;
  if (!s.model) {
    out.probability.assign(n, std::numeric_limits<float>::quiet_NaN());
    out.model_round = -1;
    ++s.frames_without_model;
    return;
  }
  out.model_round = s.model->round;
  out.probability.resize(n);
  s.model->predict(features->values, out.probability);
  for (std::size_t k = 0; k < n; ++k) out.human[k] = out.probability[k] > s.threshold;
}

void ClassifierStage::close(StageContext&) {
  // A training still running is finished, not cancelled: its task saves its model.
  s_->finish_all(true);
}

void ClassifierStage::reset() {
  State& s = *s_;
  s.finish_all(false);
  s.model = s.initial_model;
  s.source = s.initial_source;
  if (s.training_set) s.seen_version = s.training_set.version();
}

nlohmann::json ClassifierStage::metrics() const {
  const State& s = *s_;
  return {{"kind", "classifier"},
          {"family", std::string(s.backend->family())},
          {"model_source", s.source},
          {"current_round", s.model ? s.model->round : -1},
          {"rounds_trained", s.rounds.size()},
          {"rounds_rejected", s.rounds_rejected},
          {"rounds", s.rounds},
          {"failed", s.failures},
          {"frames", s.frames},
          {"frames_without_model", s.frames_without_model},
          {"resumed_from_round", s.resumed_round ? nlohmann::json(*s.resumed_round) : nlohmann::json(nullptr)},
          {"skipped_rounds", s.skipped_rounds}};
}

}  // namespace pnlidar::classifiers
