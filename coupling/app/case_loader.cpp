// Case file (TOML) -> validated Scene. The schema is written down in docs/case-format.md; every
// key read here is listed there with its unit, default and range. A key's default is the Scene
// member's initializer (coupling/scene.hpp): each reader is handed a fresh Scene and passes the
// member's value as the default, so the defaults are written once.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>

#include "coupling/app/errors.hpp"
#include "coupling/app/case_loader.hpp"
#include "coupling/drag/drag_laws.hpp"
#include "coupling/exchange/reaction.hpp"
#include "coupling/exchange/scheme.hpp"
#include "coupling/exchange/self_response.hpp"
#include "coupling/app/toml_reader.hpp"
#include "coupling/driver/patches.hpp"
#include "coupling/format.hpp"
#include "dem/size_distribution.hpp"
#include "lbm/collision_table.hpp"

namespace proppant::app {

namespace fs = std::filesystem;
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// Keys that only a run with particles reads; a fluid-only case that sets them gets a note.
void note_without_particles(Scene& s, const std::string& what) {
  if (!s.particles.enabled) s.notes.push_back(what + " is not used: the case has no particles");
}

// As an ostream writes it (precision 6, %g).

std::string known_meshes() {
  std::string s;
  for (int m = 1; m <= 400; ++m)
    if (dem::sieve_opening(m)) s += (s.empty() ? "" : ", ") + std::to_string(m);
  return s;
}

// "30/70" passes the 30 sieve and is retained on the 70: d in [opening(70), opening(30)].
// 40 or "40": one sieve size, d = opening(40).
SizeClass read_mesh(TableReader& r) {
  const toml::node* n = r.get("mesh");
  const std::string expect = "a US sieve mesh number (" + known_meshes() + ") or a range like \"30/70\"";
  std::vector<std::string> parts;
  if (n->is_integer()) {
    parts.push_back(std::to_string(n->value<long long>().value()));
  } else if (n->is_string()) {
    std::stringstream ss(n->value<std::string>().value());
    for (std::string p; std::getline(ss, p, '/');) parts.push_back(p);
  } else {
    r.fail("mesh", "expected " + expect);
  }
  if (parts.empty() || parts.size() > 2) r.fail("mesh", "expected " + expect);
  std::vector<double> d;
  std::string label;
  for (const auto& p : parts) {
    std::size_t used = 0;
    int m = -1;
    try {
      m = std::stoi(p, &used);
    } catch (const std::exception&) {
    }
    auto open = used == p.size() ? dem::sieve_opening(m) : std::nullopt;
    if (!open) r.fail("mesh", "expected " + expect + "; '" + p + "' is not in the sieve table");
    d.push_back(*open);
    label += (label.empty() ? "" : "/") + p;
  }
  SizeClass c;
  c.d_min = std::min(d.front(), d.back());
  c.d_max = std::max(d.front(), d.back());
  if (d.size() == 2 && c.d_min == c.d_max) r.fail("mesh", "a mesh range needs two different sieves");
  c.label = label + " mesh";
  return c;
}

SizeClass read_size(TableReader& r) {
  const bool has_d = r.has("diameter"), has_m = r.has("mesh");
  if (has_d && has_m) r.fail("mesh", "give either 'diameter' or 'mesh', not both");
  if (has_m) return read_mesh(r);
  SizeClass c;
  c.d_min = c.d_max = r.real("diameter", std::nullopt, 0, 0.05, "m", true);
  std::ostringstream s;
  s << c.d_min * 1e3 << " mm";
  c.label = s.str();
  return c;
}

// Grains must fit every fracture they can reach and the inlet they enter through
// (docs/coupled-run.md "Input checks"): a parcel (cg x the largest diameter) narrower than the
// aperture of every box, and an inlet patch wider than a parcel in both directions, with an
// inflow to carry them in.
void check_particles_fit(TableReader& p, const Scene& s, bool injected) {
  const auto& P = s.particles;
  double d_max = 0;
  for (const auto& c : P.sizes) d_max = std::max(d_max, c.d_max);
  const double parcel = d_max * P.coarse_graining;
  const std::string size_key = p.has("size_class") ? "size_class" : p.has("mesh") ? "mesh" : "diameter";
  const std::string key = P.coarse_graining > 1 && p.has("coarse_graining") ? "coarse_graining" : size_key;
  for (const auto& b : s.boxes) {
    const double e = std::min({b.hi[0] - b.lo[0], b.hi[1] - b.lo[1], b.hi[2] - b.lo[2]});
    if (parcel >= e)
      p.fail(key, "grains that fit the fracture: a parcel of " + num(parcel * 1e3) + " mm (coarse_graining " +
             num(P.coarse_graining) + " x largest diameter " + num(d_max * 1e3) + " mm) does not fit the " +
             num(e * 1e3) + " mm aperture of box '" + b.name + "'");
  }
  if (!injected)
    p.fail(size_key, "particles that are injected: particles are enabled but neither 'rate' (particles/s) nor "
                     "'loading_lb_per_gal' is given (or set enabled = false)");
  for (std::size_t k = 0; k < s.inlets.size(); ++k) {
    if (s.inlets[k].name != P.inlet) continue;
    const auto patch = driver::find_patch(s.grid, lbm::inlet_label(int(k)));
    if (patch.empty()) p.fail("inlet", "an inlet facing fluid; inlet '" + P.inlet + "' has no voxel next to a fluid voxel");
    for (int a = 0; a < 3; ++a) {
      if (a == patch.axis) continue;
      const double w = patch.hi_m[a] - patch.lo_m[a];
      if (w <= parcel)
        p.fail("inlet", "an inlet wide enough for the grains: inlet '" + P.inlet + "' is " + num(w * 1e3) +
               " mm across, not wider than a parcel (" + num(parcel * 1e3) + " mm)");
    }
    if (!(s.inlets[k].velocity > 0))
      p.fail("inlet", "an inlet with inflow to carry the grains in: inlet '" + P.inlet + "' has velocity " +
             num(s.inlets[k].velocity) + " m/s");
  }
}

// geometry.file: a .vti label image or a .raw label volume (docs/case-format.md).
void read_voxel_file(TableReader& g, Scene& s, const fs::path& case_dir) {
  const std::string file = g.string("file", std::nullopt);
  const std::string path = fs::path(file).is_absolute() ? file : (case_dir / file).string();
  const std::string format = g.choice("format", fs::path(file).extension() == ".raw" ? "raw" : "vti", {"vti", "raw"});
  try {
    if (format == "vti") {
      s.grid = geom::read_label_vti(path, g.string("label_array", "labels"));
      g.finish({"dims", "origin"});
      if (std::abs(s.grid.dx - s.voxel_size) > 1e-9 * s.voxel_size)
        g.fail("voxel_size", "the voxel file's spacing is " + num(s.grid.dx) + " m but voxel_size = " +
                                 num(s.voxel_size) + " m");
    } else {
      auto dims = g.integers("dims", 3, 1, 100000);
      std::array<double, 3> origin{0, 0, 0};
      if (g.has("origin")) {
        auto o = g.reals("origin", 3, "m");
        origin = {o[0], o[1], o[2]};
      }
      s.grid = geom::read_label_raw(path, {int(dims[0]), int(dims[1]), int(dims[2])}, s.voxel_size, origin);
      g.finish({"label_array"});
    }
  } catch (const geom::GeometryError& e) {
    g.fail("file", e.what());
  }
}

// A voxel file's patch labels and the case's [[boundaries.inlet]] / [[boundaries.outlet]] must
// match one to one: the k-th entry is label 64+k / 128+k, next to fluid.
void check_voxel_patches(TableReader& g, const Scene& s, std::vector<TableReader>& inlet_r, std::vector<TableReader>& outlet_r) {
  for (std::size_t k = 0; k < inlet_r.size(); ++k)
    if (driver::find_patch(s.grid, lbm::inlet_label(int(k))).empty())
      inlet_r[k].fail("", "inlet " + std::to_string(k) + " ('" + s.inlets[k].name + "'): the voxel file has no voxel labelled " +
                              std::to_string(lbm::inlet_label(int(k))) + " next to fluid");
  for (std::size_t k = 0; k < outlet_r.size(); ++k)
    if (driver::find_patch(s.grid, lbm::outlet_label(int(k))).empty())
      outlet_r[k].fail("", "outlet " + std::to_string(k) + " ('" + s.outlets[k].name + "'): the voxel file has no voxel labelled " +
                               std::to_string(lbm::outlet_label(int(k))) + " next to fluid");
  for (int k = 0; k < lbm::kMaxPatches; ++k) {
    if (k >= int(inlet_r.size()) && s.grid.count(lbm::inlet_label(k)))
      g.fail("file", "the voxel file has inlet voxels (label " + std::to_string(lbm::inlet_label(k)) +
                         ") but the case defines only " + std::to_string(inlet_r.size()) + " [[boundaries.inlet]]");
    if (k >= int(outlet_r.size()) && s.grid.count(lbm::outlet_label(k)))
      g.fail("file", "the voxel file has outlet voxels (label " + std::to_string(lbm::outlet_label(k)) +
                         ") but the case defines only " + std::to_string(outlet_r.size()) + " [[boundaries.outlet]]");
  }
}

// [[geometry.box]]: named fluid boxes of positive size.
void read_boxes(std::vector<TableReader>& boxes, Scene& s) {
  std::set<std::string> names;
  for (auto& b : boxes) {
    geom::Box box;
    box.name = b.string("name", "box" + std::to_string(s.boxes.size()));
    if (!names.insert(box.name).second) b.fail("name", "duplicate box name '" + box.name + "'");
    auto lo = b.reals("min", 3, "m"), hi = b.reals("max", 3, "m");
    for (int a = 0; a < 3; ++a) {
      box.lo[a] = lo[a];
      box.hi[a] = hi[a];
      if (!(hi[a] > lo[a]))
        b.fail("max", "expected max > min on every axis (a box needs a positive size); on " +
                          std::string(1, char('x' + a)) + " max <= min");
    }
    b.finish();
    s.boxes.push_back(box);
  }
}

void read_geometry(TableReader& g, Scene& s, std::vector<geom::Patch>& patches,
                   std::vector<TableReader>& inlet_r, std::vector<TableReader>& outlet_r,
                   const fs::path& case_dir) {
  s.voxel_size = g.real("voxel_size", std::nullopt, 0, 1, "m", true);
  auto boxes = g.tables("box");
  const bool from_file = g.has("file");
  if (from_file && !boxes.empty()) g.fail("file", "give either [[geometry.box]] entries or a voxel 'file', not both");
  if (!from_file && boxes.empty())
    g.fail("", "no geometry: add [[geometry.box]] entries (fluid boxes) or 'file' (a .vti or .raw voxel file)");
  if (from_file) {
    read_voxel_file(g, s, case_dir);
    check_voxel_patches(g, s, inlet_r, outlet_r);
    return;
  }
  read_boxes(boxes, s);
  g.finish();
  try {
    s.grid = geom::build_label_grid(s.boxes, patches, s.voxel_size);
  } catch (const geom::GeometryError& e) {
    if (e.item == "box") boxes.at(std::size_t(e.index)).fail("", e.what());
    if (e.item == "inlet") inlet_r.at(std::size_t(e.index)).fail("", e.what());
    if (e.item == "outlet") outlet_r.at(std::size_t(e.index)).fail("", e.what());
    g.fail("", e.what());
  }
}

// Patches: [[boundaries.inlet]] / [[boundaries.outlet]] with a box face (box geometry) or just a
// name (voxel file geometry: the k-th entry is label 64+k / 128+k).
void read_patch(TableReader& p, bool inlet, bool with_box, std::vector<geom::Patch>& patches,
                std::set<std::string>& names, const std::string& default_name) {
  geom::Patch pa;
  pa.inlet = inlet;
  pa.name = p.string("name", default_name);
  if (!names.insert(pa.name).second) p.fail("name", "duplicate boundary name '" + pa.name + "'");
  if (with_box) {
    pa.box = p.string("box", std::nullopt);
    const std::string face = p.string("face", std::nullopt);
    if (!geom::parse_face(face, pa.axis, pa.side))
      p.fail("face", "expected a box face: one of \"x-\", \"x+\", \"y-\", \"y+\", \"z-\", \"z+\", got \"" + face + "\"");
  }
  patches.push_back(pa);
}

// [boundaries] inlets and outlets, then [geometry] (a box with the patches on its faces, or a voxel
// file whose patch labels the boundaries name).
void read_boundaries_and_geometry(TableReader& top, Scene& s, const fs::path& case_dir) {
  // Boundaries first: the geometry needs the patches.
  auto geometry = top.table("geometry");
  if (!geometry) top.fail("", "missing required table [geometry]");
  const bool with_box = !geometry->has("file");
  std::vector<geom::Patch> patches;
  std::vector<TableReader> inlet_r, outlet_r;
  if (auto b = top.table("boundaries")) {
    inlet_r = b->tables("inlet");
    outlet_r = b->tables("outlet");
    b->finish();
  }
  std::set<std::string> names;
  for (auto& p : inlet_r) {
    read_patch(p, true, with_box, patches, names, "inlet" + std::to_string(s.inlets.size()));
    InletSpec in;
    in.name = patches.back().name;
    in.velocity = p.real("velocity", std::nullopt, 0, 100, "m/s", true);
    in.profile = p.choice("profile", in.profile, {"plug", "power_law"});
    in.ramp_time = p.real("ramp_time", in.ramp_time, 0, 1e6, "s");
    p.finish();
    s.inlets.push_back(in);
  }
  for (auto& p : outlet_r) {
    read_patch(p, false, with_box, patches, names, "outlet" + std::to_string(s.outlets.size()));
    OutletSpec out;
    out.name = patches.back().name;
    out.pressure = p.real("pressure", out.pressure, -1e7, 1e7, "Pa (gauge)");
    p.finish();
    s.outlets.push_back(out);
  }
  if (!s.inlets.empty() && s.outlets.empty())
    top.fail("boundaries", "there is an inlet but no outlet: add a [[boundaries.outlet]] so fluid and particles can leave");
  if (s.inlets.size() > std::size_t(lbm::kMaxPatches) || s.outlets.size() > std::size_t(lbm::kMaxPatches))
    top.fail("boundaries", "at most " + std::to_string(lbm::kMaxPatches) + " inlets and outlets each");
  read_geometry(*geometry, s, patches, inlet_r, outlet_r, case_dir);
  if (with_box) s.patches = patches;
}

// [fluid]: density and the rheology (clamped power law or Newtonian).
void read_fluid(TableReader& top, Scene& s) {
  if (auto f = top.table("fluid")) {
    s.fluid.density = f->real("density", s.fluid.density, 0, 1e5, "kg/m^3", true);
    const std::string rheo = f->choice("rheology", s.fluid.power_law ? "power_law" : "newtonian", {"power_law", "newtonian"});
    s.fluid.power_law = rheo == "power_law";
    if (s.fluid.power_law) {
      s.fluid.consistency = f->real("consistency", s.fluid.consistency, 0, 1e4, "Pa s^n", true);
      s.fluid.flow_index = f->real("flow_index", s.fluid.flow_index, 0, 2, "", true);
      s.fluid.mu_min = f->real("mu_min", s.fluid.mu_min, 0, 1e4, "Pa s", true);
      s.fluid.mu_max = f->real("mu_max", s.fluid.mu_max, 0, 1e4, "Pa s", true);
      if (s.fluid.mu_max < s.fluid.mu_min) f->fail("mu_max", "expected mu_max >= mu_min");
      if (f->has("viscosity")) s.notes.push_back("fluid.viscosity is not used: rheology = \"power_law\"");
      f->finish({"viscosity"});
    } else {
      s.fluid.viscosity = f->real("viscosity", s.fluid.viscosity, 0, 1e4, "Pa s", true);
      // The power-law keys may stay in a file switched to Newtonian with --set; say they are unused.
      const std::vector<std::string> pl{"consistency", "flow_index", "mu_min", "mu_max"};
      for (const auto& k : pl)
        if (f->has(k)) s.notes.push_back("fluid." + k + " is not used: rheology = \"newtonian\"");
      f->finish(pl);
    }
  }
}

// [lattice]: collision operator and its parameters, outlet scheme, time step or velocity scale.
void read_lattice(TableReader& top, Scene& s) {
  if (auto l = top.table("lattice")) {
    std::vector<std::string> ops;  // the one table of collision operators (lbm/collision_table.hpp)
    for (const auto& r : lbm::kCollisionTable) ops.emplace_back(r.name);
    s.lattice.collision = l->choice("collision", s.lattice.collision, ops);
    s.lattice.trt_magic = l->real("trt_magic", s.lattice.trt_magic, 0, 10, "", true);
    s.lattice.smagorinsky = l->real("smagorinsky", s.lattice.smagorinsky, 0, 1, "");
    s.lattice.qr = l->real("qr", s.lattice.qr, 0, 1, "");
    if (s.lattice.qr > 0 && s.lattice.smagorinsky > 0)
      l->fail("qr", "the QR closure and lattice.smagorinsky exclude each other: set one of them to 0");
    if (s.lattice.qr > 0 && s.lattice.collision != "central_moment")
      l->fail("qr", "the QR closure is built for lattice.collision = \"central_moment\" only (docs/lbm-qr-closure.md)");
    s.lattice.bulk_relaxation = l->real("bulk_relaxation", s.lattice.bulk_relaxation, 0, 1.9, "");
    s.lattice.outlet = l->choice("outlet", s.lattice.outlet, {"anti_bounce_back", "extrapolation"});
    s.lattice.u_lattice_max = l->real("u_lattice_max", s.lattice.u_lattice_max, 0, 0.5, "", true);
    s.lattice.dt = l->opt_real("dt", 0, 10, "s", true);
    s.lattice.velocity_scale = l->opt_real("velocity_scale", 0, 1e3, "m/s", true);
    s.lattice.precision = l->choice("precision", s.lattice.precision, {"double", "single"});
    l->finish();
  }
  if (s.inlets.empty() && !s.lattice.dt && !s.lattice.velocity_scale)
    top.fail("lattice", "no inlet sets the velocity scale: give lattice.velocity_scale (m/s) or lattice.dt (s)");
}

// [particles]: material, size classes, injection rate or loading through an inlet.
void read_particles(TableReader& top, Scene& s) {
  if (auto p = top.table("particles")) {
    auto& P = s.particles;
    P.enabled = p->boolean("enabled", true);  // a [particles] table asks for particles unless it says not
    auto& M = P.material;
    M.density = p->real("density", M.density, 0, 1e5, "kg/m^3", true);
    M.youngs_modulus = p->real("youngs_modulus", M.youngs_modulus, 0, 1e13, "Pa", true);
    M.poisson_ratio = p->real("poisson_ratio", M.poisson_ratio, -1, 0.5, "", true);
    M.restitution = p->real("restitution", M.restitution, 0, 1, "", true);
    M.friction = p->real("friction", M.friction, 0, 10, "");
    M.rolling_friction = p->real("rolling_friction", M.rolling_friction, 0, 10, "");
    M.cohesion_energy_density = p->real("cohesion_energy_density", M.cohesion_energy_density, 0, 1e9, "J/m^3");
    P.coarse_graining = p->real("coarse_graining", P.coarse_graining, 1, 100, "");
    auto classes = p->tables("size_class");
    if (!classes.empty()) {
      if (p->has("diameter") || p->has("mesh"))
        p->fail(p->has("mesh") ? "mesh" : "diameter", "give the size either here or as [[particles.size_class]] entries, not both");
      double sum = 0;
      for (auto& c : classes) {
        SizeClass sc = read_size(c);
        sc.mass_fraction = c.real("mass_fraction", std::nullopt, 0, 1, "", true);
        c.finish();
        sum += sc.mass_fraction;
        P.sizes.push_back(sc);
      }
      if (std::abs(sum - 1) > 1e-6) p->fail("size_class", "mass fractions must sum to 1, they sum to " + num(sum));
    } else if (P.enabled) {
      P.sizes.push_back(read_size(*p));
    }
    const bool has_rate = p->has("rate"), has_load = p->has("loading_lb_per_gal");
    if (has_rate && has_load) p->fail("rate", "give either 'rate' (particles/s) or 'loading_lb_per_gal', not both");
    P.rate = p->opt_real("rate", 0, 1e9, "particles/s");
    P.loading_lb_per_gal = p->opt_real("loading_lb_per_gal", 0, 30, "lb/gal");
    if (P.enabled && (has_rate || has_load)) {
      if (s.inlets.empty()) p->fail(has_rate ? "rate" : "loading_lb_per_gal", "particles are injected through an inlet, but the case has no [[boundaries.inlet]]");
      P.inlet = p->string("inlet", s.inlets.front().name);
      bool found = false;
      for (const auto& in : s.inlets) found |= in.name == P.inlet;
      if (!found) p->fail("inlet", "no inlet named '" + P.inlet + "' (see [[boundaries.inlet]])");
    }
    p->finish({"diameter", "mesh", "inlet"});
    if (P.enabled) check_particles_fit(*p, s, has_rate || has_load);
  }
}

// [walls]: contact properties of the walls (friction and restitution default to the particles').
void read_walls(TableReader& top, Scene& s) {
  if (auto w = top.table("walls")) {
    note_without_particles(s, "[walls]");
    s.walls.shear_modulus = w->real("shear_modulus", s.walls.shear_modulus, 0, 1e13, "Pa", true);
    s.walls.poisson_ratio = w->real("poisson_ratio", s.walls.poisson_ratio, -1, 0.5, "", true);
    s.walls.friction = w->real("friction", s.particles.material.friction, 0, 10, "");
    s.walls.rolling_friction = w->real("rolling_friction", s.particles.material.rolling_friction, 0, 10, "");
    s.walls.restitution = w->real("restitution", s.particles.material.restitution, 0, 1, "", true);
    w->finish();
  } else {
    s.walls.friction = s.particles.material.friction;
    s.walls.rolling_friction = s.particles.material.rolling_friction;
    s.walls.restitution = s.particles.material.restitution;
  }
}

// [dem]: time step and neighbour-list skin.
void read_dem(TableReader& top, Scene& s) {
  if (auto d = top.table("dem")) {
    note_without_particles(s, "[dem]");
    s.dem.timestep_fraction = d->real("timestep_fraction", s.dem.timestep_fraction, 0, 1, "", true);
    s.dem.timestep = d->opt_real("timestep", 0, 1, "s", true);
    s.dem.max_impact_speed = d->opt_real("max_impact_speed", 0, 1e3, "m/s", true);
    s.dem.skin = d->real("skin", s.dem.skin, 0, 10, "diameters", true);
    d->finish();
  }
}

// [coupling]: drag law, exchange scheme and kernel, one- or two-way, DEM substeps.
void read_coupling(TableReader& top, Scene& s) {
  if (auto c = top.table("coupling")) {
    note_without_particles(s, "[coupling]");
    std::vector<std::string> drags;  // the one table of drag laws (coupling/drag/drag_laws.hpp)
    for (const auto& l : coupling::drag::drag_laws()) drags.emplace_back(l.name);
    s.coupling.drag = c->choice("drag", s.coupling.drag, drags);
    s.coupling.kernel_width = c->real("kernel_width", s.coupling.kernel_width, 0.5, 10, "particle diameters");
    std::vector<std::string> schemes;  // the table of exchange schemes (coupling/exchange/scheme.hpp)
    for (const auto& e : coupling::exchange::exchange_schemes()) schemes.emplace_back(e.name);
    s.coupling.exchange = c->choice("exchange", s.coupling.exchange, schemes);
    s.coupling.mode = c->choice("mode", s.coupling.mode, {"two_way", "one_way"});
    s.coupling.dem_substeps = int(c->integer("dem_substeps", s.coupling.dem_substeps, 0, 100000));
    s.coupling.relinearize_every = int(c->integer("relinearize_every", s.coupling.relinearize_every, 0, 100000));
    std::vector<std::string> reactions;  // the table of drag reactions (coupling/exchange/reaction.hpp)
    for (const auto& r : coupling::exchange::drag_reactions()) reactions.emplace_back(r.name);
    s.coupling.reaction = c->choice("reaction", s.coupling.reaction, reactions);
    // The implicit reaction linearizes the drag once per LBM step (docs/coupling.md 5.4).
    if (s.coupling.relinearize_every > 0 && s.coupling.reaction == "implicit")
      c->fail("relinearize_every", "must be 0 with reaction = \"implicit\" (re-linearization within the LBM step needs "
                                   "reaction = \"explicit\")");
    std::vector<std::string> selfv;  // the table of self-velocity corrections (exchange/self_response.hpp)
    for (const auto& m : coupling::exchange::self_velocity_models()) selfv.emplace_back(m.name);
    s.coupling.self_velocity = c->choice("self_velocity", s.coupling.self_velocity, selfv);
    s.coupling.slurry_viscosity = c->choice("slurry_viscosity", s.coupling.slurry_viscosity, {"none", "krieger_dougherty"});
    c->finish();
  }
}

// [run] (required): end time, output, monitor and checkpoint intervals, seed, threads.
void read_run(TableReader& top, Scene& s) {
  auto run = top.table("run");
  if (!run) top.fail("", "missing required table [run] (at least run.end_time)");
  s.run.end_time = run->real("end_time", std::nullopt, 0, 1e12, "s", true);
  s.run.output_interval = run->real("output_interval", s.run.output_interval, 0, inf, "s");
  s.run.monitor_interval = run->real("monitor_interval", s.run.monitor_interval, 0, inf, "s");
  s.run.seed = run->integer("seed", s.run.seed, 0, std::numeric_limits<int>::max());
  if (run->has("seed")) note_without_particles(s, "run.seed");  // seeds the particle insertion only
  s.run.threads = int(run->integer("threads", s.run.threads, 0, 1024));
  s.run.checkpoint_interval = run->real("checkpoint_interval", s.run.checkpoint_interval, 0, inf, "s");
  run->finish();
}

// [output]: directory (runs/<case name> by default) and what is written.
void read_output(TableReader& top, Scene& s) {
  s.output.dir = "runs/" + s.name;
  if (auto o = top.table("output")) {
    s.output.dir = o->string("dir", s.output.dir);
    if (s.output.dir.empty()) o->fail("dir", "expected a non-empty directory path");
    s.output.fluid = o->boolean("fluid", s.output.fluid);
    s.output.particles = o->boolean("particles", s.output.particles);
    if (o->has("particles")) note_without_particles(s, "output.particles");
    s.output.geometry = o->boolean("geometry", s.output.geometry);
    o->finish();
  }
}

}  // namespace

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  CaseSource src;
  if (!fs::is_regular_file(path)) throw InputError(path + ": no such case file");
  const toml::table root = parse_case(path, overrides, src);
  TableReader top(root, "", src);
  Scene s;
  s.file = path;
  const fs::path case_dir = fs::path(path).parent_path();

  if (auto c = top.table("case")) {
    s.name = c->string("name", fs::path(path).stem().string());
    s.description = c->string("description", "");
    c->finish();
  } else {
    s.name = fs::path(path).stem().string();
  }

  read_boundaries_and_geometry(top, s, case_dir);
  read_fluid(top, s);
  read_lattice(top, s);
  read_particles(top, s);
  read_walls(top, s);
  read_dem(top, s);
  read_coupling(top, s);
  read_run(top, s);
  read_output(top, s);
  top.finish();
  return s;
}

}  // namespace proppant::app
