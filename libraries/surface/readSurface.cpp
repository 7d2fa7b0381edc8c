#include "readSurface.hpp"

#include "atomicWrite.hpp"
#include "error.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cstdint>
#include <cstring>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace aqua
{

double lengthUnitScale(const Entry& entry)
{
    const std::string unit = entry.get<std::string>();
    if (unit == "mm") return 1e-3;
    if (unit == "cm") return 1e-2;
    if (unit == "m") return 1.0;
    entry.fail("Unknown length unit \"" + unit + "\"", {"mm", "cm", "m"});
}

TriSurface readSurface(const std::filesystem::path& file, double scale)
{
    const SourceLocation where{file.string(), 0, 0};
    if (!std::filesystem::exists(file))
    {
        throw FatalIOError("Cannot open surface file: no such file", where);
    }
    Assimp::Importer importer;
    // Keep every point as written: no joining, no normals, no other processing.
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const aiScene* scene = importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_SortByPType);
    if (!scene || !scene->mRootNode)
    {
        throw FatalIOError(std::string("Cannot read surface: ") + importer.GetErrorString()
            + "\n    Readable formats are those of assimp (stl obj ply gltf glb fbx off 3mf ...)", where);
    }
    TriSurface s;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m)
    {
        const aiMesh* mesh = scene->mMeshes[m];
        const label offset = label(s.points.size());
        for (unsigned v = 0; v < mesh->mNumVertices; ++v)
        {
            const aiVector3D& p = mesh->mVertices[v];
            s.points.push_back(scale * Vector{double(p.x), double(p.y), double(p.z)});
        }
        for (unsigned f = 0; f < mesh->mNumFaces; ++f)
        {
            const aiFace& face = mesh->mFaces[f];
            if (face.mNumIndices != 3) continue;
            s.triangles.push_back({offset + label(face.mIndices[0]), offset + label(face.mIndices[1]),
                                   offset + label(face.mIndices[2])});
        }
    }
    if (s.triangles.empty())
    {
        throw FatalIOError("The surface holds no triangles", where);
    }
    return s;
}

namespace
{

Vector unitNormal(const TriSurface& s, const std::array<label, 3>& f)
{
    const Vector n = cross(s.points[f[1]] - s.points[f[0]], s.points[f[2]] - s.points[f[0]]);
    const double m = mag(n);
    return m > 0 ? n / m : Vector{};
}

} // namespace

void writeStl(const std::filesystem::path& file, const TriSurface& s, bool binary, const std::string& name)
{
    writeFileAtomically(file, [&](std::ostream& os)
    {
        if (binary)
        {
            char header[80] = {};
            const std::string text = "AquaID binary STL, metres, solid " + name;
            std::memcpy(header, text.data(), std::min<std::size_t>(text.size(), 80));
            os.write(header, 80);
            const auto n = std::uint32_t(s.triangles.size());
            os.write(reinterpret_cast<const char*>(&n), 4);
            for (const auto& f : s.triangles)
            {
                float data[12];
                const Vector nrm = unitNormal(s, f);
                data[0] = float(nrm.x); data[1] = float(nrm.y); data[2] = float(nrm.z);
                for (int k = 0; k < 3; ++k)
                {
                    const Vector& p = s.points[f[k]];
                    data[3 + 3 * k] = float(p.x); data[4 + 3 * k] = float(p.y); data[5 + 3 * k] = float(p.z);
                }
                os.write(reinterpret_cast<const char*>(data), sizeof(data));
                const std::uint16_t attribute = 0;
                os.write(reinterpret_cast<const char*>(&attribute), 2);
            }
        }
        else
        {
            os << "solid " << name << '\n' << std::setprecision(9);
            for (const auto& f : s.triangles)
            {
                const Vector nrm = unitNormal(s, f);
                os << "  facet normal " << nrm.x << ' ' << nrm.y << ' ' << nrm.z << "\n    outer loop\n";
                for (int k = 0; k < 3; ++k)
                {
                    const Vector& p = s.points[f[k]];
                    os << "      vertex " << p.x << ' ' << p.y << ' ' << p.z << '\n';
                }
                os << "    endloop\n  endfacet\n";
            }
            os << "endsolid " << name << '\n';
        }
    });
}

} // namespace aqua
