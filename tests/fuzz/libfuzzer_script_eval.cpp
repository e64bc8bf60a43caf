// libFuzzer driver (clang -fsanitize=fuzzer): build with -DDRONEBEE_FUZZ=ON and CXX=clang++.
#include "tests/fuzz/fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dronebee::fuzz::fuzzScriptEvaluation(data, size);
  return 0;
}
