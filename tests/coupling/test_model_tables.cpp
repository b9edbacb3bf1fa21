// One table per selectable model (issue 12): the case loader, the setup check and --help read
// the collision table (lbm/collision_table.hpp) and the drag table (coupling/drag/drag_laws.hpp)
// rather than lists of their own, so a row added there is accepted, checked and listed.
#include <doctest/doctest.h>

#include <string>

#include "coupling/app/setup.hpp"
#include "coupling/drag/drag_laws.hpp"
#include "coupling/exchange/self_response.hpp"
#include "lbm/collision_table.hpp"
#include "run_cli.hpp"

using namespace proppant;

TEST_CASE("model tables: --help lists every collision operator and drag law with its summary") {
  const std::string t = app::selectable_models_text();
  for (const auto& r : lbm::kCollisionTable) {
    CHECK(t.find(std::string(r.name)) != std::string::npos);
    CHECK(t.find(std::string(r.summary)) != std::string::npos);
  }
  for (const auto& l : coupling::drag::drag_laws()) CHECK(t.find(std::string(l.summary)) != std::string::npos);
  for (const auto& m : coupling::exchange::self_velocity_models()) CHECK(t.find(std::string(m.summary)) != std::string::npos);
  const auto help = run_cli("check --help");
  CHECK(help.code == 0);
  CHECK(help.out.find("recursive_regularized") != std::string::npos);
  CHECK(help.out.find("gidaspow_blend") != std::string::npos);
}

TEST_CASE("model tables: the setup check refuses by the operator's row of the collision table") {
  for (const auto& r : lbm::kCollisionTable) {
    const auto plain = app::stability_limits(std::string(r.name), 0);
    const auto closure = app::stability_limits(std::string(r.name), 0.1);
    CHECK(plain.tau_minus_half_min == r.stability.tau_minus_half_min);
    CHECK(closure.tau_minus_half_min == r.stability.tau_minus_half_min_closure);
    CHECK(app::stability_limits(std::string(r.name), 0, 0.1).tau_minus_half_min == r.stability.tau_minus_half_min_qr);
    CHECK(plain.u_lattice_max == r.stability.u_lattice_max);
  }
}
