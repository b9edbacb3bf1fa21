#pragma once
// Progress of a long run: on a terminal one line rewritten in place (simulated time, % done,
// wall time, ETA, particles inside); otherwise plain log lines at most every `log_every` seconds
// of wall time, so redirected output stays readable.
#include <chrono>
#include <cstdio>
#include <string>

namespace proppant {

class Progress {
 public:
  Progress(double end_time, double log_every_s = 10.0, std::FILE* out = stderr);
  // Called often; prints only when due. `extra` is appended (e.g. "particles 1234").
  void update(double sim_time, const std::string& extra = "");
  void finish(double sim_time, const std::string& extra = "");
  double wall() const;

 private:
  void print(double sim_time, const std::string& extra, bool final);
  double end_time_, log_every_;
  std::FILE* out_;
  bool tty_;
  std::chrono::steady_clock::time_point t0_;
  double last_print_ = -1e9;
};

}  // namespace proppant
