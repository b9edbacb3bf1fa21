// Checkpoint and restart of a fluid run through the command line (docs/robustness.md): a run
// straight through and one stopped at a checkpoint (inside the inlet ramp, with the power-law
// warm start live) and restarted give bit-identical fields, the same .pvd series and the same
// monitor table, row for row. A restart of another case is refused with what differs.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>

#include "coupling/checkpoint/checkpoint_file.hpp"
#include "coupling/vtk_io.hpp"
#include "run_bg.hpp"
#include "run_cli.hpp"
#include "test_files.hpp"

namespace fs = std::filesystem;

namespace {

void check_same_fields(const std::string& a, const std::string& b) {
  const auto fa = proppant::io::read_vti(a), fb = proppant::io::read_vti(b);
  REQUIRE(fa.cell_fields.size() == fb.cell_fields.size());
  for (std::size_t k = 0; k < fa.cell_fields.size(); ++k) {
    INFO(fa.cell_fields[k].name);
    CHECK(fa.cell_fields[k].values == fb.cell_fields[k].values);  // bit for bit
  }
}

}  // namespace

TEST_CASE("a fluid run stopped at a checkpoint and restarted matches the run straight through bit for bit") {
  const std::string straight = test_files::out_dir("restart", "straight"), split = test_files::out_dir("restart", "split");
  auto a = run_cli("run " + test_files::kRestartSmall + " --out " + straight);
  REQUIRE_MESSAGE(a.code == 0, a.out);
  // Stop at t = 0.03 s (step 30 of 100, inside the 50-step ramp), where the first run checkpoints.
  auto b = run_cli("run " + test_files::kRestartSmall + " --out " + split + " --set run.end_time=0.03");
  REQUIRE_MESSAGE(b.code == 0, b.out);
  REQUIRE(fs::is_regular_file(split + "/checkpoint.ppck"));
  CHECK(proppant::checkpoint::Reader::read(split + "/checkpoint.ppck").header().step == 30);
  auto c = run_cli("run " + test_files::kRestartSmall + " --restart " + split);
  REQUIRE_MESSAGE(c.code == 0, c.out);
  CHECK(c.out.find("restarted       from step 30") != std::string::npos);
  for (int k : {3, 5, 10}) {
    char name[32];
    std::snprintf(name, sizeof name, "/fluid_%06d.vti", k);
    check_same_fields(straight + name, split + name);
  }
  CHECK(slurp(straight + "/fluid.pvd") == slurp(split + "/fluid.pvd"));
  const std::string ma = slurp(straight + "/monitors.csv"), mb = slurp(split + "/monitors.csv");
  CHECK(std::count(ma.begin(), ma.end(), '\n') == 1 + 50);  // header + a row every 2 steps
  CHECK(ma == mb);
  // The final checkpoints agree too (same state, same counters).
  CHECK(slurp(straight + "/checkpoint.ppck") == slurp(split + "/checkpoint.ppck"));
}

TEST_CASE("a restart appends after the checkpoint: rows a killed run wrote past it are dropped, not duplicated") {
  const std::string dir = test_files::out_dir("restart", "append");
  REQUIRE(run_cli("run " + test_files::kRestartSmall + " --out " + dir + " --set run.end_time=0.03").code == 0);
  const std::string at_ckpt = slurp(dir + "/monitors.csv");
  // As if the run had gone on past the checkpoint before being killed.
  { std::ofstream(dir + "/monitors.csv", std::ios::app) << "0.032,32,garbage\n"; }
  REQUIRE(run_cli("run " + test_files::kRestartSmall + " --restart " + dir + " --set run.end_time=0.04").code == 0);
  const std::string after = slurp(dir + "/monitors.csv");
  CHECK(after.rfind(at_ckpt, 0) == 0);
  CHECK(after.find("garbage") == std::string::npos);
  CHECK(std::count(after.begin(), after.end(), '\n') == 1 + 20);
}

TEST_CASE("a restart of another case, or from a damaged checkpoint, is refused saying what does not match") {
  const std::string dir = test_files::out_dir("restart", "other");
  REQUIRE(run_cli("run " + test_files::kRestartSmall + " --out " + dir + " --set run.end_time=0.03").code == 0);
  auto r = run_cli("run " + test_files::kRestartSmall + " --restart " + dir + " --set boundaries.inlet.0.velocity=0.06");
  CHECK(r.code == 2);
  CHECK(r.out.find("another case") != std::string::npos);
  CHECK(r.out.find("inlet.0: checkpoint inlet 0.05") != std::string::npos);
  // Truncated file.
  const std::string ck = dir + "/checkpoint.ppck";
  fs::resize_file(ck, fs::file_size(ck) - 100);
  r = run_cli("run " + test_files::kRestartSmall + " --restart " + dir);
  CHECK(r.code == 2);
  CHECK(r.out.find("truncated") != std::string::npos);
  r = run_cli("run " + test_files::kRestartSmall + " --restart " + test_files::out_dir("restart", "none"));
  CHECK(r.code == 2);
  CHECK(r.out.find("no checkpoint there") != std::string::npos);
}
