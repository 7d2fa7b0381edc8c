#include "mannequin.hpp"
#include "kinematicsSettings.hpp"

#include "atomicWrite.hpp"
#include "dictionaryIO.hpp"
#include "error.hpp"
#include "readSurface.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace aqua
{

namespace
{

Vector unit(const Vector& v) { return v / mag(v); }

//- Rotation of v about unit axis n by angle a (Rodrigues).
Vector rotate(const Vector& v, const Vector& n, double a)
{
    return std::cos(a) * v + std::sin(a) * cross(n, v) + (1 - std::cos(a)) * dot(n, v) * n;
}

//- Polynomial smooth minimum of blend width k (Quilez): min(a, b) when |a - b| >= k.
double smoothMin(double a, double b, double k)
{
    if (k <= 0) return std::min(a, b);
    const double h = std::max(k - std::abs(a - b), 0.0) / k;
    return std::min(a, b) - h * h * k / 4;
}

Vector3d toEigen(const Vector& v) { return Vector3d(v.x, v.y, v.z); }

} // namespace

double Mannequin::primitive(const Primitive& q, const Vector& x) const
{
    if (q.kind == 2)
    {
        // Rounded plate: distance to a rectangle (half-sides semi.x along axes[0], semi.y along
        // axes[1], about a) minus the radius semi.z; rims as round as the plate is thick.
        const Vector d = x - q.a;
        const double s0 = std::clamp(dot(d, q.axes[0]), -q.semi.x, q.semi.x);
        const double s1 = std::clamp(dot(d, q.axes[1]), -q.semi.y, q.semi.y);
        return mag(d - s0 * q.axes[0] - s1 * q.axes[1]) - q.semi.z;
    }
    if (q.kind == 0)
    {
        // Ellipsoid bound of Quilez: k0 (k0 - 1) / k1, exact on the surface, ~distance near it.
        const Vector d = x - q.a;
        double k0 = 0, k1 = 0;
        for (int i = 0; i < 3; ++i)
        {
            const double c = dot(d, q.axes[i]);
            k0 += std::pow(c / q.semi[i], 2);
            k1 += std::pow(c / (q.semi[i] * q.semi[i]), 2);
        }
        k0 = std::sqrt(k0);
        k1 = std::sqrt(k1);
        return k1 > 0 ? k0 * (k0 - 1) / k1 : -std::min({q.semi.x, q.semi.y, q.semi.z});
    }
    // Tapered capsule: distance to the axis minus the radius interpolated along it.
    const Vector ab = q.b - q.a;
    const double t = std::clamp(dot(x - q.a, ab) / magSqr(ab), 0.0, 1.0);
    return mag(x - (q.a + t * ab)) - ((1 - t) * q.semi.x + t * q.semi.y);
}

double Mannequin::value(const Vector& x) const
{
    double f = 1e300;
    for (const Primitive& q : primitives_) f = smoothMin(f, primitive(q, x), q.blend);
    return f;
}

Vector Mannequin::onSkin(const Vector& from, const Vector& direction) const
{
    AQUA_CHECK(value(from) < 0, "landmark search must start inside the body");
    const Vector d = unit(direction);
    double lo = 0, hi = 0.01;
    while (value(from + hi * d) < 0)
    {
        lo = hi;
        hi *= 1.5;
        AQUA_CHECK(hi < 10, "no skin found along the search direction");
    }
    for (int i = 0; i < 60; ++i)
    {
        const double mid = 0.5 * (lo + hi);
        (value(from + mid * d) < 0 ? lo : hi) = mid;
    }
    return from + 0.5 * (lo + hi) * d;
}

Mannequin::Mannequin(const MannequinParameters& p)
:
    p_(p)
{
    if (!(p.height > 0.5 && p.height < 2.5)) throw FatalError("Mannequin height must be in (0.5, 2.5) m");
    if (!(p.mass > 10 && p.mass < 250)) throw FatalError("Mannequin mass must be in (10, 250) kg");
    if (!(p.elevation >= 0 && p.elevation <= M_PI)) throw FatalError("Mannequin elevation must be in [0, 180] degrees");
    if (!(std::abs(p.axialRotation) <= M_PI)) throw FatalError("Mannequin axial rotation must be in [-180, 180] degrees");
    if (!(p.elbowFlexion >= 0 && p.elbowFlexion <= 2.0943951023931953))
    {
        throw FatalError("Mannequin elbow flexion must be in [0, 120] degrees");
    }

    const double H = p.height;
    const double L = H / 1.80;                              // length scale
    const double g = std::sqrt((p.mass / 75.0) / L);        // girth scale
    // ANSUR II female/male ratios of the means (see the header).
    const double shoulderF = p.female ? 0.91 : 1.0, chestF = p.female ? 0.92 : 1.0,
                 armF = p.female ? 0.92 : 1.0, wristF = p.female ? 0.88 : 1.0, handF = p.female ? 0.88 : 1.0;
    const Vector X{1, 0, 0}, Y{0, 1, 0}, Z{0, 0, 1};

    // Joint centres of the hanging arm (Y levels from Drillis & Contini via Winter).
    const double yAcromion = 0.818 * H;
    const Vector AC0{-0.01 * L, yAcromion, 0.200 * L * shoulderF};
    const Vector GH = AC0 + Vector{0, -0.045 * L, -0.015 * L};
    // The raised humerus direction (scaptionMotion.hpp's convention) and the smallest
    // rotation from the hanging arm (-Y) to it.
    const Vector plane = std::cos(p.planeAngle) * X + std::sin(p.planeAngle) * Z;
    const Vector u = -std::cos(p.elevation) * Y + std::sin(p.elevation) * plane;
    Vector axis = cross(-Y, u);
    const double angle = std::atan2(mag(axis), dot(-Y, u));
    axis = mag(axis) > 1e-12 ? axis / mag(axis) : Z;
    auto raise = [&](const Vector& hangingOffset) { return GH + rotate(hangingOffset, axis, angle); };

    const double upperArm = 0.186 * H, forearm = 0.146 * H, hand = 0.108 * H;
    const Vector elbow = raise(-upperArm * Y);
    // Arm-fixed directions: lateral (thumb side, palm forward) and anterior (palm normal); the
    // forearm and hand turned about the lateral axis by the elbow flexion: along f, palm normal n.
    const Vector lateral = rotate(rotate(Z, axis, angle), u, p.axialRotation);
    const Vector anterior = rotate(rotate(X, axis, angle), u, p.axialRotation);
    const Vector f = std::cos(p.elbowFlexion) * u + std::sin(p.elbowFlexion) * anterior;
    const Vector n = std::cos(p.elbowFlexion) * anterior - std::sin(p.elbowFlexion) * u;
    const Vector wrist = elbow + forearm * f;

    auto ellipsoid = [&](const Vector& c, const Vector& a0, const Vector& a1, const Vector& a2, const Vector& semi, double k)
    {
        Primitive q{0, c, {}, {a0, a1, a2}, semi, k};
        primitives_.push_back(q);
    };
    auto capsule = [&](const Vector& a, const Vector& b, double ra, double rb, double k)
    {
        Primitive q{1, a, b, {}, Vector{ra, rb, 0}, k};
        primitives_.push_back(q);
    };

    // Trunk: pelvis, abdomen and chest ellipsoids, shoulder girdle, neck stub.
    const double w = g * chestF;
    ellipsoid({-0.01 * L, 0.545 * H, 0}, X, Y, Z, {0.105 * w, 0.080 * H, 0.160 * w}, 0);
    ellipsoid({0, 0.625 * H, 0}, X, Y, Z, {0.105 * w, 0.080 * H, 0.145 * w}, 0.08 * L);
    ellipsoid({0, 0.720 * H, 0}, X, Y, Z, {0.115 * w, 0.095 * H, 0.165 * w}, 0.08 * L);
    capsule({-0.02 * L, GH.y, -GH.z}, {-0.02 * L, GH.y, GH.z - 0.02 * L}, 0.055 * g, 0.055 * g, 0.06 * L);
    capsule({-0.02 * L, 0.78 * H, 0}, {-0.02 * L, 0.875 * H, 0}, 0.058 * g, 0.056 * g, 0.04 * L);
    // Right arm: deltoid, upper arm, forearm, flattened hand (fingers together).
    const double a = g * armF;
    capsule(GH, GH + 0.02 * L * u, 0.056 * a, 0.054 * a, 0.04 * L);
    capsule(GH, elbow, 0.050 * a, 0.040 * a, 0.03 * L);
    capsule(elbow, wrist, 0.042 * a, 0.027 * g * wristF, 0.02 * L);
    const double handRadius = 0.014 * g * handF;        // half the thickness of the flat hand
    primitives_.push_back(Primitive{2, wrist + 0.5 * hand * f, {}, {f, lateral, n},
        {0.53 * hand - handRadius, 0.045 * g * handF - handRadius, handRadius}, 0.035 * L});

    inside_ = {0, 0.70 * H, 0};
    boundingRadius_ = 0;
    for (const Vector& c : {wrist + 1.1 * hand * f, Vector{0, 0.40 * H, 0}, Vector{0, 0.95 * H, 0},
                            Vector{0, 0.72 * H, -0.3 * L}, Vector{0.2 * L, 0.72 * H, 0}, Vector{-0.2 * L, 0.72 * H, 0}})
    {
        boundingRadius_ = std::max(boundingRadius_, 1.1 * mag(c - inside_));
    }
    // Landmarks on the skin.
    const double yIJ = yAcromion - 0.035 * L;
    landmarks_["IJ"] = onSkin({0, yIJ, 0}, X);
    landmarks_["PX"] = onSkin({0, yIJ - 0.17 * L, 0}, X);
    landmarks_["C7"] = onSkin({-0.02 * L, yIJ + 0.04 * L, 0}, -X);
    landmarks_["T8"] = onSkin({0, yIJ - 0.17 * L, 0}, -X);
    landmarks_["AC"] = onSkin(GH, Y + 0.3 * Z);
    landmarks_["GH"] = GH;
    landmarks_["EL"] = onSkin(elbow, lateral);
    landmarks_["EM"] = onSkin(elbow, -lateral);
    landmarks_["RS"] = onSkin(wrist, lateral);
    landmarks_["US"] = onSkin(wrist, -lateral);
    const Vector knuckles = wrist + 0.45 * hand * f;
    landmarks_["M3"] = onSkin(knuckles, -n);            // the back of the hand
    landmarks_["M5"] = onSkin(knuckles, -lateral);
    landmarks_["FT"] = onSkin(wrist + 0.5 * hand * f, f);

    auto e = [&](const char* n) { return toEigen(landmarks_.at(n)); };
    skeleton_.source = "makeMannequin";
    skeleton_.thoraxOrigin = e("IJ");
    skeleton_.shoulder = toEigen(GH);
    skeleton_.elbow = 0.5 * (e("EL") + e("EM"));
    skeleton_.wrist = 0.5 * (e("US") + e("RS"));
    skeleton_.handEnd = e("FT");
    std::map<std::string, Vector3d> all;
    for (const auto& [name, x] : landmarks_) all[name] = toEigen(x);
    skeleton_.frames = segmentPoses(frameLandmarks(all));
}

} // namespace aqua

