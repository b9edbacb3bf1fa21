#include "dem/checkpoint.hpp"

#include <cmath>

#include <cstring>
#include <sstream>
#include <string>
#include <type_traits>

namespace proppant::dem {

namespace {

constexpr std::uint32_t kMagic = 0x4D454450;  // "PDEM"
constexpr std::uint32_t kVersion = 1;

struct Out {
  std::vector<std::uint8_t> b;
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
    b.insert(b.end(), p, p + sizeof(T));
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    pod(std::uint64_t(v.size()));
    const auto* p = reinterpret_cast<const std::uint8_t*>(v.data());
    b.insert(b.end(), p, p + v.size() * sizeof(T));
  }
  void str(const std::string& s) {
    pod(std::uint64_t(s.size()));
    b.insert(b.end(), s.begin(), s.end());
  }
};

struct In {
  std::span<const std::uint8_t> b;
  std::size_t pos = 0;
  void need(std::size_t n, const char* what) const {
    if (n > b.size() - pos) throw std::runtime_error(std::string("DEM state: truncated at ") + what);
  }
  template <class T>
  T pod(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, b.data() + pos, sizeof(T));
    pos += sizeof(T);
    return v;
  }
  template <class T>
  void vec(std::vector<T>& v, const char* what) {
    const auto n = pod<std::uint64_t>(what);
    if (n > (b.size() - pos) / sizeof(T)) throw std::runtime_error(std::string("DEM state: truncated at ") + what);
    v.resize(n);
    if (n) std::memcpy(v.data(), b.data() + pos, n * sizeof(T));
    pos += n * sizeof(T);
  }
  std::string str(const char* what) {
    const auto n = pod<std::uint64_t>(what);
    need(n, what);
    std::string s(reinterpret_cast<const char*>(b.data() + pos), n);
    pos += n;
    return s;
  }
};

void mismatch(const std::string& what, std::size_t saved, std::size_t here) {
  throw std::runtime_error("DEM state: saved with " + std::to_string(saved) + " " + what + ", this system has " +
                           std::to_string(here) + " (restore into a system built from the same case)");
}

}  // namespace

// Friend of DemSystem, Inserter and Random: the one place that knows every member.
struct StateAccess {
  template <class IO, class PD>
  static void particles(IO& io, PD& pd) {
    io(pd.pos, "pos"), io(pd.vel, "vel"), io(pd.omega, "omega"), io(pd.force, "force"), io(pd.torque, "torque");
    io(pd.dvel, "dvel"), io(pd.domega, "domega"), io(pd.radius, "radius"), io(pd.mass, "mass");
    io(pd.inv_mass, "inv_mass"), io(pd.inv_inertia, "inv_inertia"), io(pd.insert_time, "insert_time");
    io(pd.id, "id"), io(pd.material, "material"), io(pd.zone, "zone"), io(pd.parked, "parked");
  }
  template <class IO, class S>
  static void arrays(IO& io, S& s) {
    particles(io, s.pd_);
    io(s.pairs_.offset, "pair offsets"), io(s.pairs_.partner, "pair partners"), io(s.pairs_.history, "pair history");
    io(s.pairs_.active, "pair active");
    io(s.wall_contacts_.offset, "wall offsets"), io(s.wall_contacts_.surface, "wall surfaces");
    io(s.wall_contacts_.history, "wall history");
    io(s.pos_at_rebuild_, "positions at rebuild"), io(s.chunk_, "chunks"), io(s.chunk_work_, "chunk work");
    io(s.ext_force_, "external force"), io(s.ext_torque_, "external torque"), io(s.drag_vel_, "drag velocity");
    io(s.drag_impulse_, "drag impulse"), io(s.drag_coeff_, "drag coefficient"), io(s.pending_, "pending insertions");
    io(s.counters_.inserted, "inserted counters"), io(s.counters_.removed, "removed counters");
  }

