#include "framework/live/client_queue.h"

namespace cohort::live {

ClientQueue::ClientQueue(std::size_t topics) : sub_of_topic_(topics, -1), held_(topics) {}

bool ClientQueue::subscribe(std::uint32_t id, int topic, std::string& error) {
  if (topic < 0 || static_cast<std::size_t>(topic) >= sub_of_topic_.size()) {
    error = "subscribe: no channel " + std::to_string(topic + 1);
    return false;
  }
  for (std::int64_t s : sub_of_topic_)
    if (s == static_cast<std::int64_t>(id)) {
      error = "subscribe: subscription id " + std::to_string(id) + " is in use";
      return false;
    }
  if (sub_of_topic_[static_cast<std::size_t>(topic)] >= 0) {
    error = "subscribe: channel " + std::to_string(topic + 1) + " is already subscribed";
    return false;
  }
  sub_of_topic_[static_cast<std::size_t>(topic)] = id;
  return true;
}

int ClientQueue::unsubscribe(std::uint32_t id) {
  for (std::size_t k = 0; k < sub_of_topic_.size(); ++k)
    if (sub_of_topic_[k] == static_cast<std::int64_t>(id)) {
      sub_of_topic_[k] = -1;
      if (held_[k].held) {  // what it held goes with it
        held_[k].held = false;
        for (std::size_t i = 0; i < order_.size(); ++i)
          if (order_[i] == static_cast<int>(k)) {
            order_.erase(order_.begin() + static_cast<std::ptrdiff_t>(i));
            break;
          }
      }
      return static_cast<int>(k);
    }
  return -1;
}

std::int64_t ClientQueue::subscription(int topic) const {
  return sub_of_topic_[static_cast<std::size_t>(topic)];
}

std::vector<int> ClientQueue::subscribed_topics() const {
  std::vector<int> out;
  for (std::size_t k = 0; k < sub_of_topic_.size(); ++k)
    if (sub_of_topic_[k] >= 0) out.push_back(static_cast<int>(k));
  return out;
}

bool ClientQueue::hold(int topic, std::string_view frame) {
  Held& h = held_[static_cast<std::size_t>(topic)];
  const bool replaced = h.held;
  if (replaced) {
    ++dropped_;
  } else {
    h.held = true;
    order_.push_back(topic);
  }
  h.frame.assign(frame.data(), frame.size());
  return replaced;
}

}  // namespace cohort::live
