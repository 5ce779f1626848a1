#include "framework/dds/topic_name.h"

#include <cctype>
#include <stdexcept>

namespace cohort::dds {
namespace {

bool word_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

}  // namespace

std::string dds_topic_name(const std::string& channel) {
  const std::size_t dot = channel.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == channel.size())
    throw std::invalid_argument("'" + channel + "' is not a channel name (component.port)");
  std::string out = "cohort/";
  for (std::size_t i = 0; i < dot; ++i) {
    const char c = channel[i];
    if (c == '-') {
      out += '/';
    } else if (word_char(c)) {
      out += c;
    } else {
      throw std::invalid_argument("channel '" + channel +
                                  "': a component name for DDS holds letters, digits, '_' and '-'");
    }
  }
  out += '/';
  for (std::size_t i = dot + 1; i < channel.size(); ++i) {
    if (!word_char(channel[i]))
      throw std::invalid_argument("channel '" + channel +
                                  "': a port name for DDS holds letters, digits and '_'");
    out += channel[i];
  }
  return out;
}

std::optional<std::string> channel_of_dds_topic(const std::string& dds_topic) {
  const std::string prefix = "cohort/";
  if (dds_topic.compare(0, prefix.size(), prefix) != 0) return std::nullopt;
  const std::string rest = dds_topic.substr(prefix.size());
  const std::size_t last = rest.rfind('/');
  if (last == std::string::npos || last == 0 || last + 1 == rest.size()) return std::nullopt;
  std::string channel;
  for (std::size_t i = 0; i < rest.size(); ++i) {
    const char c = rest[i];
    if (i == last) {
      channel += '.';
    } else if (c == '/') {
      if (i == 0 || rest[i - 1] == '/') return std::nullopt;  // an empty segment
      channel += '-';
    } else if (word_char(c)) {
      channel += c;
    } else {
      return std::nullopt;
    }
  }
  if (channel[last - 1] == '-') return std::nullopt;  // "a//port"
  return channel;
}

}  // namespace cohort::dds
