#include "pnlidar/resources.h"

#include <stdexcept>

namespace pnlidar {

ResourceCell::ResourceCell(std::string name, std::string type)
    : name_(std::move(name)), type_(std::move(type)) {}

void ResourceCell::publish(Packet value) {
  if (value && value->type_name() != type_)
    throw std::logic_error("resource '" + name_ + "' holds " + type_ + ", not " +
                           std::string(value->type_name()));
  std::lock_guard lock(mutex_);
  pending_ = std::move(value);
  has_pending_ = true;
}

bool ResourceCell::commit() {
  std::lock_guard lock(mutex_);
  if (!has_pending_) return false;
  current_ = std::move(pending_);
  pending_.reset();
  has_pending_ = false;
  ++version_;
  return true;
}

}  // namespace pnlidar
