// computeSkinWeights on a tetrahedral box with an arm-shaped hole: partition of unity and
// 0 <= w <= 1 at every point, the world on the outer boundary, the skin weights on the body,
// harmonic inside (each free weight the weighted mean of its neighbours').
#include "computeSkinWeights.hpp"
#include "dictionaryIO.hpp"
#include "harmonicWeights.hpp"
#include "skinningTestMeshes.hpp"
#include "testHelpers.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace aqua
{
namespace
{

TEST(ComputeSkinWeights, ArmInABox)
{
    const PolyMesh mesh = test::armBoxMesh(2);
    const Dictionary dict = parseDictionary("limitAngle 20; blendRadius 0.1;", "skinWeightsDict");
    const SkinWeightSettings settings = readSkinWeightSettings(dict, mesh);
    std::ostringstream log;
    const SkinWeights W = computeSkinWeights(mesh, test::armSkeleton(), settings, log);
    ASSERT_EQ(W.nPoints(), mesh.points.size());
    ASSERT_EQ(W.nInfluences(), 5u);
    EXPECT_EQ(W.bodyPatches, (std::vector<std::string>{"thorax", "upperArm", "forearm", "hand"}));
    std::vector<char> outer(mesh.points.size(), 0);
    const PolyPatch& o = mesh.patches[static_cast<std::size_t>(mesh.findPatch("outer"))];
    for (label f = o.start; f < o.start + o.size; ++f)
        for (const label v : mesh.faces[static_cast<std::size_t>(f)]) outer[static_cast<std::size_t>(v)] = 1;
    std::size_t nBody = 0;
    for (std::size_t i = 0; i < W.nPoints(); ++i)
    {
        double sum = 0;
        for (const double w : W[i])
        {
            EXPECT_GE(w, 0);
            EXPECT_LE(w, 1);
            sum += w;
        }
        EXPECT_NEAR(sum, 1, 1e-12);
        if (outer[i]) { EXPECT_EQ(W[i][0], 1); }
        if (W.body[i])
        {
            ++nBody;
            EXPECT_EQ(W[i][0], 0);
        }
    }
    EXPECT_GT(nBody, 100u);
    // The hand's far end is rigid on the hand; the middle of the upper arm on the upper arm.
    for (std::size_t i = 0; i < W.nPoints(); ++i)
    {
        if (!W.body[i]) continue;
        const Vector& x = mesh.points[i];
        if (x.x > 0.999) { EXPECT_NEAR(W[i][4], 1, 1e-12); }
        if (std::abs(x.x - 0.55) < 0.02) { EXPECT_NEAR(W[i][2], 1, 1e-9) << x.x << " " << x.y << " " << x.z; }
    }
    // Harmonic: a free point's weights are the |e|-weighted mean of its neighbours'.
    const auto edges = meshEdges(mesh);
    std::vector<double> num(W.w.size(), 0.0), den(W.nPoints(), 0.0);
    for (const auto& e : edges)
    {
        const std::size_t a = static_cast<std::size_t>(e[0]), b = static_cast<std::size_t>(e[1]);
        const double c = mag(mesh.points[a] - mesh.points[b]);
        den[a] += c;
        den[b] += c;
        for (std::size_t j = 0; j < 5; ++j)
        {
            num[5 * a + j] += c * W.w[5 * b + j];
            num[5 * b + j] += c * W.w[5 * a + j];
        }
    }
    for (std::size_t i = 0; i < W.nPoints(); ++i)
    {
        if (W.body[i] || outer[i]) continue;
        for (std::size_t j = 0; j < 5; ++j) EXPECT_NEAR(W.w[5 * i + j], num[5 * i + j] / den[i], 1e-9);
    }
    EXPECT_NE(log.str().find("Harmonic volume weights"), std::string::npos);
}

TEST(ComputeSkinWeights, SettingsErrorsNameKeywordAndChoices)
{
    const PolyMesh mesh = test::armBoxMesh(1);
    auto expectError = [&](const std::string& text, const std::string& reason, int line)
    {
        try
        {
            readSkinWeightSettings(parseDictionary(text, "system/skinWeightsDict"), mesh);
            FAIL() << "no error for " << text;
        }
        catch (const FatalIOError& e)
        {
            EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
            EXPECT_EQ(e.where().file, "system/skinWeightsDict");
            EXPECT_EQ(e.where().firstLine, line) << e.what();
        }
    };
    expectError("segmentPatches\n{\n    hand (palm);\n}\n", "no patch \"palm\"", 3);
    expectError("limitAngle 95;", "out of range", 1);
    expectError("\nblendRadius -1;", "out of range", 2);
    expectError("diffusion { lenght 0.01; }", "Unknown keyword \"lenght\"", 1);
    expectError("limitAngel 10;", "Unknown keyword", 1);
    expectError("freePatches (symmetry);", "no patch \"symmetry\"", 1);
}

TEST(SkinWeightsFile, RoundTripAndChecks)
{
    test::TempDir dir;
    SkinWeights W;
    W.influences = {"world", "thorax"};
    W.w = {1, 0, 0.25, 0.75, 0, 1};
    W.body = {0, 0, 1};
    W.bodyPatches = {"thorax"};
    writeSkinWeights(dir / "skinWeights", W);
    const SkinWeights R = readSkinWeights(dir / "skinWeights", 3);
    EXPECT_EQ(R.w, W.w);
    EXPECT_EQ(R.body, W.body);
    EXPECT_EQ(R.influences, W.influences);
    EXPECT_EQ(R.bodyPatches, W.bodyPatches);
    EXPECT_THROW(readSkinWeights(dir / "skinWeights", 4), FatalIOError);
    W.w[2] = 0.5;
    writeSkinWeights(dir / "bad", W);
    try
    {
        readSkinWeights(dir / "bad", 3);
        FAIL();
    }
    catch (const FatalIOError& e)
    {
        EXPECT_NE(std::string(e.what()).find("point 1 sum to"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace aqua
