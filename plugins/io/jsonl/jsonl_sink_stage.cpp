// sinks.jsonl: one JSON line per frame for whatever a stream carries (ground truth,
// clusters, and later detections and tracks), for tools outside the framework.

#include <cstdio>

#include <fmt/format.h>

#include "pnlidar/plugin.h"

namespace pnlidar::plugins {

class JsonLinesSink : public Stage {
 public:
  static void declare(Contract& c) {
    c.doc("Writes each frame's payload as one JSON line").category(Category::Sink);
    c.input_any("in", "any payload; written through its to_json()");
    c.param("file", "").doc("file under the run's output folder (default: <instance>.jsonl)");
  }
  void open(StageContext& ctx, const Params& p) override {
    if (ctx.output_dir().empty()) {
      ctx.log().warn("no --output folder: nothing is written");
      return;
    }
    std::string name = p.get<std::string>("file");
    path_ = ctx.output_dir() / (name.empty() ? ctx.name() + ".jsonl" : name);
    std::filesystem::create_directories(path_.parent_path());
    out_ = std::fopen(path_.c_str(), "w");
    if (!out_) throw ParamError("file", fmt::format("{}: cannot be written", path_.string()));
  }
  void process(FrameContext& f) override {
    if (!out_) return;
    nlohmann::json line = f.in_packet("in")->to_json();
    line["frame"] = f.index();
    std::string text = line.dump();
    text += '\n';
    // One line per frame, flushed at once: a run that dies later keeps every frame so far.
    if (std::fwrite(text.data(), 1, text.size(), out_) != text.size() || std::fflush(out_) != 0)
      throw std::runtime_error(path_.string() + ": write failed");
  }
  void close(StageContext&) override {
    if (out_) std::fclose(out_);
    out_ = nullptr;
  }
  ~JsonLinesSink() override {
    if (out_) std::fclose(out_);
  }

 private:
  std::filesystem::path path_;
  std::FILE* out_ = nullptr;
};

}  // namespace pnlidar::plugins

PNLIDAR_PLUGIN(io_jsonl, "JSON-lines sink for any payload") {
  registrar.add<pnlidar::plugins::JsonLinesSink>("sinks.jsonl");
}
