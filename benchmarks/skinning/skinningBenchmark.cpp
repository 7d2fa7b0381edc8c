// Timing of the skinned mesh motion (issue 5): the weight computation (computeSkinWeights) and
// placing every mesh point at one time (SkinnedMotion::placePoints, the solver's per-step cost;
// goal: 300k points in under 20 ms), on the test's tetrahedral box with an arm-shaped hole
// (tests/skinning/skinningTestMeshes.hpp) refined n times per 0.1 m, or on a case's mesh.
//
// Sample runs:
//     skinningBenchmark 9                 (box mesh, ~330k points)
//     skinningBenchmark -case myCase      (constant/polyMesh + constant/skinWeights + constant/motion)
#include "computeSkinWeights.hpp"
#include "skinnedMotion.hpp"
#include "skinningTestMeshes.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

namespace
{

double seconds(std::chrono::steady_clock::time_point a)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}

// Best of `repeats` placements at times spread over the motion (ms).
double placeMs(const aqua::SkinnedMotion& motion, int repeats)
{
    std::vector<aqua::Vector> points(motion.nPoints());
    double best = 1e300;
    for (int r = 0; r < repeats; ++r)
    {
        const double t = motion.startTime() + (motion.endTime() - motion.startTime()) * (r + 0.37) / repeats;
        const auto start = std::chrono::steady_clock::now();
        motion.placePoints(t, points);
        best = std::min(best, 1e3 * seconds(start));
    }
    volatile double sink = points[points.size() / 2].x;
    (void)sink;
    return best;
}

} // namespace

int main(int argc, char* argv[])
{
    using namespace aqua;
    if (argc == 3 && std::string(argv[1]) == "-case")
    {
        const SkinnedMotion motion = SkinnedMotion::read(argv[2]);
        std::cout << motion.nPoints() << " points, " << motion.nFrames() << " frames: placePoints best of 20: "
                  << placeMs(motion, 20) << " ms\n";
        return 0;
    }
    const int n = argc > 1 ? std::atoi(argv[1]) : 9;
    auto start = std::chrono::steady_clock::now();
    const PolyMesh mesh = test::armBoxMesh(n);
    std::cout << "Box mesh n = " << n << ": " << mesh.nPoints() << " points, " << mesh.nCells() << " cells ("
              << seconds(start) << " s to build)\n";
    std::ostringstream log;
    start = std::chrono::steady_clock::now();
    const Skeleton sk = test::armSkeleton();
    const SkinWeights W = computeSkinWeights(mesh, sk, readSkinWeightSettings(Dictionary("d"), mesh), log);
    std::cout << "computeSkinWeights: " << seconds(start) << " s\n";

    // A frame sequence turning the arm about the shoulder and bending the elbow.
    const std::array<Pose, nSegments> rest = restPoses(sk);
    MotionFrames F;
    F.influences = W.influences;
    for (int k = 0; k <= 100; ++k)
    {
        const double t = 0.01 * k;
        const Matrix3d A = axisAngle(Vector3d::UnitY(), 0.1 * t), B = axisAngle(Vector3d::UnitZ(), 0.2 * t);
        const Pose D1 = makePose(A, sk.shoulder - A * sk.shoulder), D2 = D1 * makePose(B, sk.elbow - B * sk.elbow);
        F.times.push_back(t);
        F.T.push_back({DualQuaternion::identity(), dualQuaternion(Pose(rest[0] * inversePose(rest[0]))),
                       dualQuaternion(D1), dualQuaternion(D2), dualQuaternion(D2)});
    }
    for (const BlendMethod volume : {BlendMethod::screw, BlendMethod::dualQuaternion, BlendMethod::linear})
    {
        F.volumeBlending = volume;
        const SkinnedMotion motion(mesh.points, W, F);
        std::cout << "placePoints (" << mesh.nPoints() << " points, volume " << blendMethodName(volume)
                  << ", skin dualQuaternion), best of 20: " << placeMs(motion, 20) << " ms\n";
    }
    return 0;
}