namespace aqua
{

void writeMannequinFiles(const std::filesystem::path& caseDir, const Mannequin& m, const TriSurface& body)
{
    writeStl(caseDir / "constant/triSurface/body.stl", body);
    const MannequinParameters& p = m.parameters();
    std::ostringstream note;
    note << "makeMannequin: height " << p.height << " m, mass " << p.mass << " kg, " << (p.female ? "female" : "male")
         << ", elevation " << p.elevation * 180 / M_PI << " deg in the plane " << p.planeAngle * 180 / M_PI
         << " deg from sagittal";
    if (p.axialRotation != 0) note << ", turned " << p.axialRotation * 180 / M_PI << " deg about the humerus";
    if (p.elbowFlexion != 0) note << ", elbow flexed " << p.elbowFlexion * 180 / M_PI << " deg";
    auto header = [&](const char* object)
    {
        FoamFileHeader h;
        h.className = "dictionary";
        h.object = object;
        h.location = "constant";
        h.note = note.str();
        return h;
    };
    WriteOptions opts;
    opts.precision = 10;
    Dictionary landmarks("landmarks");
    for (const std::string& name : landmarkNames()) landmarks.set(name, m.landmarks().at(name));
    writeFileAtomically(caseDir / "constant/landmarks", [&](std::ostream& os)
    {
        writeFoamFile(os, header("landmarks"), landmarks, opts);
    });
    writeFileAtomically(caseDir / "constant/skeleton", [&](std::ostream& os)
    {
        writeFoamFile(os, header("skeleton"), skeletonDictionary(m.skeleton()), opts);
    });
}

} // namespace aqua
