// Checkpoint and restart of a two-way coupled run through the command line (docs/robustness.md):
// a run straight through and one stopped at a checkpoint inside the inlet ramp, with grains being
// inserted, and restarted give byte-identical files (fluid .vti, particle .vtp, the .pvd with both
// parts, both monitor tables, the final checkpoint) at the same thread count; SIGINT on a running
// coupled process exits 4 and the resumed run ends as one never stopped; a checkpoint of another
// case, of a fluid-only run, truncated or corrupted is refused with what does not match; every
// monitor row keeps injected = inside + removed and the momentum exchanged sums to round-off.
#include <doctest/doctest.h>

#include <chrono>
#include <cstdlib>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "coupling/checkpoint/checkpoint_file.hpp"
#include "run_bg.hpp"
#include "run_cli.hpp"
#include "test_files.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kRestartCoupled = std::string(PROPPANT_TEST_DATA) + "/restart_coupled.toml";

std::vector<std::string> files_of(const std::string& dir) {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(dir)) v.push_back(e.path().filename().string());
  std::sort(v.begin(), v.end());
  return v;
}

// Every row of monitors.csv: injected == inside + the removed_* columns.
void check_accounting(const std::string& csv) {
  std::istringstream f(slurp(csv));
  std::string line;
  std::getline(f, line);
  std::vector<std::string> keys;
  for (std::stringstream ss(line); std::getline(ss, line, ',');) keys.push_back(line);
  int rows = 0;
  while (std::getline(f, line)) {
    std::stringstream ss(line);
    double injected = -1, inside = -1, removed = 0;
    std::string v;
    for (const auto& k : keys) {
      std::getline(ss, v, ',');
      if (k == "injected") injected = std::stod(v);
      if (k == "inside") inside = std::stod(v);
      if (k.rfind("removed_", 0) == 0) removed += std::stod(v);
    }
    CHECK(injected == inside + removed);
    ++rows;
  }
  CHECK(rows > 0);
}

void straight_vs_restarted(int threads) {
  // Threads that sleep at barriers: on a machine busier than its cores (CI, parallel ctest) the
  // default spinning makes the DEM's per-sub-step regions ~30x slower. The results are the same.
  ::setenv("OMP_WAIT_POLICY", "passive", 1);
  const std::string th = " --threads " + std::to_string(threads);
  const std::string straight = test_files::out_dir("coupled_restart", "straight" + std::to_string(threads)), split = test_files::out_dir("coupled_restart", "split" + std::to_string(threads));
  auto a = run_cli("run " + kRestartCoupled + th + " --out " + straight);
  REQUIRE_MESSAGE(a.code == 0, a.out);
  CHECK(a.out.find("accounting exact") != std::string::npos);
  check_momentum_balance(a.out);
  // Stop at t = 0.01 s (LBM step 20 of 80, inside the 40-step inlet ramp, grains entering).
  auto b = run_cli("run " + kRestartCoupled + th + " --out " + split + " --set run.end_time=0.01");
  REQUIRE_MESSAGE(b.code == 0, b.out);
  CHECK(proppant::checkpoint::Reader::read(split + "/checkpoint.ppck").header().step == 20);
  auto c = run_cli("run " + kRestartCoupled + th + " --restart " + split);
  REQUIRE_MESSAGE(c.code == 0, c.out);
  CHECK(c.out.find("restarted       from step 20") != std::string::npos);
  CHECK(c.out.find("accounting exact") != std::string::npos);
  // The same set of files, each byte for byte: fields, particles, series, tables, checkpoint.
  const auto fa = files_of(straight), fb = files_of(split);
  CHECK(fa == fb);
  CHECK(fa.size() == 5 + 5 + 4);  // 5 outputs x (vti, vtp), run.pvd, 2 tables, checkpoint
  for (const auto& f : fa) {
    INFO(f);
    CHECK(slurp(straight + "/" + f) == slurp(split + "/" + f));
  }
  const std::string ma = slurp(straight + "/monitors.csv");
  CHECK(std::count(ma.begin(), ma.end(), '\n') == 1 + 21);  // header + t = 0 + a row every 4 steps
  check_accounting(split + "/monitors.csv");
}

}  // namespace

