// Closed, outward-oriented test shapes with volumes known in closed form, and writers of the
// file formats other tools produce (by hand here, not with AquaID's own writer).
#pragma once

#include "triSurface.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

namespace aqua::test
{

//- Cylinder of radius r (m) along +Y from y0 to y1, n sides, m rings along its length; the
//  caps are fans about their centres.
inline TriSurface cylinder(double r, double y0, double y1, int n, int m = 1)
{
    TriSurface s;
    for (int j = 0; j <= m; ++j)
    {
        const double y = y0 + (y1 - y0) * j / m;
        for (int i = 0; i < n; ++i)
        {
            const double a = 2 * std::numbers::pi * i / n;
            s.points.push_back({r * std::cos(a), y, r * std::sin(a)});
        }
    }
    const label bottom = label(s.points.size());
    s.points.push_back({0, y0, 0});
    const label top = label(s.points.size());
    s.points.push_back({0, y1, 0});
    for (int j = 0; j < m; ++j)
    {
        for (int i = 0; i < n; ++i)
        {
            const label a = j * n + i, b = j * n + (i + 1) % n, c = a + n, d = b + n;
            // Outward: the side's normal points away from the axis.
            s.triangles.push_back({a, c, b});
            s.triangles.push_back({b, c, d});
        }
    }
    for (int i = 0; i < n; ++i)
    {
        s.triangles.push_back({bottom, i, (i + 1) % n});
        s.triangles.push_back({top, m * n + (i + 1) % n, m * n + i});
    }
    return s;
}

//- UV sphere of radius r about c, nu segments of longitude, nv of latitude.
inline TriSurface sphere(double r, const Vector& c, int nu, int nv)
{
    TriSurface s;
    s.points.push_back(c + Vector{0, r, 0});
    for (int j = 1; j < nv; ++j)
    {
        const double t = std::numbers::pi * j / nv;
        for (int i = 0; i < nu; ++i)
        {
            const double p = 2 * std::numbers::pi * i / nu;
            s.points.push_back(c + r * Vector{std::sin(t) * std::cos(p), std::cos(t), std::sin(t) * std::sin(p)});
        }
    }
    s.points.push_back(c + Vector{0, -r, 0});
    const label south = label(s.points.size() - 1);
    auto ring = [&](int j, int i) { return label(1 + (j - 1) * nu + (i % nu)); };
    for (int i = 0; i < nu; ++i) s.triangles.push_back({0, ring(1, i + 1), ring(1, i)});
    for (int j = 1; j < nv - 1; ++j)
    {
        for (int i = 0; i < nu; ++i)
        {
            s.triangles.push_back({ring(j, i), ring(j, i + 1), ring(j + 1, i)});
            s.triangles.push_back({ring(j, i + 1), ring(j + 1, i + 1), ring(j + 1, i)});
        }
    }
    for (int i = 0; i < nu; ++i) s.triangles.push_back({south, ring(nv - 1, i), ring(nv - 1, i + 1)});
    return s;
}

//- Exact volume of the inscribed polygonal cylinder (n sides).
inline double polygonalCylinderVolume(double r, double length, int n)
{
    return 0.5 * n * r * r * std::sin(2 * std::numbers::pi / n) * length;
}

inline void writeAsciiStl(const std::filesystem::path& file, const TriSurface& s, double unitsPerMetre)
{
    std::ofstream os(file);
    os.precision(10);
    os << "solid scan\n";
    for (const auto& t : s.triangles)
    {
        os << " facet normal 0 0 0\n  outer loop\n";
        for (label p : t)
        {
            const Vector x = unitsPerMetre * s.points[p];
            os << "   vertex " << x.x << ' ' << x.y << ' ' << x.z << '\n';
        }
        os << "  endloop\n endfacet\n";
    }
    os << "endsolid scan\n";
}

inline void writeBinaryStl(const std::filesystem::path& file, const TriSurface& s, double unitsPerMetre)
{
    std::ofstream os(file, std::ios::binary);
    char header[80] = "binary STL written by a test";
    os.write(header, 80);
    const std::uint32_t n = std::uint32_t(s.triangles.size());
    os.write(reinterpret_cast<const char*>(&n), 4);
    for (const auto& t : s.triangles)
    {
        float v[12] = {0, 0, 0};
        for (int k = 0; k < 3; ++k)
        {
            const Vector x = unitsPerMetre * s.points[t[k]];
            v[3 + 3 * k] = float(x.x); v[4 + 3 * k] = float(x.y); v[5 + 3 * k] = float(x.z);
        }
        os.write(reinterpret_cast<const char*>(v), 48);
        const char attr[2] = {0, 0};
        os.write(attr, 2);
    }
}

inline void writeObj(const std::filesystem::path& file, const TriSurface& s, double unitsPerMetre)
{
    std::ofstream os(file);
    os.precision(12);
    os << "# OBJ written by a test\n";
    for (const Vector& p : s.points) os << "v " << unitsPerMetre * p.x << ' ' << unitsPerMetre * p.y << ' ' << unitsPerMetre * p.z << '\n';
    for (const auto& t : s.triangles) os << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
}

inline void writePly(const std::filesystem::path& file, const TriSurface& s, double unitsPerMetre)
{
    std::ofstream os(file);
    os.precision(12);
    os << "ply\nformat ascii 1.0\nelement vertex " << s.points.size()
       << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << s.triangles.size()
       << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const Vector& p : s.points) os << unitsPerMetre * p.x << ' ' << unitsPerMetre * p.y << ' ' << unitsPerMetre * p.z << '\n';
    for (const auto& t : s.triangles) os << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
}

} // namespace aqua::test
