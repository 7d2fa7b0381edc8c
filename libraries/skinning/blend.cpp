#include "blend.hpp"

#include <cmath>

namespace aqua
{

const std::vector<std::string>& blendMethodNames()
{
    static const std::vector<std::string> names{"linear", "dualQuaternion", "screw"};
    return names;
}

std::string blendMethodName(BlendMethod m)
{
    return blendMethodNames()[static_cast<std::size_t>(m)];
}

BlendMethod blendMethod(const std::string& name, const SourceLocation& where, const std::string& keyword)
{
    const auto& names = blendMethodNames();
    for (std::size_t i = 0; i < names.size(); ++i)
    {
        if (names[i] == name) return static_cast<BlendMethod>(i);
    }
    throw FatalIOError("Unknown blending method \"" + name + "\"", where, keyword, names);
}

void BlendTransforms::set(std::span<const DualQuaternion> transforms)
{
    AQUA_CHECK(transforms.size() <= maxInfluences, "at most maxInfluences transforms");
    n = transforms.size();
    for (std::size_t j = 0; j < n; ++j)
    {
        q[j] = normalised(transforms[j]);
        const Pose P = toPose(q[j]);
        for (int r = 0; r < 3; ++r)
        {
            for (int c = 0; c < 4; ++c) M[j][static_cast<std::size_t>(4 * r + c)] = P(r, c);
        }
        xi[j] = logTwist(q[j]);
        xiFlat[j] = {xi[j].omega.x(), xi[j].omega.y(), xi[j].omega.z(), xi[j].v.x(), xi[j].v.y(), xi[j].v.z()};
    }
    nMoving = 0;
    for (std::size_t j = 0; j < n; ++j)
    {
        if (xi[j].omega.squaredNorm() + xi[j].v.squaredNorm() > 0) moving[nMoving++] = j;
    }
    for (std::size_t p = 0; p < n; ++p)
    {
        for (std::size_t j = 0; j < n; ++j) sign[p][j] = dot(q[p].real, q[j].real) < 0 ? -1.0 : 1.0;
    }
}

namespace
{

inline Vector blendLinear(const BlendTransforms& T, const double* w, const Vector& x)
{
    std::array<double, 12> m{};
    for (std::size_t j = 0; j < T.n; ++j)
    {
        if (w[j] == 0) continue;
        for (std::size_t k = 0; k < 12; ++k) m[k] += w[j] * T.M[j][k];
    }
    return
    {
        m[0] * x.x + m[1] * x.y + m[2] * x.z + m[3],
        m[4] * x.x + m[5] * x.y + m[6] * x.z + m[7],
        m[8] * x.x + m[9] * x.y + m[10] * x.z + m[11]
    };
}

inline Vector blendDualQuaternion(const BlendTransforms& T, const double* w, const Vector& x)
{
    std::size_t pivot = 0;
    for (std::size_t j = 1; j < T.n; ++j)
    {
        if (w[j] > w[pivot]) pivot = j;
    }
    double r[4] = {0, 0, 0, 0}, d[4] = {0, 0, 0, 0};
    for (std::size_t j = 0; j < T.n; ++j)
    {
        if (w[j] == 0) continue;
        const double s = w[j] * T.sign[pivot][j];
        const DualQuaternion& q = T.q[j];
        r[0] += s * q.real.w; r[1] += s * q.real.x; r[2] += s * q.real.y; r[3] += s * q.real.z;
        d[0] += s * q.dual.w; d[1] += s * q.dual.x; d[2] += s * q.dual.y; d[3] += s * q.dual.z;
    }
    // Kavan et al. 2008: x' = R(r/|r|) x + 2 (r0 d_v - d0 r_v + r_v x d_v) / |r|^2.
    const double n2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3];
    const Vector rv{r[1], r[2], r[3]}, dv{d[1], d[2], d[3]};
    const Vector c = cross(rv, x);
    const Vector rotated = x + (2 / n2) * (r[0] * c + cross(rv, c));
    return rotated + (2 / n2) * (r[0] * dv - d[0] * rv + cross(rv, dv));
}

inline Vector blendScrew(const BlendTransforms& T, const double* w, const Vector& x)
{
    // exp(xi^) x with xi = sum_j w_j xi_j (influences with a zero twist add nothing)
    double o[3] = {0, 0, 0}, v[3] = {0, 0, 0};
    for (std::size_t k = 0; k < T.nMoving; ++k)
    {
        const std::size_t j = T.moving[k];
        const double wj = w[j];
        const std::array<double, 6>& t = T.xiFlat[j];
        o[0] += wj * t[0]; o[1] += wj * t[1]; o[2] += wj * t[2];
        v[0] += wj * t[3]; v[1] += wj * t[4]; v[2] += wj * t[5];
    }
    return applyTwist(Vector{o[0], o[1], o[2]}, Vector{v[0], v[1], v[2]}, x);
}

template<class Blend>
void blendLoop(const Blend& blend, const BlendTransforms& T, std::span<const double> w, std::span<const Vector> x,
               std::span<const char> select, char selected, std::span<Vector> out)
{
    const std::size_t n = x.size();
    for (std::size_t i = 0; i < n; ++i)
    {
        if (select[i] == selected) out[i] = blend(T, w.data() + i * T.n, x[i]);
    }
}

} // namespace

Vector blendPoint(BlendMethod method, const BlendTransforms& T, std::span<const double> w, const Vector& x)
{
    AQUA_CHECK(w.size() == T.n, "one weight per influence");
    switch (method)
    {
        case BlendMethod::linear: return blendLinear(T, w.data(), x);
        case BlendMethod::dualQuaternion: return blendDualQuaternion(T, w.data(), x);
        case BlendMethod::screw: return blendScrew(T, w.data(), x);
    }
    return x;
}

void blendPoints
(
    BlendMethod method,
    const BlendTransforms& T,
    std::span<const double> w,
    std::span<const Vector> x,
    std::span<const char> select,
    char selected,
    std::span<Vector> out
)
{
    AQUA_CHECK(w.size() == x.size() * T.n && select.size() == x.size() && out.size() == x.size(),
               "nPoints x nInfluences weights, one flag and one output per point");
    switch (method)
    {
        case BlendMethod::linear: blendLoop(blendLinear, T, w, x, select, selected, out); break;
        case BlendMethod::dualQuaternion: blendLoop(blendDualQuaternion, T, w, x, select, selected, out); break;
        case BlendMethod::screw: blendLoop(blendScrew, T, w, x, select, selected, out); break;
    }
}

} // namespace aqua
