#include "task_pool.h"

#include <algorithm>

namespace pnlidar {

void TaskState::finish(std::optional<std::string> err, bool was_cancelled) {
  {
    std::lock_guard lock(mutex);
    error = std::move(err);
    cancelled = was_cancelled;
    finished = true;
    job = nullptr;  // drop captures as soon as possible
  }
  cv.notify_all();
}

bool TaskHandle::done() const {
  std::lock_guard lock(state_->mutex);
  return state_->finished;
}
void TaskHandle::wait() const {
  std::unique_lock lock(state_->mutex);
  state_->cv.wait(lock, [&] { return state_->finished; });
}
std::optional<std::string> TaskHandle::error() const {
  std::lock_guard lock(state_->mutex);
  return state_->error;
}
bool TaskHandle::cancelled() const {
  std::lock_guard lock(state_->mutex);
  return state_->cancelled;
}

TaskPool::TaskPool(int workers) : workers_(std::max(1, workers)) {}
TaskPool::~TaskPool() { shutdown(); }

void TaskPool::enqueue(std::shared_ptr<TaskState> task, const Logger* log) {
  std::lock_guard lock(mutex_);
  if (closing_) {
    task->finish(std::string("the pipeline is closing; task not started"), true);
    return;
  }
  // Threads start on first use: most pipelines never submit anything.
  if (threads_.empty())
    for (int i = 0; i < workers_; ++i) threads_.emplace_back([this](std::stop_token st) { work(st); });
  queue_.push_back({std::move(task), log});
  cv_.notify_one();
}

std::size_t TaskPool::pending() const {
  std::lock_guard lock(mutex_);
  return queue_.size() + running_.size();
}

void TaskPool::work(std::stop_token pool_stop) {
  for (;;) {
    Item item;
    {
      std::unique_lock lock(mutex_);
      cv_.wait(lock, pool_stop, [&] { return !queue_.empty(); });
      if (queue_.empty()) return;  // stop requested and nothing left
      item = std::move(queue_.front());
      queue_.pop_front();
      running_.push_back(item.task);
    }
    std::optional<std::string> err;
    try {
      item.task->job(item.task->stop.get_token());
    } catch (const std::exception& e) {
      err = e.what();
    } catch (...) {
      err = "unknown exception";
    }
    if (err) item.log->error("background task '{}' failed: {}", item.task->name, *err);
    bool cancelled = item.task->stop.stop_requested();
    item.task->finish(std::move(err), cancelled);
    std::lock_guard lock(mutex_);
    running_.erase(std::find(running_.begin(), running_.end(), item.task));
  }
}

void TaskPool::shutdown() {
  std::deque<Item> dropped;
  {
    std::lock_guard lock(mutex_);
    if (closing_ && threads_.empty()) return;
    closing_ = true;
    // Queued tasks that may be cancelled never start; the others still run.
    std::deque<Item> keep;
    for (auto& item : queue_) (item.task->on_close == OnClose::Cancel ? dropped : keep).push_back(item);
    queue_ = std::move(keep);
    for (auto& t : running_)
      if (t->on_close == OnClose::Cancel) t->stop.request_stop();
  }
  for (auto& item : dropped) item.task->finish(std::nullopt, true);
  // jthread's destructor requests stop and joins; workers drain the queue first.
  for (auto& t : threads_) t.request_stop();
  cv_.notify_all();
  threads_.clear();
}

TaskHandle StageTaskQueue::submit(std::string name, std::function<void(std::stop_token)> job,
                                  OnClose on_close) {
  auto state = std::make_shared<TaskState>();
  state->name = std::move(name);
  state->job = std::move(job);
  state->on_close = on_close;
  pool_.enqueue(state, &log_);
  return TaskHandle(state);
}

}  // namespace pnlidar
