#include "coupling/monitors/monitor_set.hpp"

#include <filesystem>
#include <stdexcept>

namespace proppant::monitors {

MonitorSet::MonitorSet(MonitorConfig cfg, const std::string& out_dir) : cfg_(std::move(cfg)) {
  namespace fs = std::filesystem;
  const std::string a = (fs::path(out_dir) / "monitors.csv").string();
  const std::string b = (fs::path(out_dir) / "dune_profiles.csv").string();
  csv_.open(a);
  dunes_.open(b);
  if (!csv_ || !dunes_) throw std::runtime_error("cannot write " + a + " or " + b);
  for (std::size_t k = 0; k < cfg_.segments.size(); ++k)
    eq_.emplace_back(cfg_.equilibrium_window, cfg_.equilibrium_tol, cfg_.equilibrium_floor);
  csv_ << "time_s,step,primary_volumes_injected,injected,inside";
  for (const auto& n : cfg_.removal_names) csv_ << ",removed_" << n;
  for (const auto& s : cfg_.segments) csv_ << ",mass_kg_" << s.name;
  for (const auto& s : cfg_.segments)
    csv_ << ",dune_max_m_" << s.name << ",dune_max_at_m_" << s.name << ",equilibrium_" << s.name
         << ",deposit_max_m_" << s.name << ",deposit_max_at_m_" << s.name;
  csv_ << ",bed,rolling,suspended";
  for (const auto& n : cfg_.inlet_names) csv_ << ",inflow_m3s_" << n;
  for (const auto& n : cfg_.outlet_names) csv_ << ",outflow_m3s_" << n;
  csv_ << ",pressure_drop_Pa\n";
  dunes_ << "time_s,segment,s_m,h_m,h_deposit_m\n";
  csv_.flush();
  dunes_.flush();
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
  csv_ << t << "," << step << "," << pfv << "," << m.counts.injected << "," << m.counts.inside;
  for (auto r : m.counts.removed) csv_ << "," << r;
  for (double x : m.mass) csv_ << "," << x;
  for (std::size_t k = 0; k < m.dunes.size(); ++k)
    csv_ << "," << m.dunes[k].h_max << "," << m.dunes[k].s_max << "," << (eq_[k].time() ? 1 : 0) << ","
         << m.deposits[k].h_max << "," << m.deposits[k].s_max;
  csv_ << "," << m.zones.bed << "," << m.zones.rolling << "," << m.zones.suspended;
  for (double q : flow.inflow) csv_ << "," << q;
  for (double q : flow.outflow) csv_ << "," << q;
  csv_ << "," << flow.pressure_drop << "\n";
  csv_.flush();
  for (std::size_t k = 0; k < m.dunes.size(); ++k)
    for (std::size_t b = 0; b < m.dunes[k].s.size(); ++b)
      dunes_ << t << "," << cfg_.segments[k].name << "," << m.dunes[k].s[b] << "," << m.dunes[k].h[b] << ","
             << m.deposits[k].h[b] << "\n";
  dunes_.flush();
  last_ = std::move(m);
  return last_;
}

}  // namespace proppant::monitors
