#include "coupling/checkpoint/run_counters.hpp"

#include <cstdlib>
#include <sstream>

namespace proppant::checkpoint {

void save_counters(Writer& w, const RunCounters& c) {
  w.add_value("run.step", c.step);
  w.add_value("run.boundary_time", c.boundary_time);
  w.add_value("run.outputs", std::int32_t(c.outputs));
  w.add_value("run.monitor_bytes", c.monitor_bytes);
  std::string pvd;
  for (const auto& [t, f] : c.pvd) pvd += round_trip_text(t) + "\t" + f + "\n";
  w.add_string("run.pvd", pvd);
  if (!c.pvd_parts.empty()) w.add_vector("run.pvd_parts", std::vector<std::int32_t>(c.pvd_parts.begin(), c.pvd_parts.end()));
}

RunCounters restore_counters(const Reader& r) {
  RunCounters c;
  c.step = r.value<std::int64_t>("run.step");
  c.boundary_time = r.value<double>("run.boundary_time");
  c.outputs = r.value<std::int32_t>("run.outputs");
  c.monitor_bytes = r.value<std::uint64_t>("run.monitor_bytes");
  if (c.step < 0 || c.outputs < 0)
    throw CheckpointError(r.where() + ": negative step (" + std::to_string(c.step) + ") or output count (" +
                          std::to_string(c.outputs) + ") in the run counters");
  std::istringstream s(r.string("run.pvd"));
  for (std::string line; std::getline(s, line);) {
    const auto tab = line.find('\t');
    if (tab == std::string::npos) throw CheckpointError(r.where() + ": malformed .pvd entry in the checkpoint");
    c.pvd.emplace_back(std::strtod(line.substr(0, tab).c_str(), nullptr), line.substr(tab + 1));
  }
  if (r.has("run.pvd_parts")) {
    const auto p = r.vector<std::int32_t>("run.pvd_parts", c.pvd.size());
    c.pvd_parts.assign(p.begin(), p.end());
  }
  return c;
}

}  // namespace proppant::checkpoint
