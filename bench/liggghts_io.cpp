#include "bench/liggghts_io.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <numbers>

#include "verify/dem/verification_pour.hpp"

namespace proppant::dem {

void write_liggghts_data(const DemSystem& system, const SlotScene& s, const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  const auto& pd = system.particles();
  f.precision(17);
  f << "LIGGGHTS data file written by proppant (bench/liggghts_io.cpp)\n\n"
    << pd.size() << " atoms\n3 atom types\n\n"
    << "0 " << s.length << " xlo xhi\n0 " << s.aperture << " ylo yhi\n0 " << s.height
    << " zlo zhi\n\nAtoms\n\n";
  for (std::size_t i = 0; i < pd.size(); ++i)
    f << pd.id[i] + 1 << " " << (pd.inv_mass[i] == 0 ? 3 : 1) << " " << 2 * pd.radius[i] << " "
      << pd.mass[i] / (4.0 / 3.0 * std::numbers::pi * std::pow(pd.radius[i], 3)) << " "
      << pd.pos[i].x << " " << pd.pos[i].y << " " << pd.pos[i].z << "\n";
  f << "\nVelocities\n\n";
  for (std::size_t i = 0; i < pd.size(); ++i)
    f << pd.id[i] + 1 << " " << pd.vel[i].x << " " << pd.vel[i].y << " " << pd.vel[i].z << " "
      << pd.omega[i].x << " " << pd.omega[i].y << " " << pd.omega[i].z << "\n";
  if (s.pour.count > 0) write_liggghts_pour(s, system.dt(), system.materials().material(0).density, path + ".pour");
}

namespace {
bool is_prime(long n) {
  if (n < 2) return false;
  for (long f = 2; f * f <= n; ++f)
    if (n % f == 0) return false;
  return true;
}
long prime_from(long n) {
  while (!is_prime(n)) ++n;
  return n;
}
}  // namespace

void write_liggghts_pour(const SlotScene& s, double dt, double density, const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  const auto q = pour_schedule(s, dt);
  const auto& p = s.pour;
  const double r = 0.5 * s.diameter, eps = 0.01 * s.diameter;
  f.precision(12);
  f << "# Pour stages written by proppant (bench/liggghts_io.cpp): the heap top c_top is the\n"
       "# highest particle top among particles slower than " << p.slow << " m/s; the region's lower face\n"
       "# sits " << p.gap << " m above it. Needs the group `moving` (type 1) and ${dumpfile}.\n";
  f << "variable slowtop atom \"(vx*vx+vy*vy+vz*vz<" << p.slow * p.slow << ")*(z+" << r << ")\"\n"
    << "compute top all reduce max v_slowtop\n"
    << "thermo_style custom step atoms ke c_top\n"
    << "thermo " << q.stage_steps << "\n";
  f << "fix pts all particletemplate/sphere 15485863 atom_type 1 density constant " << density
    << " radius constant " << r << "\n";
  f << "fix pdd all particledistribution/discrete 32452843 1 pts 1.0\n";
  f << "run 0\n";
  const double x0 = 0.5 * (s.length - p.patch_width), x1 = 0.5 * (s.length + p.patch_width);
  // As run_pour: each stage asks for min(per_stage, particles still missing), so a shortfall
  // (LIGGGHTS drops the particles it cannot place) is made up by later stages; a few spare
  // stages run only while particles are missing.
  f << "variable need equal \"(" << p.count << "-count(moving)<" << q.per_stage << ")*(" << p.count
    << "-count(moving))+(" << p.count << "-count(moving)>=" << q.per_stage << ")*" << q.per_stage << "\"\n";
  const std::size_t stages = (p.count + q.per_stage - 1) / q.per_stage + 3;
  for (std::size_t k = 0; k < stages; ++k) {
    f << "# stage " << k << "\n"
      << "variable zb equal \"(c_top>0)*c_top+" << p.gap - eps << "\"\n"
      << "variable zt equal \"(c_top>0)*c_top+" << p.gap + q.depth + eps << "\"\n"
      << "region ins block " << x0 << " " << x1 << " 0 " << s.aperture << " ${zb} ${zt} units box\n"
      << "if \"${need} > 0\" then \"fix ins moving insert/rate/region seed " << prime_from(100003 + 1000L * static_cast<long>(k))
      << " distributiontemplate pdd nparticles ${need} particlerate " << p.rate
      << " insert_every " << q.period_steps << " overlapcheck yes all_in yes maxattempt 500 vel constant 0 0 "
      << -p.speed << " region ins ntry_mc 10000\" \"run " << q.stage_steps << "\" \"unfix ins\"\n"
      << "region ins delete\n";
  }
  f << "# settling\n"
    << "dump final all custom " << q.settle_steps << " ${dumpfile} id type radius x y z\n"
    << "run " << q.settle_steps << "\n";
}

bool read_liggghts_dump(const std::string& path, std::vector<Vec3>& x, std::vector<double>& r,
                        std::string& error) {
  std::ifstream f(path);
  if (!f) { error = "cannot read " + path; return false; }
  // Keep the last snapshot: "ITEM: ATOMS id type radius x y z".
  std::string line;
  std::vector<Vec3> xs;
  std::vector<double> rs;
  bool atoms = false;
  while (std::getline(f, line)) {
    if (line.rfind("ITEM:", 0) == 0) {
      atoms = line.rfind("ITEM: ATOMS", 0) == 0;
      if (atoms) { xs.clear(); rs.clear(); }
      continue;
    }
    if (!atoms) continue;
    std::istringstream is(line);
    long id = 0;
    int type = 0;
    double rad = 0;
    Vec3 p;
    if (!(is >> id >> type >> rad >> p.x >> p.y >> p.z)) { error = "bad atom line in " + path; return false; }
    if (type == 1) { xs.push_back(p); rs.push_back(rad); }
  }
  if (xs.empty()) { error = "no atoms in " + path; return false; }
  x = xs;
  r = rs;
  return true;
}

}  // namespace proppant::dem
