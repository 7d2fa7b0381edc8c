// inverseDynamics() runs per frame: once its ChainData is made it must not allocate (STYLE.md,
// the Pinocchio habit). Counted by tests/allocationCounter.hpp.
#include "inverseDynamics.hpp"

#include "armModel.hpp"
#include "smoothChainMotion.hpp"

#include "allocationCounter.hpp"

#include <gtest/gtest.h>

using namespace aqua;
using namespace aqua::test;

TEST(inverseDynamics, allocatesNothingPerFrame)
{
    ArmGeometry geometry;
    const ChainModel model = armModel(geometry);
    ChainData data(model);
    std::mt19937 rng(3);
    const auto spec = armMotion(geometry, randomZXY(rng, 1), randomZXY(rng, 1), randomZXY(rng, 1));
    std::vector<BodyMotion> motion;
    std::vector<FrameState> states;
    evaluateChainMotion(spec, 0.4, motion, states);
    const std::vector<Wrench> fluid(3, Wrench{Vector3d(1, 2, 3), Vector3d(0.1, 0.2, 0.3)});
    Environment env;
    env.fluidDensity = 1000;

    {
        const long start = allocationCount();
        const std::vector<double> probe(10);
        EXPECT_GT(allocationCount(), start) << "the counter does not see allocations";
    }
    const long before = allocationCount();
    for (int frame = 0; frame < 100; ++frame) inverseDynamics(model, data, motion, fluid, env);
    const long after = allocationCount();
    EXPECT_EQ(after - before, 0);
    EXPECT_GT(data.joints[2].ics.force.norm(), 0);
}
