#include "skinnedMeshMotion.hpp"

#include "skinnedMotion.hpp"

namespace aqua
{

namespace
{

class SkinnedMeshMotion : public MeshMotion
{
public:
    explicit SkinnedMeshMotion(SkinnedMotion motion) : motion_(std::move(motion)) {}

    std::string description() const override
    {
        return "skinnedMotion of " + std::to_string(motion_.nPoints()) + " points, "
             + std::to_string(motion_.nFrames()) + " frames from t = " + std::to_string(motion_.startTime())
             + " to " + std::to_string(motion_.endTime()) + " s (constant/motion)";
    }

    void placePoints(double t, std::span<Vector> points) const override { motion_.placePoints(t, points); }

private:
    SkinnedMotion motion_;
};

} // namespace

std::unique_ptr<MeshMotion> makeSkinnedMeshMotion
(
    const Dictionary& dict,
    const std::filesystem::path& caseDir,
    const PolyMesh& mesh,
    const ProcAddressing& addressing
)
{
    SkinnedMotion motion = SkinnedMotion::read(caseDir);
    if (!addressing.empty())
    {
        // A process of a parallel run places its own points, picked from the case's motion
        motion = motion.subset(addressing.points, mesh.points);
    }
    if (motion.nPoints() != mesh.points.size())
    {
        dict.lookupEntry("dynamicFvMesh").fail
        (
            "skinnedMotion places " + std::to_string(motion.nPoints()) + " points but constant/polyMesh has "
          + std::to_string(mesh.points.size()) + ": rerun computeSkinWeights and animateBoundary on this mesh"
        );
    }
    return std::make_unique<SkinnedMeshMotion>(std::move(motion));
}

MeshMotionFactories skinnedMotionFactories()
{
    return {{"skinnedMotion", makeSkinnedMeshMotion}};
}

} // namespace aqua