  static std::vector<std::uint8_t> save(const DemSystem& s) {
    Out o;
    o.pod(kMagic);
    o.pod(kVersion);
    o.pod(std::uint64_t(s.inlets_.size()));
    o.pod(std::uint64_t(s.outlets_.size()));
    auto w = [&](const auto& v, const char*) { o.vec(v); };
    arrays(w, s);
    const auto& c = s.counters_;
    o.pod(c.created), o.pod(c.rebuilds), o.pod(c.steps), o.pod(c.pair_contacts), o.pod(c.wall_contacts);
    o.pod(s.parked_), o.pod(s.next_id_), o.pod(s.time_), o.pod(s.cfg_.skin);
    o.pod(std::uint8_t(s.need_rebuild_)), o.pod(std::uint8_t(s.forces_valid_));
    o.pod(std::uint8_t(s.has_ext_force_)), o.pod(std::uint8_t(s.has_ext_torque_)), o.pod(std::uint8_t(s.has_drag_));
    o.pod(std::uint64_t(s.slots_.size()));
    for (const auto& sl : s.slots_) {
      o.pod(sl.max_d2), o.pod(sl.parked), o.pod(sl.pair_contacts), o.pod(sl.wall_contacts);
      o.vec(sl.removed);
    }
    o.pod(std::uint64_t(s.spill_.size()));
    for (std::size_t k = 0; k < s.spill_.size(); ++k) o.vec(s.spill_[k]), o.vec(s.spill_start_[k]);
    for (const auto& in : s.inlets_) {
      std::ostringstream rng;
      rng << in.rng_.eng_;
      o.str(rng.str());
      o.pod(in.period_), o.pod(in.next_), o.pod(in.last_), o.pod(in.owed_), o.pod(in.inserted_);
    }
    return std::move(o.b);
  }

  static void restore(DemSystem& s, std::span<const std::uint8_t> bytes) {
    In in{bytes};
    if (in.pod<std::uint32_t>("header") != kMagic) throw std::runtime_error("DEM state: not a DEM state record");
    if (const auto v = in.pod<std::uint32_t>("version"); v != kVersion)
      throw std::runtime_error("DEM state: version " + std::to_string(v) + ", this program reads " + std::to_string(kVersion));
    if (const auto n = in.pod<std::uint64_t>("inlets"); n != s.inlets_.size()) mismatch("inlets", n, s.inlets_.size());
    if (const auto n = in.pod<std::uint64_t>("outlets"); n != s.outlets_.size()) mismatch("outlets", n, s.outlets_.size());
    auto r = [&](auto& v, const char* what) { in.vec(v, what); };
    arrays(r, s);
    auto& c = s.counters_;
    c.created = in.pod<std::uint64_t>("counters"), c.rebuilds = in.pod<std::uint64_t>("counters");
    c.steps = in.pod<std::uint64_t>("counters"), c.pair_contacts = in.pod<std::uint64_t>("counters");
    c.wall_contacts = in.pod<std::uint64_t>("counters");
    s.parked_ = in.pod<std::uint64_t>("parked"), s.next_id_ = in.pod<std::uint32_t>("next id");
    s.time_ = in.pod<double>("time"), s.cfg_.skin = in.pod<double>("skin");
    s.need_rebuild_ = in.pod<std::uint8_t>("flags"), s.forces_valid_ = in.pod<std::uint8_t>("flags");
    s.has_ext_force_ = in.pod<std::uint8_t>("flags"), s.has_ext_torque_ = in.pod<std::uint8_t>("flags");
    s.has_drag_ = in.pod<std::uint8_t>("flags");
    const auto n_slots = in.pod<std::uint64_t>("slots");
    if (n_slots > bytes.size()) throw std::runtime_error("DEM state: malformed slot count");
    s.slots_.resize(n_slots);
    for (auto& sl : s.slots_) {
      sl.max_d2 = in.pod<double>("slot"), sl.parked = in.pod<std::uint64_t>("slot");
      sl.pair_contacts = in.pod<std::uint64_t>("slot"), sl.wall_contacts = in.pod<std::uint64_t>("slot");
      in.vec(sl.removed, "slot removals");
    }
    const auto n_spill = in.pod<std::uint64_t>("spill");
    if (n_spill > bytes.size()) throw std::runtime_error("DEM state: malformed spill count");
    s.spill_.resize(n_spill);
    s.spill_start_.resize(n_spill);
    for (std::size_t k = 0; k < n_spill; ++k) in.vec(s.spill_[k], "spill"), in.vec(s.spill_start_[k], "spill");
    for (auto& inl : s.inlets_) {
      std::istringstream rng(in.str("random generator"));
      rng >> inl.rng_.eng_;
      if (!rng) throw std::runtime_error("DEM state: unreadable random generator state");
      inl.period_ = in.pod<double>("inserter"), inl.next_ = in.pod<double>("inserter");
      inl.last_ = in.pod<double>("inserter"), inl.owed_ = in.pod<double>("inserter");
      inl.inserted_ = in.pod<std::uint64_t>("inserter");
    }
    if (in.pos != bytes.size()) throw std::runtime_error("DEM state: " + std::to_string(bytes.size() - in.pos) + " bytes left over");
    // Lists are rebuilt before use when need_rebuild_ is set; otherwise they must fit the particles.
    const std::size_t n = s.pd_.size();
    if (s.chunk_.size() < 2 || s.slots_.size() + 1 != s.chunk_.size() ||
        (!s.need_rebuild_ && (s.pairs_.offset.size() != n + 1 || s.wall_contacts_.offset.size() != n + 1 ||
                              s.chunk_.back() != n)))
      throw std::runtime_error("DEM state: inconsistent lists for " + std::to_string(n) + " particles");
    check_indices(s);
  }

