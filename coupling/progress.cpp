#include "coupling/progress.hpp"

#include <algorithm>
#include <unistd.h>

namespace proppant {

Progress::Progress(double end_time, double log_every_s, std::FILE* out)
    : end_time_(end_time), log_every_(log_every_s), out_(out), tty_(::isatty(::fileno(out)) == 1),
      t0_(std::chrono::steady_clock::now()) {}

double Progress::wall() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
}

void Progress::update(double sim_time, const std::string& extra) {
  const double w = wall();
  if (w - last_print_ < (tty_ ? 0.5 : log_every_)) return;
  last_print_ = w;
  print(sim_time, extra, false);
}

void Progress::finish(double sim_time, const std::string& extra) { print(sim_time, extra, true); }

void Progress::print(double sim_time, const std::string& extra, bool final) {
  const double w = wall();
  const double frac = end_time_ > 0 ? std::min(1.0, sim_time / end_time_) : 1.0;
  const double eta = frac > 0 ? w * (1 - frac) / frac : 0;
  char line[256];
  std::snprintf(line, sizeof line, "t = %.4g s / %.4g s (%5.1f%%)  wall %.1f s  ETA %.1f s%s%s", sim_time,
                end_time_, 100 * frac, w, final ? 0.0 : eta, extra.empty() ? "" : "  ", extra.c_str());
  if (tty_) std::fprintf(out_, "\r%-100s%s", line, final ? "\n" : "");
  else std::fprintf(out_, "%s\n", line);
  std::fflush(out_);
}

}  // namespace proppant
