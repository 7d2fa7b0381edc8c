#include "sweptVolumes.hpp"

#include "error.hpp"

namespace aqua
{

namespace
{

double triangleSweptVolume
(
    const Vector& a, const Vector& b, const Vector& c,
    const Vector& a1, const Vector& b1, const Vector& c1
)
{
    const Vector da = a1 - a, db = b1 - b, dc = c1 - c;
    const Vector e1 = b - a, e2 = c - a, f1 = db - da, f2 = dc - da;
    const Vector meanArea = 0.5 * (cross(e1, e2) + 0.5 * (cross(e1, f2) + cross(f1, e2)) + (1.0 / 3.0) * cross(f1, f2));
    return dot(meanArea, da + db + dc) / 3.0;
}

} // namespace

void faceSweptVolumes
(
    const FaceList& faces,
    std::span<const Vector> oldPoints,
    std::span<const Vector> newPoints,
    std::vector<double>& swept
)
{
    AQUA_CHECK(oldPoints.size() == newPoints.size(), "old and new points differ in number");
    swept.resize(faces.size());
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
        const auto face = faces[f];
        const std::size_t n = face.size();
        if (n == 3)
        {
            const auto i0 = std::size_t(face[0]), i1 = std::size_t(face[1]), i2 = std::size_t(face[2]);
            swept[f] = triangleSweptVolume(oldPoints[i0], oldPoints[i1], oldPoints[i2],
                                           newPoints[i0], newPoints[i1], newPoints[i2]);
            continue;
        }
        Vector c0{}, c1{};
        for (label p : face)
        {
            c0 += oldPoints[std::size_t(p)];
            c1 += newPoints[std::size_t(p)];
        }
        c0 /= double(n);
        c1 /= double(n);
        double sum = 0;
        for (std::size_t k = 0; k < n; ++k)
        {
            const auto i = std::size_t(face[k]), j = std::size_t(face[(k + 1) % n]);
            sum += triangleSweptVolume(oldPoints[i], oldPoints[j], c0, newPoints[i], newPoints[j], c1);
        }
        swept[f] = sum;
    }
}

} // namespace aqua
