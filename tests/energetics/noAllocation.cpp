// The per-frame energetics (joint powers, energies, power balance) allocate nothing, like
// inverseDynamics(). Counted by tests/allocationCounter.hpp.
#include "jointPower.hpp"
#include "powerBalance.hpp"
#include "segmentEnergy.hpp"

#include "dynamics/armModel.hpp"
#include "dynamics/smoothChainMotion.hpp"

#include "allocationCounter.hpp"

#include <gtest/gtest.h>

using namespace aqua;
using namespace aqua::test;

TEST(energetics, allocatesNothingPerFrame)
{
    ArmGeometry geometry;
    const ChainModel model = armModel(geometry);
    ChainData data(model);
    std::mt19937 rng(8);
    const auto spec = armMotion(geometry, randomZXY(rng, 1), randomZXY(rng, 1), randomZXY(rng, 1));
    std::vector<BodyMotion> motion;
    std::vector<FrameState> states;
    evaluateChainMotion(spec, 0.4, motion, states);
    Environment env;
    env.fluidDensity = 1000;
    std::vector<double> power(3);
    inverseDynamics(model, data, motion, {}, env);

    {
        const long start = allocationCount();
        const std::vector<double> probe(10);
        EXPECT_GT(allocationCount(), start) << "the counter does not see allocations";
    }
    const long before = allocationCount();
    double sum = 0;
    for (int frame = 0; frame < 100; ++frame)
    {
        jointPowers(model, data, motion, power);
        sum += chainEnergy(model, motion, env).total() + powerBalance(model, data, motion, env).residual();
    }
    EXPECT_EQ(allocationCount() - before, 0);
    EXPECT_TRUE(std::isfinite(sum));
}
