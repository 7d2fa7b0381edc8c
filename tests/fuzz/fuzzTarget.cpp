#include "fuzzTarget.hpp"

#include <fstream>
#include <unistd.h>

namespace aqua::fuzz
{

const std::filesystem::path& scratchDir()
{
    static const std::filesystem::path dir = []
    {
        const std::filesystem::path base = std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : "/tmp";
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
