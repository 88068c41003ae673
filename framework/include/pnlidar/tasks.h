#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>

#include "pnlidar/export.h"

namespace pnlidar {

// What happens to a background task when the pipeline closes before it has finished.
enum class OnClose {
  Finish,  // close() waits for it to complete (e.g. a retraining round that must be saved)
  Cancel,  // stop is requested through its stop_token; close() waits for it to return
};

class TaskState;

// A handle on one submitted task. Copies share the task.
class PNLIDAR_API TaskHandle {
 public:
  TaskHandle() = default;
  explicit TaskHandle(std::shared_ptr<TaskState> s) : state_(std::move(s)) {}

  bool valid() const { return state_ != nullptr; }
  bool done() const;
  // Blocks until the task finished or was cancelled before it started.
  void wait() const;
  // The task's exception message, if it threw.
  std::optional<std::string> error() const;
  bool cancelled() const;

 private:
  std::shared_ptr<TaskState> state_;
};

// The pipeline's background workers. Tasks run in submission order on worker threads,
// never on the frame thread, so frames keep flowing while, say, a classifier retrains.
// An exception in a task is caught, logged with the stage name and kept in its handle.
class PNLIDAR_API TaskQueue {
 public:
  virtual ~TaskQueue();
  virtual TaskHandle submit(std::string name, std::function<void(std::stop_token)> job,
                            OnClose on_close = OnClose::Finish) = 0;
};

}  // namespace pnlidar
