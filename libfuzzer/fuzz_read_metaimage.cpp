// libFuzzer harness: tptd::io::read_metaimage on arbitrary bytes (see reader_harness.h for the
// staging of the input and the crash criterion). Seeds: libfuzzer/corpus/fuzz_read_metaimage/.
#include "reader_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return tptd_fuzz::run_reader(data, size, "input.mha", tptd::io::read_metaimage);
}
