#include "raw_subscriber.h"

#include <chrono>
#include <typeinfo>

#include <boost/make_shared.hpp>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <ros/subscription_callback_helper.h>

namespace pnlidar::roslive {

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

namespace {

// roscpp's hook between the wire and a callback: we keep the bytes instead of deserializing.
class RawHelper : public ros::SubscriptionCallbackHelper {
 public:
  explicit RawHelper(RawSubscriber::Callback cb) : cb_(std::move(cb)) {}

  ros::VoidConstPtr deserialize(const ros::SubscriptionCallbackHelperDeserializeParams& p) override {
    auto m = boost::make_shared<RawMessage>();
    m->received = steady_seconds();
    m->bytes.assign(p.buffer, p.buffer + p.length);
    if (p.connection_header) {
      auto type = p.connection_header->find("type");
      if (type != p.connection_header->end()) m->datatype = type->second;
    }
    return m;
  }

  void call(ros::SubscriptionCallbackHelperCallParams& params) override {
    const auto& msg = params.event.getConstMessage();
    if (!msg) return;
    auto raw = boost::static_pointer_cast<const RawMessage>(msg);
    // Hand over a std::shared_ptr that keeps the boost one alive.
    cb_(std::shared_ptr<const RawMessage>(raw.get(), [raw](const RawMessage*) mutable { raw.reset(); }));
  }

  const std::type_info& getTypeInfo() override { return typeid(RawMessage); }
  bool isConst() override { return true; }
  bool hasHeader() override { return false; }

 private:
  RawSubscriber::Callback cb_;
};

}  // namespace

struct RawSubscriber::Impl {
  ros::CallbackQueue queue;
  std::unique_ptr<ros::NodeHandle> node;
  ros::Subscriber subscriber;
  std::unique_ptr<ros::AsyncSpinner> spinner;
  std::string topic;
};

RawSubscriber::RawSubscriber(const std::string& topic, std::uint32_t queue, Callback on_message)
    : impl_(std::make_unique<Impl>()) {
  impl_->node = std::make_unique<ros::NodeHandle>();
  impl_->node->setCallbackQueue(&impl_->queue);
  ros::SubscribeOptions ops;
  ops.topic = topic;
  ops.queue_size = queue;
  ops.md5sum = "*";
  ops.datatype = "*";
  ops.helper = boost::make_shared<RawHelper>(std::move(on_message));
  ops.callback_queue = &impl_->queue;
  ops.transport_hints = ros::TransportHints().tcpNoDelay();
  impl_->subscriber = impl_->node->subscribe(ops);
  impl_->topic = impl_->subscriber.getTopic();
  impl_->spinner = std::make_unique<ros::AsyncSpinner>(1, &impl_->queue);
  impl_->spinner->start();
}

RawSubscriber::~RawSubscriber() {
  impl_->spinner->stop();
  impl_->subscriber.shutdown();
}

const std::string& RawSubscriber::topic() const { return impl_->topic; }
std::uint32_t RawSubscriber::publishers() const { return impl_->subscriber.getNumPublishers(); }

}  // namespace pnlidar::roslive
