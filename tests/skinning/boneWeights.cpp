// Thesis Algorithm 1: influence ratio, smooth step, partition of unity, weight 1 on rigid parts.
#include "boneWeights.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

namespace aqua
{
namespace
{

TEST(BoneWeights, SmoothStepAndInfluenceRatio)
{
    EXPECT_DOUBLE_EQ(smoothStep(0), 0);
    EXPECT_NEAR(smoothStep(1), 1, 1e-15);
    EXPECT_NEAR(smoothStep(0.5), 0.5, 1e-15);
    const double h = 1e-6;
    EXPECT_NEAR((smoothStep(h) - smoothStep(0)) / h, 0, 1e-5);
    EXPECT_NEAR((smoothStep(1) - smoothStep(1 - h)) / h, 0, 1e-5);
    for (double r = 0; r <= 1; r += 0.01) EXPECT_GE(smoothStep(r + 0.01), smoothStep(r) - 1e-15);
    const double a = 0.3;
    EXPECT_DOUBLE_EQ(influenceRatio(a, 2.5, a), 1);     // on the distal cone
    EXPECT_DOUBLE_EQ(influenceRatio(2.5, a, a), 0);     // on the proximal cone
    EXPECT_DOUBLE_EQ(influenceRatio(1.2, 1.2, a), 0.5); // symmetric
    EXPECT_DOUBLE_EQ(influenceRatio(0.1, 3.0, a), 1);   // clamped
}

// A straight arm along x; points around it on a cylinder of radius 0.04 m.
TEST(BoneWeights, PartitionOfUnityAndRigidPartsAwayFromJoints)
{
    Skeleton sk;
    sk.thoraxOrigin = {0.2, 0, 0};
    sk.shoulder = {0.4, 0, 0};
    sk.elbow = {0.7, 0, 0};
    sk.wrist = {0.95, 0, 0};
    sk.handEnd = {1.15, 0, 0};
    std::vector<Vector> pts;
    std::vector<Segment> seg;
    std::mt19937 g(1);
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < 4000; ++i)
    {
        const double x = 0.2 + 0.95 * u(g), a = 2 * std::numbers::pi * u(g);
        pts.push_back({x, 0.04 * std::cos(a), 0.04 * std::sin(a)});
        seg.push_back(x < 0.4 ? Segment::thorax : x < 0.7 ? Segment::upperArm : x < 0.95 ? Segment::forearm : Segment::hand);
    }
    BoneWeightParameters p;
    p.blendRadius = 0.08;
    const std::vector<double> w = boneWeights(pts, seg, sk, p);
    ASSERT_EQ(w.size(), 5 * pts.size());
    const double joints[3] = {0.4, 0.7, 0.95};
    for (std::size_t i = 0; i < pts.size(); ++i)
    {
        double sum = 0;
        for (int j = 0; j < 5; ++j)
        {
            EXPECT_GE(w[5 * i + j], 0);
            EXPECT_LE(w[5 * i + j], 1);
            sum += w[5 * i + j];
        }
        EXPECT_NEAR(sum, 1, 1e-14);
        EXPECT_EQ(w[5 * i], 0) << "the world has no weight on the body";
        double dMin = 1e9;
        for (const double xj : joints) dMin = std::min(dMin, std::abs(pts[i].x - xj));   // from the joint planes
        if (dMin > p.blendRadius)
        {
            EXPECT_EQ(w[5 * i + 1 + static_cast<std::size_t>(seg[i])], 1) << "point at x = " << pts[i].x;
        }
    }
    // Across the elbow the weights change continuously: points just either side agree.
    const std::vector<Vector> two{{0.7 - 1e-6, 0.04, 0}, {0.7 + 1e-6, 0.04, 0}};
    const std::vector<Segment> twoSeg{Segment::upperArm, Segment::forearm};
    const std::vector<double> w2 = boneWeights(two, twoSeg, sk, p);
    for (int j = 0; j < 5; ++j) EXPECT_NEAR(w2[j], w2[5 + j], 1e-3);
    EXPECT_NEAR(w2[2], 0.5, 1e-3);
}

} // namespace
} // namespace aqua
