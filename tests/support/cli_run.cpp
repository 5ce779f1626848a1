#include "tests/support/cli_run.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace cohort::testing {

std::string cohort_binary() {
  return std::string(COHORT_BINARY_DIR) + "/cohort";
}

CliResult run_cohort(const std::string& args) {
  return run_cohort_in("", args);
}

CliResult run_cohort_in(const std::string& dir, const std::string& args) {
  static int calls = 0;
  const std::string err_file = scratch_path("cohort_stderr", std::to_string(++calls) + ".txt");
  const std::string cd = dir.empty() ? "" : "cd '" + dir + "' && ";
  const std::string cmd = cd + "'" + cohort_binary() + "' " + args + " 2>'" + err_file + "'";
  CliResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = read_file(err_file);
  std::filesystem::remove(err_file);
  return r;
}

std::string scratch_path(const std::string& prefix, const std::string& name) {
  return ::testing::TempDir() + prefix + "_" + std::to_string(getpid()) + "_" + name;
}

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace cohort::testing
