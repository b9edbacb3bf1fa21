#include "dem/particles.hpp"

#include <numbers>

#include "dem/buffers.hpp"

namespace proppant::dem {

std::size_t ParticleData::add(const Vec3& x, const Vec3& v, double r, double density, int mat,
                              std::uint32_t pid, double time, bool fixed) {
  const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  pos.push_back(x);
  vel.push_back(fixed ? Vec3{} : v);
  omega.push_back({});
  force.push_back({});
  torque.push_back({});
  dvel.push_back({});
  domega.push_back({});
  radius.push_back(r);
  mass.push_back(m);
  inv_mass.push_back(fixed ? 0.0 : 1 / m);
  inv_inertia.push_back(fixed ? 0.0 : 1 / (0.4 * m * r * r));  // I = 2/5 m R^2
  insert_time.push_back(time);
  id.push_back(pid);
  material.push_back(static_cast<std::uint16_t>(mat));
  zone.push_back(0);
  parked.push_back(0);
  return pos.size() - 1;
}

void ParticleData::permute(const std::vector<std::uint32_t>& order) {
  std::vector<unsigned char> scratch;
  permute(order, scratch);
}

void ParticleData::permute(const std::vector<std::uint32_t>& order,
                           std::vector<unsigned char>& s) {
  gather_in_place(pos, order, s); gather_in_place(vel, order, s); gather_in_place(omega, order, s);
  gather_in_place(force, order, s); gather_in_place(torque, order, s);
  gather_in_place(dvel, order, s); gather_in_place(domega, order, s);
  gather_in_place(radius, order, s); gather_in_place(mass, order, s);
  gather_in_place(inv_mass, order, s); gather_in_place(inv_inertia, order, s);
  gather_in_place(insert_time, order, s); gather_in_place(id, order, s);
  gather_in_place(material, order, s); gather_in_place(zone, order, s);
  gather_in_place(parked, order, s);
}

void ParticleData::park(std::size_t i) {
  // Far from everything and from each other (no contact can form), not integrated.
  pos[i] = {1e6 + 10.0 * static_cast<double>(i), 1e6, 1e6};
  vel[i] = omega[i] = force[i] = torque[i] = dvel[i] = domega[i] = {};
  inv_mass[i] = inv_inertia[i] = 0;
  parked[i] = 1;
}

std::size_t ParticleData::bytes() const {
  return (pos.capacity() + vel.capacity() + omega.capacity() + force.capacity() +
          torque.capacity() + dvel.capacity() + domega.capacity()) * sizeof(Vec3) +
         (radius.capacity() + mass.capacity() + inv_mass.capacity() + inv_inertia.capacity() +
          insert_time.capacity()) * sizeof(double) +
         id.capacity() * 4 + material.capacity() * 2 + zone.capacity() + parked.capacity();
}

}  // namespace proppant::dem
