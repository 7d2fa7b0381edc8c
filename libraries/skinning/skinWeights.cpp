#include "skinWeights.hpp"

#include "atomicWrite.hpp"
#include "dictionaryIO.hpp"
#include "error.hpp"

#include <charconv>
#include <cmath>
#include <ostream>

namespace aqua
{

SkinWeights readSkinWeights(const std::filesystem::path& file, long nPoints)
{
    const Dictionary dict = readDictionary(file);
    const std::string name = file.string();
    SkinWeights W;
    W.influences = dict.get<std::vector<std::string>>("influences");
    const Entry& inf = dict.lookupEntry("influences");
    if (W.influences.empty() || W.influences.front() != "world" || W.influences.size() > 8)
    {
        throw FatalIOError("influences must start with world and list at most 8 names", inf.where(), "influences");
    }
    const Entry& np = dict.lookupEntry("nPoints");
    const long n = static_cast<long>(np.get<std::int64_t>());
    if (n < 0 || (nPoints >= 0 && n != nPoints))
    {
        throw FatalIOError("nPoints " + std::to_string(n) + " does not match the mesh's " + std::to_string(nPoints)
                           + " points (rerun computeSkinWeights after changing the mesh)", np.where(), "nPoints");
    }
    const Entry& we = dict.lookupEntry("weights");
    W.w = we.get<std::vector<double>>();
    const std::size_t m = W.influences.size();
    if (W.w.size() != static_cast<std::size_t>(n) * m)
    {
        throw FatalIOError("weights has " + std::to_string(W.w.size()) + " values, expected nPoints x nInfluences = "
                           + std::to_string(static_cast<std::size_t>(n) * m), we.where(), "weights");
    }
    W.body.assign(static_cast<std::size_t>(n), 0);
    W.bodyPatches = dict.get<std::vector<std::string>>("bodyPatches");
    const Entry& be = dict.lookupEntry("bodyPoints");
    for (const std::int64_t i : be.get<std::vector<std::int64_t>>())
    {
        if (i < 0 || i >= n) throw FatalIOError("bodyPoints label " + std::to_string(i) + " out of range", be.where(), "bodyPoints");
        W.body[static_cast<std::size_t>(i)] = 1;
    }
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i)
    {
        double sum = 0;
        for (const double w : W[i])
        {
            if (!(w >= -1e-6 && w <= 1 + 1e-6))
            {
                throw FatalIOError("weight " + std::to_string(w) + " of point " + std::to_string(i) + " is outside [0, 1]",
                                   we.where(), "weights");
            }
            sum += w;
        }
        if (std::abs(sum - 1) > 1e-6)
        {
            throw FatalIOError("the weights of point " + std::to_string(i) + " sum to " + std::to_string(sum)
                               + ", not 1", we.where(), "weights");
        }
    }
    return W;
}

void writeSkinWeights(const std::filesystem::path& file, const SkinWeights& W)
{
    AQUA_CHECK(W.w.size() == W.nPoints() * W.nInfluences(), "nPoints x nInfluences weights");
    writeFileAtomically(file, [&](std::ostream& os)
    {
        os << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n"
              "    location    \"constant\";\n    object      skinWeights;\n}\n"
              "// Written by computeSkinWeights (libraries/skinning/skinWeights.hpp): the weights of every\n"
              "// mesh point over the influences, row by row (point i: entries i*nInfluences ...).\n\n";
        os << "influences  (";
        for (std::size_t j = 0; j < W.nInfluences(); ++j) os << (j ? " " : "") << W.influences[j];
        os << ");\nnPoints     " << W.nPoints() << ";\nbodyPatches (";
        for (std::size_t j = 0; j < W.bodyPatches.size(); ++j) os << (j ? " " : "") << W.bodyPatches[j];
        os << ");\n";
        std::size_t nBody = 0;
        for (const char b : W.body) nBody += b ? 1 : 0;
        os << "bodyPoints  " << nBody << "\n(\n";
        std::size_t k = 0;
        for (std::size_t i = 0; i < W.nPoints(); ++i)
        {
            if (!W.body[i]) continue;
            os << i << (++k % 16 == 0 ? '\n' : ' ');
        }
        os << "\n);\nweights     " << W.w.size() << "\n(\n";
        char buf[64];
        for (std::size_t i = 0; i < W.nPoints(); ++i)
        {
            for (std::size_t j = 0; j < W.nInfluences(); ++j)
            {
                const double w = W.w[i * W.nInfluences() + j];
                const auto r = std::to_chars(buf, buf + sizeof buf, w == 0 ? 0.0 : w, std::chars_format::general, 12);
                os.write(buf, r.ptr - buf);
                os << (j + 1 < W.nInfluences() ? ' ' : '\n');
            }
        }
        os << ");\n";
    });
}

} // namespace aqua