TEST_CASE("a coupled run stopped at a checkpoint and restarted is byte-identical to the run straight through (1 thread)") {
  straight_vs_restarted(1);
}

TEST_CASE("a coupled run stopped at a checkpoint and restarted is byte-identical to the run straight through (2 threads)") {
  straight_vs_restarted(2);
}

TEST_CASE("SIGINT stops a coupled run with a checkpoint and status 4, and the resumed run ends as one never stopped") {
  const std::string dir = test_files::out_dir("coupled_restart", "sigint");
  const std::string log = dir + ".log";
  const std::string long_run = " --threads 1 --set run.end_time=2 --set run.output_interval=1000 --set run.checkpoint_interval=0";
  const pid_t pid = start_cli("run " + kRestartCoupled + " --out " + dir + long_run, log);
  for (int i = 0; i < 600; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (slurp(dir + "/monitors.csv").find("\n0.01,") != std::string::npos) break;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ::kill(pid, SIGINT);
  const int code = wait_cli(pid);
  const std::string out = slurp(log);
  REQUIRE_MESSAGE(code == 4, out);
  CHECK(out.find("stopped by SIGINT") != std::string::npos);
  CHECK(out.find("resume with: proppant run " + kRestartCoupled + " --restart " + dir) != std::string::npos);
  const long long n = test_files::stopped_step(out);
  CHECK(proppant::checkpoint::Reader::read(dir + "/checkpoint.ppck").header().step == n);
  CHECK(fs::is_regular_file(dir + "/particles_000001.vtp"));  // the state at the stop was written

  // Resume to n + 9 steps; compare with a straight run to the same end.
  char end[32];
  std::snprintf(end, sizeof end, "%.17g", double(n + 9) * 5e-4);
  const std::string sets = std::string(" --threads 1 --set run.end_time=") + end +
                           " --set run.output_interval=1000 --set run.checkpoint_interval=0";
  auto r = run_cli("run " + kRestartCoupled + " --restart " + dir + sets);
  REQUIRE_MESSAGE(r.code == 0, r.out);
  CHECK(r.out.find("accounting exact") != std::string::npos);
  const std::string straight = test_files::out_dir("coupled_restart", "sigint_straight");
  auto s = run_cli("run " + kRestartCoupled + " --out " + straight + sets);
  REQUIRE_MESSAGE(s.code == 0, s.out);
  // The interrupted run has one extra output (the stop): its last pair is number 2.
  CHECK(slurp(dir + "/particles_000002.vtp") == slurp(straight + "/particles_000001.vtp"));
  CHECK(slurp(dir + "/fluid_000002.vti") == slurp(straight + "/fluid_000001.vti"));
  CHECK(slurp(dir + "/monitors.csv") == slurp(straight + "/monitors.csv"));
  CHECK(slurp(dir + "/dune_profiles.csv") == slurp(straight + "/dune_profiles.csv"));
  check_accounting(dir + "/monitors.csv");
}

TEST_CASE("a coupled restart from another case, a fluid-only checkpoint or a damaged file is refused saying what does not match") {
  const std::string dir = test_files::out_dir("coupled_restart", "refuse");
  REQUIRE(run_cli("run " + kRestartCoupled + " --threads 1 --out " + dir + " --set run.end_time=0.01").code == 0);
  const std::string ck = dir + "/checkpoint.ppck";
  const std::string good = slurp(ck);
  auto r = run_cli("run " + kRestartCoupled + " --restart " + dir + " --set particles.rate=2000");
  CHECK(r.code == 2);
  CHECK(r.out.find("another case") != std::string::npos);
  CHECK(r.out.find("particles.injection: checkpoint rate 3000") != std::string::npos);
  r = run_cli("run " + kRestartCoupled + " --restart " + dir + " --set coupling.mode=one_way");
  CHECK(r.code == 2);
  CHECK(r.out.find("coupling: checkpoint two_way") != std::string::npos);
  // One byte flipped in the middle: a section's checksum.
  {
    std::string bad = good;
    bad[bad.size() / 2] ^= 0x40;
    std::ofstream(ck, std::ios::binary) << bad;
  }
  r = run_cli("run " + kRestartCoupled + " --restart " + dir);
  CHECK(r.code == 2);
  CHECK(r.out.find("checksum") != std::string::npos);
  // Cut short.
  std::ofstream(ck, std::ios::binary) << good.substr(0, good.size() - 1000);
  r = run_cli("run " + kRestartCoupled + " --restart " + dir);
  CHECK(r.code == 2);
  CHECK(r.out.find("truncated") != std::string::npos);
  // A checkpoint of the same case run without particles.
  const std::string fluid = test_files::out_dir("coupled_restart", "refuse_fluid");
  REQUIRE(run_cli("run " + kRestartCoupled + " --threads 1 --out " + fluid + " --set run.end_time=0.01 --set particles.enabled=false").code == 0);
  std::ofstream(ck, std::ios::binary) << slurp(fluid + "/checkpoint.ppck");
  r = run_cli("run " + kRestartCoupled + " --restart " + dir);
  CHECK(r.code == 2);
  CHECK(r.out.find("particles.enabled: checkpoint false") != std::string::npos);
  // The untouched checkpoint still restarts; rows a killed run would have written past it are
  // dropped from both tables, not duplicated.
  std::ofstream(ck, std::ios::binary) << good;
  const std::string mon = slurp(dir + "/monitors.csv"), dunes = slurp(dir + "/dune_profiles.csv");
  std::ofstream(dir + "/monitors.csv", std::ios::app) << "0.0105,21,garbage\n";
  std::ofstream(dir + "/dune_profiles.csv", std::ios::app) << "0.0105,slot,garbage\n";
  r = run_cli("run " + kRestartCoupled + " --restart " + dir + " --set run.end_time=0.012");
  CHECK_MESSAGE(r.code == 0, r.out);
  const std::string mon2 = slurp(dir + "/monitors.csv"), dunes2 = slurp(dir + "/dune_profiles.csv");
  CHECK(mon2.rfind(mon, 0) == 0);
  CHECK(dunes2.rfind(dunes, 0) == 0);
  CHECK(mon2.find("garbage") == std::string::npos);
  CHECK(dunes2.find("garbage") == std::string::npos);
  CHECK(std::count(mon2.begin(), mon2.end(), '\n') == std::count(mon.begin(), mon.end(), '\n') + 1);  // the row at step 24
}

TEST_CASE("a coupled run whose output cannot be written (file-size limit) stops with exit 5 and the last checkpoint intact") {
  const std::string dir = test_files::out_dir("coupled_restart", "full");
  REQUIRE(run_cli("run " + kRestartCoupled + " --threads 1 --out " + dir + " --set run.end_time=0.01").code == 0);
  const auto size = fs::file_size(dir + "/checkpoint.ppck");
  const std::string limited = "bash -c 'ulimit -f " + std::to_string(size / 1024 - 8) + "; exec " + PROPPANT_BINARY +
                              " run " + kRestartCoupled + " --threads 1 --restart " + dir + "' 2>&1";
  FILE* p = popen(limited.c_str(), "r");
  REQUIRE(p);
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int status = pclose(p);
  REQUIRE_MESSAGE(WIFEXITED(status), out);
  CHECK_MESSAGE(WEXITSTATUS(status) == 5, out);
  CHECK(out.find("cannot write") != std::string::npos);
  CHECK(out.find("the last complete checkpoint is " + dir + "/checkpoint.ppck") != std::string::npos);
  CHECK(proppant::checkpoint::Reader::read(dir + "/checkpoint.ppck").header().step == 20);
  CHECK_FALSE(fs::exists(dir + "/checkpoint.ppck.tmp"));
}
