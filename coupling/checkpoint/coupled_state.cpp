#include "coupling/checkpoint/coupled_state.hpp"

#include <string>

namespace proppant::checkpoint {

namespace {
std::string equilibrium_section(std::size_t k, const char* what) {
  return "monitors.equilibrium." + std::to_string(k) + "." + what;
}
}  // namespace

void save_coupled(Writer& w, const CoupledSections& c) {
  w.add_vector("coupled.solid_fraction", c.solid_fraction);
  w.add_value("coupled.momentum", c.momentum);
  w.add_value("coupled.spinup_time", c.spinup_time);
  w.add_value("monitors.dune_bytes", c.dune_bytes);
  w.add_value("monitors.segments", std::uint32_t(c.equilibrium.size()));
  for (std::size_t k = 0; k < c.equilibrium.size(); ++k) {
    const auto& e = c.equilibrium[k];
    w.add_vector(equilibrium_section(k, "t"), e.t);
    w.add_vector(equilibrium_section(k, "h"), e.h);
    w.add_value(equilibrium_section(k, "next"), e.next);
    w.add_value(equilibrium_section(k, "t_eq"), e.t_eq);
  }
}

CoupledSections restore_coupled(const Reader& r, std::size_t fluid_cells) {
  if (!r.has("dem.state")) throw CheckpointError(r.where() + ": a checkpoint of a fluid-only run; the case has particles");
  CoupledSections c;
  c.solid_fraction = r.vector<double>("coupled.solid_fraction", fluid_cells);
  c.momentum = r.value<std::array<double, 6>>("coupled.momentum");
  c.spinup_time = r.value<double>("coupled.spinup_time");
  c.dune_bytes = r.value<std::uint64_t>("monitors.dune_bytes");
  const auto n_seg = r.value<std::uint32_t>("monitors.segments");
  for (std::uint32_t k = 0; k < n_seg; ++k) {
    monitors::Equilibrium::State st;
    st.t = r.vector_any<double>(equilibrium_section(k, "t"));
    st.h = r.vector_any<double>(equilibrium_section(k, "h"));
    st.next = r.value<std::uint64_t>(equilibrium_section(k, "next"));
    st.t_eq = r.value<double>(equilibrium_section(k, "t_eq"));
    if (st.t.size() != st.h.size() || st.next > st.t.size())
      throw CheckpointError(r.where() + ": equilibrium monitor " + std::to_string(k) + " has " + std::to_string(st.t.size()) +
                            " times, " + std::to_string(st.h.size()) + " heights and next " + std::to_string(st.next));
    c.equilibrium.push_back(std::move(st));
  }
  return c;
}

}  // namespace proppant::checkpoint
