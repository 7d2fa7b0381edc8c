// The field-file reader: any bytes as a field of a 4-cell mesh, decoded as scalars and as
// vectors, ascii or binary (the FoamFile header says which).
#include "fieldFile.hpp"
#include "fuzzTarget.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
    using namespace aqua;
    const auto file = fuzz::writeInput("0/U", data, size);
    fuzz::expectCleanErrors([&]
    {
        const FieldFile field = FieldFile::read(file);
        (void)field.dimensions();
        (void)field.boundaryField();
        (void)field.internalField<double>(4);
    });
    fuzz::expectCleanErrors([&]
    {
        const FieldFile field = FieldFile::read(file);
        (void)field.internalField<Vector>(4);
    });
    return 0;
}