  // Every index the step follows must point inside its array: the checksums of the checkpoint
  // file catch damage, this catches a record that is well-formed but not of a consistent system.
  static void check_indices(const DemSystem& s) {
    const auto& pd = s.pd_;
    const std::size_t n = pd.size();
    auto bad = [](const std::string& what) { throw std::runtime_error("DEM state: inconsistent " + what); };
    for (std::size_t m : {pd.vel.size(), pd.omega.size(), pd.force.size(), pd.torque.size(), pd.dvel.size(), pd.domega.size(),
                          pd.radius.size(), pd.mass.size(), pd.inv_mass.size(), pd.inv_inertia.size(), pd.insert_time.size(),
                          pd.id.size(), pd.material.size(), pd.zone.size(), pd.parked.size()})
      if (m != n) bad("particle arrays (" + std::to_string(m) + " entries for " + std::to_string(n) + " particles)");
    const auto materials = std::size_t(s.table_.count());
    for (std::size_t i = 0; i < n; ++i) {
      if (pd.material[i] >= materials) bad("material index of particle " + std::to_string(i));
      if (!(pd.radius[i] > 0) || !std::isfinite(pd.radius[i])) bad("radius of particle " + std::to_string(i));
      for (int a = 0; a < 3; ++a)
        if (!std::isfinite(pd.pos[i][a]) || !std::isfinite(pd.vel[i][a]) || !std::isfinite(pd.omega[i][a]))
          bad("state of particle " + std::to_string(i) + " (not finite)");
    }
    for (const auto& p : s.pending_)
      if (p.material < 0 || std::size_t(p.material) >= materials || !(p.radius > 0) || !std::isfinite(p.radius))
        bad("pending insertion");
    for (const auto& sl : s.slots_)
      if (sl.removed.size() != s.outlets_.size()) bad("per-outlet removal slots");
    auto check_offsets = [&](const std::vector<std::uint32_t>& off, std::size_t entries, const char* what) {
      if (off.empty() || off.front() != 0 || off.back() != entries) bad(what);
      for (std::size_t k = 1; k < off.size(); ++k)
        if (off[k] < off[k - 1]) bad(what);
    };
    if (!s.need_rebuild_) {
      const auto& pl = s.pairs_;
      check_offsets(pl.offset, pl.partner.size(), "pair list offsets");
      if (pl.history.size() != pl.partner.size() || pl.active.size() != pl.partner.size()) bad("pair history");
      for (auto j : pl.partner)
        if (j >= n) bad("pair partner index");
      const auto& wl = s.wall_contacts_;
      check_offsets(wl.offset, wl.surface.size(), "wall list offsets");
      if (wl.history.size() != wl.surface.size()) bad("wall history");
      for (auto w : wl.surface)
        if (w < 0 || w >= s.walls_.surface_count()) bad("wall surface index");
      if (s.pos_at_rebuild_.size() != n) bad("positions at the last rebuild");
      for (std::size_t c = 1; c < s.chunk_.size(); ++c)
        if (s.chunk_[c] < s.chunk_[c - 1]) bad("chunk split");
    }
    if (s.spill_.size() != s.spill_start_.size()) bad("queued reactions");
    for (std::size_t c = 0; c < s.spill_.size(); ++c) {
      for (const auto& q : s.spill_[c])
        if (q.j >= n) bad("queued reaction target");
      for (auto q : s.spill_start_[c])
        if (q > s.spill_[c].size()) bad("queued reaction ranges");
    }
    auto sized = [&](bool on, std::size_t m, const char* what) {
      if (on && m != n) bad(what);
    };
    sized(s.has_ext_force_, s.ext_force_.size(), "external forces");
    sized(s.has_ext_torque_, s.ext_torque_.size(), "external torques");
    sized(s.has_drag_, s.drag_coeff_.size(), "drag coefficients");
    sized(s.has_drag_, s.drag_vel_.size(), "drag velocities");
    sized(s.has_drag_, s.drag_impulse_.size(), "drag impulses");
  }
};

std::vector<std::uint8_t> save_state(const DemSystem& system) { return StateAccess::save(system); }
void restore_state(DemSystem& system, std::span<const std::uint8_t> bytes) { StateAccess::restore(system, bytes); }

}  // namespace proppant::dem
