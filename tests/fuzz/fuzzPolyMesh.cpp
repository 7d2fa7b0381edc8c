// The polyMesh reader and its topology checks: a valid 4-cell mesh with one of its five files
// (chosen by the first byte) replaced by the fuzzer's bytes, ascii or binary.
#include "fuzzTarget.hpp"
#include "polyMesh.hpp"

#include <array>

#ifndef AQUA_TEST_DATA
#error "AQUA_TEST_DATA must name the source tree's tests/ folder"
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
    using namespace aqua;
    namespace fs = std::filesystem;
    static const std::array<const char*, 5> files{"points", "faces", "owner", "neighbour", "boundary"};
    if (size == 0) return 0;

    const fs::path meshDir = fuzz::scratchDir() / "polyMesh";
    static const bool copied = []
    {
        fs::copy(fs::path(AQUA_TEST_DATA) / "badInput/polyMesh/valid", fuzz::scratchDir() / "polyMesh",
                 fs::copy_options::overwrite_existing);
        return true;
    }();
    (void)copied;

    const char* replaced = files[data[0] % files.size()];
    const fs::path original = fs::path(AQUA_TEST_DATA) / "badInput/polyMesh/valid" / replaced;
    fuzz::writeInput(std::string("polyMesh/") + replaced, data + 1, size - 1);
    fuzz::expectCleanErrors([&]
    {
        const PolyMesh mesh = PolyMesh::read(meshDir);
        mesh.checkTopology(meshDir.string());
    });
    fs::copy_file(original, meshDir / replaced, fs::copy_options::overwrite_existing);
    return 0;
}
