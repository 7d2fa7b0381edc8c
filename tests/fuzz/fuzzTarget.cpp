#include "fuzzTarget.hpp"

#include <cstdlib>
#include <fstream>
#include <unistd.h>

namespace aqua::fuzz
{

const std::filesystem::path& scratchDir()
{
    static const std::filesystem::path dir = []
    {
        // tests/fuzz/run names a folder of its own (removed when it ends, even on Ctrl-C,
        // which libFuzzer ends with _Exit: no destructor of ours runs)
        const char* run = std::getenv("AQUA_FUZZ_SCRATCH");
        const std::filesystem::path base = run && *run ? std::filesystem::path(run)
                                         : std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : "/tmp";
        std::filesystem::path d = base / ("aquaFuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        return d;
    }();
    return dir;
}

std::filesystem::path writeInput(const std::string& name, const uint8_t* data, std::size_t size)
{
    const std::filesystem::path file = scratchDir() / name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream os(file, std::ios::binary | std::ios::trunc);
    os.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return file;
}

} // namespace aqua::fuzz
