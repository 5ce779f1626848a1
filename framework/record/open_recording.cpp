#include "framework/record/open_recording.h"

#include <sys/stat.h>

namespace cohort::record {

bool open_recording(McapReader& reader, const std::string& path, const char* command, std::FILE* err) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    std::fprintf(err, "cohort %s: error: %s: no such file\n", command, path.c_str());
    return false;
  }
  if (S_ISDIR(st.st_mode)) {
    std::fprintf(err, "cohort %s: error: %s: is a directory, not an MCAP recording\n", command, path.c_str());
    return false;
  }
  if (!reader.open(path)) {
    std::fprintf(err, "cohort %s: error: %s\n", command, reader.error().c_str());
    return false;
  }
  report_new_issues(reader, path, 0, err);
  return true;
}

void report_new_issues(const McapReader& reader, const std::string& path, std::size_t already_reported,
                       std::FILE* err) {
  const auto& issues = reader.issues();
  for (std::size_t i = already_reported; i < issues.size(); ++i)
    std::fprintf(err, "warning: %s: %s\n", path.c_str(), issues[i].text.c_str());
}

}  // namespace cohort::record
