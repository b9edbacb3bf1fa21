// Replays the fuzz corpus (tests/data/fuzz/<target>/, minimized by tools/fuzz.sh) through the
// same entry points as the libFuzzer targets: every input must end in success or a proper input
// error (the entry points swallow InputError, GeometryError and CheckpointError only), never in
// a crash, a hang or another exception. The suite's AddressSanitizer tree replays it too.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "../fuzz/fuzz_entry.cpp"  // the entry points, compiled into this test as into the targets

namespace {

int replay(const std::string& target, void (*entry)(const std::uint8_t*, std::size_t)) {
  const std::filesystem::path dir = std::filesystem::path(PROPPANT_TEST_DATA) / "fuzz" / target;
  REQUIRE(std::filesystem::is_directory(dir));
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    std::ifstream f(e.path(), std::ios::binary);
    const std::vector<char> b((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    INFO(e.path().string());
    CHECK_NOTHROW(entry(reinterpret_cast<const std::uint8_t*>(b.data()), b.size()));
    ++n;
  }
  return n;
}

}  // namespace

TEST_CASE("the case-loader fuzz corpus loads or is refused with an input error") {
  CHECK(replay("case_loader", proppant::fuzz::case_loader) > 10);
}
TEST_CASE("the .vti fuzz corpus reads or is refused with a geometry error") {
  CHECK(replay("vti", proppant::fuzz::vti) > 0);
}
TEST_CASE("the raw-voxel fuzz corpus reads or is refused with a geometry error") {
  CHECK(replay("raw", proppant::fuzz::raw) > 0);
}
TEST_CASE("the checkpoint fuzz corpus reads or is refused with a checkpoint error") {
  CHECK(replay("checkpoint", proppant::fuzz::checkpoint) > 0);
}
