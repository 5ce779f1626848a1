// The first corpus of each fuzz entry, made from the project's own test material: the shipped
// and the bad graphs, the reference recordings (whole, cut short, with a flipped byte), every
// message in them as CDR, and the live protocol's messages.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace cohort::fuzz {

/// Entry name (as in entries.h) -> its seed inputs, read from the source tree at `source_dir`.
std::map<std::string, std::vector<std::vector<std::uint8_t>>> seeds(const std::string& source_dir);

}  // namespace cohort::fuzz
