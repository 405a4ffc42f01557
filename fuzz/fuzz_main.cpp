// libFuzzer entry point; DEXPLAN_FUZZ_BODY names the body in fuzz_targets.h that this target runs.
// A broken promise prints what was broken and aborts, so libFuzzer keeps the input as a crash.

#include "fuzz/fuzz_targets.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string broken = dexplan::fuzz::DEXPLAN_FUZZ_BODY(
        std::string_view(reinterpret_cast<const char*>(data), size));
    if (!broken.empty()) {
        std::fprintf(stderr, "broken promise: %s\n", broken.c_str());
        std::abort();
    }
    return 0;
}
