// Interruption (docs/robustness.md): SIGINT or SIGTERM sent to a running `proppant run` finishes
// the step, writes a checkpoint and the fields, exits with status 4 and says how to resume; the
// resumed run ends bit-identical to one never interrupted. An output directory that cannot take
// the files (file-size limit standing in for a full disk) gives a clear error, not a crash.
#include <doctest/doctest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <thread>

#include "coupling/checkpoint/checkpoint_file.hpp"
#include "coupling/vtk_io.hpp"
#include "run_bg.hpp"
#include "run_cli.hpp"
#include "test_files.hpp"

namespace fs = std::filesystem;

namespace {

// Starts a long run, waits until it is stepping (first monitor row written), sends `sig`.
std::string interrupt(const std::string& dir, int sig, int& code) {
  const std::string log = dir + ".log";
  const pid_t pid = start_cli("run " + test_files::kRestartSmall + " --out " + dir +
                              " --set run.end_time=1000 --set run.output_interval=1000 --set run.checkpoint_interval=0", log);
  for (int i = 0; i < 600; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (slurp(dir + "/monitors.csv").find("\n0.01,") != std::string::npos) break;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ::kill(pid, sig);
  code = wait_cli(pid);
  return slurp(log);
}

}  // namespace

TEST_CASE("SIGINT stops a run with a checkpoint and status 4, and the resumed run matches one never stopped") {
  const std::string dir = test_files::out_dir("signal", "int");
  int code = 0;
  const std::string out = interrupt(dir, SIGINT, code);
  CHECK_MESSAGE(code == 4, out);
  CHECK(out.find("stopped by SIGINT") != std::string::npos);
  CHECK(out.find("resume with: proppant run " + test_files::kRestartSmall + " --restart " + dir) != std::string::npos);
  const long long n = test_files::stopped_step(out);
  const auto ck = proppant::checkpoint::Reader::read(dir + "/checkpoint.ppck");
  CHECK(ck.header().step == n);
  // The fields at the stop were written and open.
  CHECK(proppant::io::read_vti(dir + "/fluid_000001.vti").cell_fields.size() >= 5);

  // Resume to n + 7 steps; compare with a straight run to the same end.
  char end[32];
  std::snprintf(end, sizeof end, "%.17g", double(n + 7) * 1e-3);
  const std::string sets = std::string(" --set run.end_time=") + end + " --set run.output_interval=1000 --set run.checkpoint_interval=0";
  auto r = run_cli("run " + test_files::kRestartSmall + " --restart " + dir + sets);
  REQUIRE_MESSAGE(r.code == 0, r.out);
  const std::string straight = test_files::out_dir("signal", "straight");
  auto s = run_cli("run " + test_files::kRestartSmall + " --out " + straight + sets);
  REQUIRE_MESSAGE(s.code == 0, s.out);
  const auto a = proppant::io::read_vti(dir + "/fluid_000002.vti"), b = proppant::io::read_vti(straight + "/fluid_000001.vti");
  REQUIRE(a.cell_fields.size() == b.cell_fields.size());
  for (std::size_t k = 0; k < a.cell_fields.size(); ++k) CHECK(a.cell_fields[k].values == b.cell_fields[k].values);
  CHECK(slurp(dir + "/monitors.csv") == slurp(straight + "/monitors.csv"));
}

TEST_CASE("SIGTERM stops a run the same way") {
  const std::string dir = test_files::out_dir("signal", "term");
  int code = 0;
  const std::string out = interrupt(dir, SIGTERM, code);
  CHECK_MESSAGE(code == 4, out);
  CHECK(out.find("stopped by SIGTERM") != std::string::npos);
  CHECK(proppant::checkpoint::Reader::read(dir + "/checkpoint.ppck").header().step == test_files::stopped_step(out));
}

TEST_CASE("a full disk (file-size limit) stops the run with a clear error and the last checkpoint intact") {
  const std::string dir = test_files::out_dir("signal", "full");
  // The first checkpoint (step 30) fits the limit; the output files are small; the limit is met
  // by the monitor table or a later file: whichever write fails must say so and name the file.
  auto r = run_cli("run " + test_files::kRestartSmall + " --out " + dir + " --set run.end_time=0.03");
  REQUIRE(r.code == 0);
  const auto size = fs::file_size(dir + "/checkpoint.ppck");
  const std::string limited = "bash -c 'ulimit -f " + std::to_string(size / 1024 - 4) + "; exec " + PROPPANT_BINARY +
                              " run " + test_files::kRestartSmall + " --restart " + dir + "' 2>&1";
  FILE* p = popen(limited.c_str(), "r");
  REQUIRE(p);
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int status = pclose(p);
  CHECK_MESSAGE(WIFEXITED(status), out);
  CHECK_MESSAGE(WEXITSTATUS(status) == 5, out);
  CHECK(out.find("cannot write") != std::string::npos);
  CHECK(out.find("the last complete checkpoint is " + dir + "/checkpoint.ppck") != std::string::npos);
  CHECK(proppant::checkpoint::Reader::read(dir + "/checkpoint.ppck").header().step == 30);
  CHECK_FALSE(fs::exists(dir + "/checkpoint.ppck.tmp"));
}

TEST_CASE("a run killed outright (SIGKILL, as a power cut) resumes from its last wall-clock checkpoint") {
  const std::string dir = test_files::out_dir("signal", "kill");
  const pid_t pid = start_cli("run " + test_files::kRestartSmall + " --out " + dir + " --checkpoint-every 0.005" +
                              " --set run.end_time=1000 --set run.output_interval=1000 --set run.checkpoint_interval=0",
                              dir + ".log");
  for (int i = 0; i < 600 && !fs::exists(dir + "/checkpoint.ppck"); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  ::kill(pid, SIGKILL);
  CHECK(wait_cli(pid) == -SIGKILL);
  const long long n = proppant::checkpoint::Reader::read(dir + "/checkpoint.ppck").header().step;
  CHECK(n > 0);
  char end[32];
  std::snprintf(end, sizeof end, "%.17g", double(n + 10) * 1e-3);
  const std::string sets = std::string(" --set run.end_time=") + end + " --set run.output_interval=1000 --set run.checkpoint_interval=0";
  auto r = run_cli("run " + test_files::kRestartSmall + " --restart " + dir + sets);
  REQUIRE_MESSAGE(r.code == 0, r.out);
  const std::string straight = test_files::out_dir("signal", "kill_straight");
  REQUIRE(run_cli("run " + test_files::kRestartSmall + " --out " + straight + sets).code == 0);
  // Rows the killed run wrote after its checkpoint were dropped: the table equals the straight one.
  CHECK(slurp(dir + "/monitors.csv") == slurp(straight + "/monitors.csv"));
  const auto a = proppant::io::read_vti(dir + "/fluid_000001.vti"), b = proppant::io::read_vti(straight + "/fluid_000001.vti");
  REQUIRE(a.cell_fields.size() == b.cell_fields.size());
  for (std::size_t k = 0; k < a.cell_fields.size(); ++k) CHECK(a.cell_fields[k].values == b.cell_fields[k].values);
}
