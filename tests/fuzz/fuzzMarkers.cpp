// The marker-file readers: C3D (strict and allowTruncated), Qualisys TSV and OpenSim TRC.
// One program per format: AQUA_FUZZ_FORMAT is 0 (C3D), 1 (TSV) or 2 (TRC).
#include "fuzzTarget.hpp"
#include "readC3d.hpp"
#include "readQualisysTsv.hpp"
#include "readTrc.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
    using namespace aqua;
#if AQUA_FUZZ_FORMAT == 0
    const auto file = fuzz::writeInput("markers.c3d", data, size);
    fuzz::expectCleanErrors([&] { (void)readC3d(file); });
    return fuzz::expectCleanErrors([&] { (void)readC3d(file, C3dReadOptions{.allowTruncated = true}); });
#elif AQUA_FUZZ_FORMAT == 1
    const auto file = fuzz::writeInput("markers.tsv", data, size);
    return fuzz::expectCleanErrors([&] { (void)readQualisysTsv(file); });
#elif AQUA_FUZZ_FORMAT == 2
    const auto file = fuzz::writeInput("markers.trc", data, size);
    return fuzz::expectCleanErrors([&] { (void)readTrc(file); });
#else
#error "AQUA_FUZZ_FORMAT must be 0 (C3D), 1 (TSV) or 2 (TRC)"
#endif
}
