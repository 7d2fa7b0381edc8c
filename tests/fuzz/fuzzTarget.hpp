// What every fuzz target shares. A target feeds the fuzzer's bytes to one reader, the way an
// application reads a case file. Bad input must end in an aqua::Error (a clear message, which
// the target swallows); anything else is a bug the fuzzer reports: another exception type
// (std::terminate -> abort), a crash, a sanitizer report, a leak or a hang.
//
// The same target files build two ways (tests/fuzz/CMakeLists.txt):
//  - with clang's libFuzzer (-fsanitize=fuzzer,address,undefined): coverage-guided fuzzing,
//    run by tests/fuzz/run for millions of executions;
//  - with any compiler and replayMain.cpp: the corpus replayed plus a few thousand mutations
//    of it, a short run that ./Alltest does under the sanitizer build.
#pragma once

#include "error.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace aqua::fuzz
{

//- A scratch folder of this process, made on first use: aquaFuzz-PID in $AQUA_FUZZ_SCRATCH if
//  set (tests/fuzz/run), else in /dev/shm when it exists, else in /tmp.
const std::filesystem::path& scratchDir();

//- Write the bytes to scratchDir()/name and return the path (readers take files).
std::filesystem::path writeInput(const std::string& name, const uint8_t* data, std::size_t size);

//- Run `body`; an aqua::Error (bad input, clearly reported) is the expected outcome.
template<class Body>
int expectCleanErrors(Body&& body)
{
    try
    {
        body();
    }
    catch (const aqua::Error&)
    {
    }
    return 0;
}

} // namespace aqua::fuzz

//- The entry point libFuzzer calls (and replayMain.cpp, without libFuzzer).
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size);
