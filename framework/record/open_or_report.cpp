#include "framework/record/open_or_report.h"

#include <sys/stat.h>

namespace cohort::record {

bool open_or_report(const std::string& path, McapReader& reader, const std::string& command, std::FILE* err) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    std::fprintf(err, "cohort %s: error: %s: no such file\n", command.c_str(), path.c_str());
    return false;
  }
  if (S_ISDIR(st.st_mode)) {
    std::fprintf(err, "cohort %s: error: %s: is a directory, not an MCAP recording\n", command.c_str(),
                 path.c_str());
    return false;
  }
  if (!reader.open(path)) {
    std::fprintf(err, "cohort %s: error: %s\n", command.c_str(), reader.error().c_str());
    return false;
  }
  report_issues(reader, 0, err);
  return true;
}

void report_issues(const McapReader& reader, std::size_t from, std::FILE* err) {
  std::fputs(reader.issues_text(from).c_str(), err);
}

}  // namespace cohort::record
