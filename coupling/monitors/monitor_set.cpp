#include "coupling/monitors/monitor_set.hpp"

#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace proppant::monitors {

namespace {

// Cuts a table back to `bytes` for a restart; refuses one shorter than that (rows lost).
void cut_back(const std::string& path, std::uint64_t bytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto have = fs::file_size(path, ec);
  if (ec || have < bytes)
    throw std::runtime_error(path + ": the table is shorter (" + std::to_string(ec ? 0 : have) +
                             " bytes) than at the checkpoint (" + std::to_string(bytes) +
                             " bytes): rows are missing, cannot append");
  fs::resize_file(path, bytes);
}

}  // namespace

MonitorSet::MonitorSet(MonitorConfig cfg, const std::string& out_dir, const MonitorResume* resume)
    : cfg_(std::move(cfg)) {
  namespace fs = std::filesystem;
  csv_path_ = (fs::path(out_dir) / "monitors.csv").string();
  dunes_path_ = (fs::path(out_dir) / "dune_profiles.csv").string();
  for (std::size_t k = 0; k < cfg_.segments.size(); ++k)
    eq_.emplace_back(cfg_.equilibrium_window, cfg_.equilibrium_tol, cfg_.equilibrium_floor);
  if (resume) {
    if (resume->equilibrium.size() != eq_.size())
      throw std::runtime_error("monitor state of " + std::to_string(resume->equilibrium.size()) + " segments, the case has " +
                               std::to_string(eq_.size()));
    for (std::size_t k = 0; k < eq_.size(); ++k) eq_[k].restore(resume->equilibrium[k]);
    cut_back(csv_path_, resume->csv_bytes);
    cut_back(dunes_path_, resume->dune_bytes);
    csv_bytes_ = resume->csv_bytes;
    dune_bytes_ = resume->dune_bytes;
    csv_.open(csv_path_, std::ios::app);
    dunes_.open(dunes_path_, std::ios::app);
    if (!csv_ || !dunes_) throw std::runtime_error("cannot write " + csv_path_ + " or " + dunes_path_);
    return;
  }
  csv_.open(csv_path_);
  dunes_.open(dunes_path_);
  if (!csv_ || !dunes_) throw std::runtime_error("cannot write " + csv_path_ + " or " + dunes_path_);
  std::ostringstream h;
  h << "time_s,step,primary_volumes_injected,injected,inside";
  for (const auto& n : cfg_.removal_names) h << ",removed_" << n;
  for (const auto& s : cfg_.segments) h << ",mass_kg_" << s.name;
  for (const auto& s : cfg_.segments)
    h << ",dune_max_m_" << s.name << ",dune_max_at_m_" << s.name << ",equilibrium_" << s.name
      << ",deposit_max_m_" << s.name << ",deposit_max_at_m_" << s.name;
  h << ",bed,rolling,suspended";
  for (const auto& n : cfg_.inlet_names) h << ",inflow_m3s_" << n;
  for (const auto& n : cfg_.outlet_names) h << ",outflow_m3s_" << n;
  h << ",pressure_drop_Pa\n";
  append(csv_, csv_path_, csv_bytes_, h.str());
  append(dunes_, dunes_path_, dune_bytes_, "time_s,segment,s_m,h_m,h_deposit_m\n");
}

MonitorResume MonitorSet::resume_state() const {
  MonitorResume r;
  r.csv_bytes = csv_bytes_;
  r.dune_bytes = dune_bytes_;
  for (const auto& e : eq_) r.equilibrium.push_back(e.state());
  return r;
}

void MonitorSet::append(std::ofstream& f, const std::string& path, std::uint64_t& bytes, const std::string& text) {
  f << text;
  if (!f.flush()) throw std::runtime_error("cannot write " + path + " (disk full?)");
  bytes += text.size();
}

const MonitorSample& MonitorSet::sample(double t, long long step, dem::DemSystem& dem, const FlowSample& flow) {
  auto& pd = dem.particles();
  MonitorSample m;
  m.time = t;
  m.counts = particle_counts(dem);
  m.flow = flow;
  BedTops tops;
  m.zones = classify_zones(cfg_.segments, pd.pos, pd.vel, pd.radius, pd.parked, cfg_.zones, pd.zone, tops);
  m.mass.assign(cfg_.segments.size(), 0.0);
  for (std::size_t i = 0; i < pd.size(); ++i) {
    if (pd.parked[i]) continue;
    const int k = segment_of(cfg_.segments, pd.pos[i]);
    if (k >= 0) m.mass[k] += pd.mass[i];
  }
  for (std::size_t k = 0; k < cfg_.segments.size(); ++k) {
    m.dunes.push_back(dune_profile(cfg_.segments[k], tops.top[k]));
    m.deposits.push_back(dune_profile(cfg_.segments[k], tops.deposit[k]));
    eq_[k].add(t, m.dunes.back().h_max);
  }

  const double pfv = cfg_.primary_volume > 0 ? cfg_.inlet_flow_rate * t / cfg_.primary_volume : 0;
  std::ostringstream row;
  row << t << "," << step << "," << pfv << "," << m.counts.injected << "," << m.counts.inside;
  for (auto r : m.counts.removed) row << "," << r;
  for (double x : m.mass) row << "," << x;
  for (std::size_t k = 0; k < m.dunes.size(); ++k)
    row << "," << m.dunes[k].h_max << "," << m.dunes[k].s_max << "," << (eq_[k].time() ? 1 : 0) << ","
        << m.deposits[k].h_max << "," << m.deposits[k].s_max;
  row << "," << m.zones.bed << "," << m.zones.rolling << "," << m.zones.suspended;
  for (double q : flow.inflow) row << "," << q;
  for (double q : flow.outflow) row << "," << q;
  row << "," << flow.pressure_drop << "\n";
  append(csv_, csv_path_, csv_bytes_, row.str());
  std::ostringstream prof;
  for (std::size_t k = 0; k < m.dunes.size(); ++k)
    for (std::size_t b = 0; b < m.dunes[k].s.size(); ++b)
      prof << t << "," << cfg_.segments[k].name << "," << m.dunes[k].s[b] << "," << m.dunes[k].h[b] << ","
           << m.deposits[k].h[b] << "\n";
  append(dunes_, dunes_path_, dune_bytes_, prof.str());
  last_ = std::move(m);
  return last_;
}

}  // namespace proppant::monitors
