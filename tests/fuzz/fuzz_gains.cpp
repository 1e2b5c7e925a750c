// libFuzzer target: arbitrary bytes as a gains file (fuzz_entry.hpp states the contract).
#include "tests/fuzz/fuzz_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)ladrc::fuzz::gains_text(ladrc::fuzz::as_text(data, size));
  return 0;
}
