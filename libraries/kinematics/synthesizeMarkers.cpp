#include "synthesizeMarkers.hpp"

#include "error.hpp"

#include <cmath>
#include <random>

namespace aqua
{

MarkerData synthesizeMarkers
(
    const std::function<std::array<Pose, nSegments>(double)>& poses,
    const std::array<Pose, nSegments>& restPoses,
    const Landmarks& rest,
    const SyntheticMarkerOptions& o
)
{
    AQUA_CHECK(o.rate > 0 && o.duration >= 0 && o.noise >= 0, "positive rate, duration and noise");
    struct Carried { const char* name; int segment; Vector3d local; };
    const Vector3d world[] = {rest.IJ, rest.PX, rest.C7, rest.T8, rest.GH, rest.EL, rest.EM, rest.US, rest.RS, rest.M3};
    const char* names[] = {"IJ", "PX", "C7", "T8", "GH", "EL", "EM", "US", "RS", "M3"};
    const int segmentOf[] = {0, 0, 0, 0, 1, 1, 1, 2, 2, 3};
    std::vector<Carried> carried;
    for (int k = 0; k < 10; ++k)
    {
        const Pose inv = inversePose(restPoses[static_cast<std::size_t>(segmentOf[k])]);
        carried.push_back({names[k], segmentOf[k], inv.topLeftCorner<3, 3>() * world[k] + inv.topRightCorner<3, 1>()});
    }

    const int nFrames = static_cast<int>(std::lround(o.duration * o.rate)) + 1;
    MarkerData m;
    m.source = "synthetic markers";
    m.rate = o.rate;
    m.resize(nFrames, 10);
    for (int k = 0; k < 10; ++k) m.labels[static_cast<std::size_t>(k)] = o.labelPrefix + names[k];
    std::mt19937 gen(o.seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    for (int f = 0; f < nFrames; ++f)
    {
        const std::array<Pose, nSegments> M = poses(f / o.rate);
        for (int k = 0; k < 10; ++k)
        {
            const Pose& P = M[static_cast<std::size_t>(carried[static_cast<std::size_t>(k)].segment)];
            Vector3d p = P.topLeftCorner<3, 3>() * carried[static_cast<std::size_t>(k)].local + P.topRightCorner<3, 1>();
            if (o.noise > 0) p += o.noise * Vector3d(normal(gen), normal(gen), normal(gen));
            m.position(f, k) = p;
            m.residual(f, k) = o.noise;
        }
    }
    for (const MarkerGap& g : o.gaps)
    {
        int k = 0;
        while (k < 10 && g.landmark != names[k]) ++k;
        AQUA_CHECK(k < 10, "gap of an unknown landmark " + g.landmark);
        for (int f = std::max(0, g.firstFrame); f < std::min(nFrames, g.firstFrame + g.nFrames); ++f) m.setMissing(f, k);
    }
    return m;
}

Landmarks syntheticLandmarks(const Skeleton& sk)
{
    const std::array<Pose, nSegments> rest = restPoses(sk);
    const Matrix3d Rt = rest[0].topLeftCorner<3, 3>(), Ru = rest[1].topLeftCorner<3, 3>(), Rf = rest[2].topLeftCorner<3, 3>();
    Landmarks L;
    L.IJ = sk.thoraxOrigin;
    L.PX = L.IJ - 0.18 * Rt.col(1);
    L.C7 = L.IJ - 0.12 * Rt.col(0) + 0.05 * Rt.col(1);
    L.T8 = L.C7 - 0.18 * Rt.col(1);
    L.GH = sk.shoulder;
    L.EL = sk.elbow - 0.04 * Ru.col(2);
    L.EM = sk.elbow + 0.04 * Ru.col(2);
    L.US = sk.wrist + 0.01 * Rf.col(0);
    L.RS = L.US + 0.05 * Rf.col(2);
    L.M3 = sk.handEnd;
    return L;
}

} // namespace aqua
