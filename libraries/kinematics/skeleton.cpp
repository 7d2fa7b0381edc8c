#include "skeleton.hpp"

#include "error.hpp"
#include "kinematicsSettings.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace aqua
{

namespace
{

Vector3d toEigen(const Vector& v) { return Vector3d(v.x, v.y, v.z); }

Vector3d perpendicular(const Vector3d& ref, const Vector3d& Y)
{
    const Vector3d z = ref - ref.dot(Y) * Y;
    AQUA_CHECK(z.norm() > 1e-9, "reference direction not parallel to the segment axis");
    return z.normalized();
}

Pose frame(const Vector3d& origin, const Vector3d& Y, const Vector3d& Z)
{
    Matrix3d R;
    R.col(0) = Y.cross(Z);
    R.col(1) = Y;
    R.col(2) = Z;
    return makePose(R, origin);
}

Vector3d unitAxis(const Vector3d& v, const Skeleton& s, const char* what)
{
    if (!(v.norm() > 1e-9))
    {
        throw FatalError("The skeleton of " + s.source + " has coincident " + what + " centres");
    }
    return v.normalized();
}

} // namespace

Skeleton defaultSkeleton()
{
    Skeleton s;
    s.source = "built-in default (right arm hanging at the side)";
    s.thoraxOrigin = Vector3d(0, 1.45, 0);
    s.shoulder = Vector3d(0, 1.40, 0.18);
    s.elbow = Vector3d(0, 1.10, 0.18);
    s.wrist = Vector3d(0, 0.85, 0.18);
    s.handEnd = Vector3d(0, 0.66, 0.18);
    return s;
}

Skeleton readSkeleton(const Dictionary& dict)
{
    Skeleton s;
    s.source = dict.where().file.empty() ? dict.name() : dict.where().file;
    s.thoraxOrigin = toEigen(dict.get<Vector>("thoraxOrigin"));
    const Dictionary& joints = dict.subDict("joints");
    auto centre = [&](const char* name)
    {
        const Entry& e = joints.lookupEntry(name);
        return toEigen(e.isDict() ? e.dict().get<Vector>("centre") : e.get<Vector>());
    };
    s.shoulder = centre("shoulder");
    s.elbow = centre("elbow");
    s.wrist = centre("wrist");
    s.handEnd = centre("handEnd");

    if (const Dictionary* segments = dict.findDict("segments"))
    {
        std::array<Pose, nSegments> M;
        const char* parents[nSegments] = {"none", "thorax", "upperArm", "forearm"};
        for (int i = 0; i < nSegments; ++i)
        {
            const std::string name = segmentName(allSegments[i]);
            const Dictionary& seg = segments->subDict(name);
            const Entry& parent = seg.lookupEntry("parent");
            if (parent.get<std::string>() != parents[i])
            {
                parent.fail("The parent of " + name + " must be " + parents[i], {parents[i]});
            }
            const Entry& axesEntry = seg.lookupEntry("axes");
            const std::vector<Vector> axes = axesEntry.get<std::vector<Vector>>();
            if (axes.size() != 3) axesEntry.fail("Expected three axes (X Y Z) for segment " + name);
            Matrix3d R;
            for (int k = 0; k < 3; ++k) R.col(k) = toEigen(axes[k]);
            if (!((R.transpose() * R - Matrix3d::Identity()).norm() < 1e-6) || !(R.determinant() > 0))
            {
                axesEntry.fail("The axes of segment " + name + " are not orthonormal and right-handed");
            }
            M[i] = makePose(R, toEigen(seg.get<Vector>("origin")));
        }
        s.frames = M;
    }
    return s;
}

Dictionary skeletonDictionary(const Skeleton& s)
{
    auto vec = [](const Vector3d& v) { return Vector{v.x(), v.y(), v.z()}; };
    Dictionary d("skeleton");
    d.set("thoraxOrigin", vec(s.thoraxOrigin));
    Dictionary joints("joints");
    const std::pair<const char*, const Vector3d*> centres[] =
        {{"shoulder", &s.shoulder}, {"elbow", &s.elbow}, {"wrist", &s.wrist}, {"handEnd", &s.handEnd}};
    for (const auto& [name, c] : centres)
    {
        Dictionary j(name);
        j.set("centre", vec(*c));
        joints.setSubDict(name, j);
    }
    d.setSubDict("joints", joints);
    if (s.frames)
    {
        Dictionary segments("segments");
        const char* parents[nSegments] = {"none", "thorax", "upperArm", "forearm"};
        for (int i = 0; i < nSegments; ++i)
        {
            const Pose& M = (*s.frames)[i];
            Dictionary seg(segmentName(allSegments[i]));
            seg.set("parent", std::string(parents[i]));
            seg.set("origin", vec(M.block<3, 1>(0, 3)));
            TokenList axes{Token::punctuation('(')};
            for (int k = 0; k < 3; ++k)
            {
                const TokenList a = toTokens(vec(M.block<3, 1>(0, k)));
                axes.insert(axes.end(), a.begin(), a.end());
            }
            axes.push_back(Token::punctuation(')'));
            seg.add(Entry("axes", axes, SourceLocation{}));
            segments.setSubDict(segmentName(allSegments[i]), seg);
        }
        d.setSubDict("segments", segments);
    }
    return d;
}

std::map<std::string, Vector3d> readLandmarks(const Dictionary& dict)
{
    std::map<std::string, Vector3d> L;
    for (const std::string& name : landmarkNames()) L[name] = toEigen(dict.get<Vector>(name));
    return L;
}

Landmarks frameLandmarks(const std::map<std::string, Vector3d>& L)
{
    auto at = [&](const char* name)
    {
        const auto it = L.find(name);
        AQUA_CHECK(it != L.end(), std::string("landmark ") + name + " missing");
        return it->second;
    };
    return Landmarks{at("IJ"), at("PX"), at("C7"), at("T8"), at("GH"), at("EL"), at("EM"),
                     at("US"), at("RS"), at("M3")};
}

std::array<Pose, nSegments> restPoses(const Skeleton& s)
{
    if (s.frames) return *s.frames;
    std::array<Pose, nSegments> M;
    M[0] = makePose(Matrix3d::Identity(), s.thoraxOrigin);

    const Vector3d Yu = unitAxis(s.shoulder - s.elbow, s, "shoulder and elbow");
    const Vector3d bend = (s.wrist - s.elbow).cross(Yu);
    const Vector3d Zu = bend.norm() > 1e-6 * (s.wrist - s.elbow).norm() ? bend.normalized() : perpendicular(Vector3d::UnitZ(), Yu);
    M[1] = frame(s.shoulder, Yu, Zu);

    const Vector3d Yf = unitAxis(s.elbow - s.wrist, s, "elbow and wrist");
    const Vector3d Zf = perpendicular(Zu, Yf);
    M[2] = frame(s.wrist, Yf, Zf);

    const Vector3d Yh = unitAxis(s.wrist - s.handEnd, s, "wrist and hand-end");
    M[3] = frame(s.handEnd, Yh, perpendicular(Zf, Yh));
    return M;
}

Vector3d shoulderProximalReference(const Skeleton& s)
{
    const Vector3d up = restPoses(s)[0].topLeftCorner<3, 3>().col(1).normalized();
    const Vector3d humerus = (s.elbow - s.shoulder).normalized();
    const Vector3d toOrigin = s.thoraxOrigin - s.shoulder;
    const double below = std::asin(std::clamp(-humerus.dot(up), 0.0, 1.0));   // rad below the horizontal
    const Vector3d horizontal = toOrigin - toOrigin.dot(up) * up;
    if (below <= 0 || horizontal.norm() < 1e-6 * toOrigin.norm()) return s.thoraxOrigin;
    constexpr double deg = std::numbers::pi / 180;
    const double turn = std::min(3.5 * below, 67 * deg);
    // IJ's direction turned down, never past 85 degrees below the horizontal (an IJ already
    // below the shoulder would be turned beyond the vertical)
    const double rise = std::max(std::atan2(toOrigin.dot(up), horizontal.norm()) - turn, -85 * deg);
    return s.shoulder + toOrigin.norm() * (std::cos(rise) * horizontal.normalized() + std::sin(rise) * up);
}

} // namespace aqua
