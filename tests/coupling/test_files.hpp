#pragma once
// What the command-line tests of this module share: the small case files of tests/data, a fresh
// run directory per test, and the step a stopped run names.
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <string>

namespace test_files {

inline const std::string kGoodSmall = std::string(PROPPANT_TEST_DATA) + "/good_small.toml";
inline const std::string kRestartSmall = std::string(PROPPANT_TEST_DATA) + "/restart_small.toml";

// The per-process parents of out_dir, removed when the test process exits, so that repeated
// runs of the suite do not fill the temporary directory (a parent is per process because ctest
// may run several test processes at once).
class ScratchParents {
 public:
  void add(const std::filesystem::path& p) { parents_.insert(p); }
  ~ScratchParents() {
    std::error_code ec;
    for (const auto& p : parents_) std::filesystem::remove_all(p, ec);
  }

 private:
  std::set<std::filesystem::path> parents_;
};

inline ScratchParents& scratch_parents() {
  static ScratchParents parents;
  return parents;
}

// <temp>/proppant_<tag>_<pid>/<name>, removed if it exists; its parent exists and is removed at exit.
inline std::string out_dir(const std::string& tag, const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path parent = fs::temp_directory_path() / ("proppant_" + tag + "_" + std::to_string(::getpid()));
  const fs::path d = parent / name;
  fs::remove_all(d);
  fs::create_directories(parent);
  scratch_parents().add(parent);
  return d.string();
}

// The N of "after step N", which `proppant run` prints when a signal or a checkpoint stop ends it.
inline long long stopped_step(const std::string& out) {
  const std::string key = "after step ";
  const auto at = out.find(key);
  REQUIRE_MESSAGE(at != std::string::npos, out);
  const auto digits = out.find_first_not_of("0123456789", at + key.size());
  REQUIRE_MESSAGE(digits != at + key.size(), out);
  return std::stoll(out.substr(at + key.size(), digits - at - key.size()));
}

}  // namespace test_files
