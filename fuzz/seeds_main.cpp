// fuzz_seeds OUT: writes each entry's first corpus to OUT/<entry>/seed_<n> (fuzz/seeds.h).
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "fuzz/seeds.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_seeds OUT_DIR\n");
    return 2;
  }
  for (const auto& [entry, inputs] : cohort::fuzz::seeds(COHORT_SOURCE_DIR)) {
    const std::filesystem::path dir = std::filesystem::path(argv[1]) / entry;
    std::filesystem::create_directories(dir);
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      std::ofstream out(dir / ("seed_" + std::to_string(i)), std::ios::binary);
      out.write(reinterpret_cast<const char*>(inputs[i].data()),
                static_cast<std::streamsize>(inputs[i].size()));
    }
    std::printf("%s: %zu seeds\n", entry.c_str(), inputs.size());
  }
  return 0;
}
