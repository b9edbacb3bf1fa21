// libFuzzer target: see fuzz_entry.hpp for what the bytes mean; tools/fuzz.sh runs it.
#include "fuzz_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  proppant::fuzz::case_loader(data, size);
  return 0;
}
