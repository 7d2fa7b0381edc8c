// The dictionary parser and writer: any bytes as a case dictionary, parsed, then written back
// (every value the parser accepts must be writable).
#include "dictionaryIO.hpp"
#include "fuzzTarget.hpp"

#include <sstream>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
    using namespace aqua;
    return fuzz::expectCleanErrors([&]
    {
        // As a file, so that #include "relative" resolves next to it, as in a case.
        const auto file = fuzz::writeInput("case/system/fuzzDict", data, size);
        const Dictionary dict = readDictionary(file, fuzz::scratchDir() / "case");
        std::ostringstream os;
        writeFoamFile(os, FoamFileHeader{}, dict, WriteOptions{});
    });
}
