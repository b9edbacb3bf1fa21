// The checkpoint container (coupling/checkpoint/checkpoint_file.hpp): round trip, and refusal of a
// truncated, corrupted, other-version or other-case file with a message saying what differs; an
// interrupted write (file-size limit, as a full disk) leaves the previous checkpoint intact.
#include <doctest/doctest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sys/resource.h>
#include <unistd.h>

#include "coupling/checkpoint/checkpoint_file.hpp"

namespace fs = std::filesystem;
using namespace proppant::checkpoint;

namespace {

Header header(const std::string& fp = "grid = 4 x 3 x 3\nlattice.dt = 0.001\n") {
  Header h;
  h.program_version = "test";
  h.fingerprint = fp;
  h.step = 42;
  h.time = 0.042;
  return h;
}

Writer sample(std::size_t n = 1000) {
  Writer w;
  std::vector<double> a(n);
  for (std::size_t i = 0; i < n; ++i) a[i] = 0.1 * double(i);
  w.add_vector("a", a);
  w.add_value("step", std::int64_t(42));
  w.add_string("text", "fluid_000001.vti");
  return w;
}

std::string error_of(const std::vector<std::uint8_t>& bytes) {
  try {
    Reader::parse(bytes, "ck");
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "";
}

std::string ckfile_path(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("proppant_ckfile_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return (d / name).string();
}

}  // namespace

TEST_CASE("crc32 matches the standard check value") {
  CHECK(crc32("123456789", 9) == 0xCBF43926u);
}

TEST_CASE("a checkpoint reads back every section exactly") {
  const auto bytes = sample().serialize(header());
  const Reader r = Reader::parse(bytes, "ck");
  CHECK(r.header().step == 42);
  CHECK(r.header().time == 0.042);
  const auto a = r.vector<double>("a", 1000);
  CHECK(a[999] == 0.1 * 999);
  CHECK(r.value<std::int64_t>("step") == 42);
  CHECK(r.string("text") == "fluid_000001.vti");
  CHECK_THROWS_WITH_AS(r.vector<double>("a", 999), doctest::Contains("expected 7992"), CheckpointError);
  CHECK_THROWS_WITH_AS(r.section("nope"), doctest::Contains("no section 'nope'"), CheckpointError);
}

TEST_CASE("a truncated, corrupted or other-version checkpoint is refused saying which") {
  const auto good = sample().serialize(header());
  auto cut = good;
  cut.resize(good.size() / 2);
  CHECK(error_of(cut).find("truncated") != std::string::npos);
  auto flipped = good;
  flipped[good.size() / 2] ^= 0x10;
  CHECK(error_of(flipped).find("checksum does not match") != std::string::npos);
  auto version = good;
  version[8] = 7;
  CHECK(error_of(version).find("format version 7, this program reads version 1") != std::string::npos);
  CHECK(error_of({'h', 'e', 'l', 'l', 'o'}).find("not a proppant checkpoint") != std::string::npos);
  // Every prefix is refused cleanly (never a crash or an out-of-range read).
  for (std::size_t n = 0; n < good.size(); n += 97) {
    std::vector<std::uint8_t> p(good.begin(), good.begin() + std::ptrdiff_t(n));
    CHECK_FALSE(error_of(p).empty());
  }
}

TEST_CASE("a checkpoint of another case is refused naming the keys that differ") {
  const Reader r = Reader::parse(sample().serialize(header()), "ck");
  CHECK_NOTHROW(r.require_compatible(header()));
  try {
    r.require_compatible(header("grid = 5 x 3 x 3\nlattice.dt = 0.001\n"));
    FAIL("accepted another case");
  } catch (const CheckpointError& e) {
    CHECK(std::string(e.what()).find("grid: checkpoint 4 x 3 x 3, case 5 x 3 x 3") != std::string::npos);
    CHECK(std::string(e.what()).find("lattice.dt") == std::string::npos);
  }
  Header other = header();
  other.program_version = "9.9";
  CHECK_THROWS_WITH_AS(r.require_compatible(other), doctest::Contains("written by proppant test, this is 9.9"), CheckpointError);
}

TEST_CASE("a write that fails part-way (file-size limit, as a full disk) keeps the previous checkpoint") {
  const std::string path = ckfile_path("state.ppck");
  sample(100).write(path, header());
  const auto before = Reader::read(path).vector<double>("a", 100);
  // RLIMIT_FSIZE makes write() fail with EFBIG once the file reaches the limit, as ENOSPC would.
  std::signal(SIGXFSZ, SIG_IGN);
  rlimit old{};
  getrlimit(RLIMIT_FSIZE, &old);
  rlimit small = old;
  small.rlim_cur = 4096;
  REQUIRE(setrlimit(RLIMIT_FSIZE, &small) == 0);
  std::string msg;
  try {
    sample(100000).write(path, header());
  } catch (const CheckpointError& e) {
    msg = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  CHECK(msg.find("cannot write") != std::string::npos);
  CHECK(msg.find("previous checkpoint") != std::string::npos);
  CHECK_FALSE(fs::exists(path + ".tmp"));
  CHECK(Reader::read(path).vector<double>("a", 100) == before);
  fs::remove_all(fs::path(path).parent_path());
}
