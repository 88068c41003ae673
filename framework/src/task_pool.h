#pragma once

// The executor's background workers (not a public header).

#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>
#include <vector>

#include "pnlidar/log.h"
#include "pnlidar/tasks.h"

namespace pnlidar {

class TaskState {
 public:
  std::string name;
  std::function<void(std::stop_token)> job;
  OnClose on_close = OnClose::Finish;
  std::stop_source stop;
  mutable std::mutex mutex;
  mutable std::condition_variable cv;
  bool finished = false;
  bool cancelled = false;
  std::optional<std::string> error;

  void finish(std::optional<std::string> err, bool was_cancelled);
};

// One queue per stage instance so that log lines and errors name the stage; all queues of
// a pipeline share the pool's threads.
class TaskPool {
 public:
  explicit TaskPool(int workers);
  ~TaskPool();
  void enqueue(std::shared_ptr<TaskState> task, const Logger* log);
  // Cancels what may be cancelled, then waits for everything else to finish.
  void shutdown();
  std::size_t pending() const;

 private:
  struct Item {
    std::shared_ptr<TaskState> task;
    const Logger* log;
  };
  void work(std::stop_token pool_stop);

  mutable std::mutex mutex_;
  std::condition_variable_any cv_;
  std::deque<Item> queue_;
  std::vector<std::shared_ptr<TaskState>> running_;
  std::vector<std::jthread> threads_;
  int workers_;
  bool closing_ = false;
};

class StageTaskQueue final : public TaskQueue {
 public:
  StageTaskQueue(TaskPool& pool, const Logger& log) : pool_(pool), log_(log) {}
  TaskHandle submit(std::string name, std::function<void(std::stop_token)> job, OnClose on_close) override;

 private:
  TaskPool& pool_;
  const Logger& log_;
};

}  // namespace pnlidar
