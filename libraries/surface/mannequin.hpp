// AquaID's test subject: a smooth upper body (trunk from the pelvis to a neck stub, and the
// right arm: upper arm, forearm, flattened hand with the fingers together) as an implicit
// surface f(x) = 0 (f < 0 inside) of ellipsoids, tapered capsules and a rounded plate (the
// hand: a rectangle swept by a sphere of half its thickness) joined by smooth unions
// (polynomial smooth minimum, blend width k per joint), sized from published ratios:
//   - lengths as fractions of the height H (Drillis & Contini 1966, as tabulated in Winter,
//     Biomechanics and Motor Control of Human Movement, 4th ed. 2009, fig. 4.1):
//     acromion 0.818 H, chest 0.720 H, hip 0.530 H, chin 0.870 H; upper arm 0.186 H,
//     forearm 0.146 H, hand 0.108 H;
//   - breadths and girths: round values of adult means (ANSUR II, Gordon et al. 2014) for
//     a 1.80 m, 75 kg man (biacromial breadth 0.40 m, chest breadth 0.33 m, upper-arm girth
//     0.31 m, wrist girth 0.17 m, hand breadth 0.09 m), female ones scaled by the ANSUR II
//     female/male ratios of those means (0.91, 0.92, 0.92, 0.88, 0.88); not a statistical fit;
//   - girths scale with sqrt(mass / height) (constant density: cross-section ~ mass / length).
// Rest pose: the humerus at `elevation` from the downward vertical in the plane of elevation
// at `planeAngle` from the sagittal plane towards lateral (the convention of
// scaptionMotion.hpp), the palm facing forward before the arm is raised (the smallest rotation
// takes the hanging arm to the raised one), then turned about the humerus by `axialRotation`
// (right-handed about the humerus's distal direction, as the sculling motion's: positive is
// external rotation of the right arm), the elbow flexed by `elbowFlexion` about the arm's
// lateral axis (the forearm turned towards the palm; 0: straight), the wrist straight.
// Default 90 deg elevation in the plane 30 deg from sagittal: mid-range of a 0-180 deg
// scaption (doc/architecture.md section 6), with water all round the arm.
// Landmarks are placed on the skin by marching from a point inside (bisection on f).
#pragma once

#include "skeleton.hpp"
#include "triSurface.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace aqua
{

struct MannequinParameters
{
    double height = 1.80;               // m
    double mass = 75;                   // kg
    bool female = false;
    double elevation = 1.5707963267948966;     // rad, humerus from the downward vertical
    double planeAngle = 0.5235987755982988;    // rad, plane of elevation from sagittal
    double axialRotation = 0;                   // rad, about the humerus (external +)
    double elbowFlexion = 0;                    // rad, forearm from the humerus's line
};

class Mannequin
{
public:
    explicit Mannequin(const MannequinParameters& p);

    //- The implicit function (m; negative inside, about the distance near the skin).
    double value(const Vector& x) const;

    //- A point well inside and the radius (m) of a sphere about it holding the whole body.
    const Vector& inside() const { return inside_; }
    double boundingRadius() const { return boundingRadius_; }

    //- IJ PX C7 T8 AC GH EL EM US RS M3 M5 FT in the rest pose (m).
    const std::map<std::string, Vector>& landmarks() const { return landmarks_; }

    //- Joint centres and segment frames (METHOD.md section 1) of the rest pose.
    const Skeleton& skeleton() const { return skeleton_; }

    const MannequinParameters& parameters() const { return p_; }

private:
    struct Primitive
    {
        int kind;               // 0 ellipsoid, 1 tapered capsule, 2 rounded plate
        Vector a, b;            // ellipsoid, plate: centre; capsule: ends
        Vector axes[3];         // ellipsoid, plate: unit axes
        Vector semi;            // ellipsoid: semi-axes; capsule: radii at a (x) and b (y);
                                // plate: half-sides (x, y) and rounding radius (z)
        double blend;           // m, blend width with the union of the primitives before it
    };
    double primitive(const Primitive& q, const Vector& x) const;
    Vector onSkin(const Vector& from, const Vector& direction) const;

    MannequinParameters p_;
    std::vector<Primitive> primitives_;
    Vector inside_;
    double boundingRadius_ = 1;
    std::map<std::string, Vector> landmarks_;
    Skeleton skeleton_;
};

//- Write constant/triSurface/body.stl (binary, m), constant/landmarks and constant/skeleton
//  (doc/caseFiles.md) into `caseDir`, each atomically.
void writeMannequinFiles(const std::filesystem::path& caseDir, const Mannequin& mannequin, const TriSurface& body);

} // namespace aqua
