// One client of the live server, as the server thread keeps it: its subscriptions and the
// samples held back while it is slow. A client whose socket has more than a bound of bytes
// waiting is slow: its further samples are held, one per channel, each replacing the one before
// (the latest sample of every channel survives; the others are counted as dropped), and sent
// when its socket drains. So a client that never reads costs at most that bound plus one sample
// per channel, and never the run loop anything.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace cohort::live {

class ClientQueue {
 public:
  /// `topics`: the number of topic slots (channel k is topic k).
  explicit ClientQueue(std::size_t topics);

  /// Adds subscription `id` on `topic`; false with a reason when the id is in use, the topic
  /// unknown or already subscribed by this client.
  bool subscribe(std::uint32_t id, int topic, std::string& error);
  /// Ends subscription `id`; returns its topic, or -1 when there is no such subscription.
  int unsubscribe(std::uint32_t id);
  /// The subscription id on `topic`, or -1.
  std::int64_t subscription(int topic) const;
  /// Topics subscribed, for cleaning up after a disconnect.
  std::vector<int> subscribed_topics() const;

  /// Keeps `frame` (a whole Message Data frame) as the one held for `topic`, replacing (and
  /// counting as dropped) any held before; returns true when it replaced one.
  bool hold(int topic, std::string_view frame);
  bool holding(int topic) const { return held_[static_cast<std::size_t>(topic)].held; }
  bool holding_any() const { return !order_.empty(); }
  /// Passes held frames, oldest held first, to send(frame) while it returns true, releasing each
  /// one passed; stops at the first false.
  template <class Send>
  void release(Send&& send) {
    std::size_t i = 0;
    for (; i < order_.size(); ++i) {
      Held& h = held_[static_cast<std::size_t>(order_[i])];
      if (!send(std::string_view(h.frame))) break;
      h.held = false;
    }
    order_.erase(order_.begin(), order_.begin() + static_cast<std::ptrdiff_t>(i));
  }
  std::uint64_t dropped() const { return dropped_; }

 private:
  struct Held {
    bool held = false;
    std::string frame;
  };
  std::vector<std::int64_t> sub_of_topic_;  // -1: none
  std::vector<Held> held_;                  // by topic
  std::vector<int> order_;                  // topics with a held frame, oldest first
  std::uint64_t dropped_ = 0;
};

}  // namespace cohort::live
