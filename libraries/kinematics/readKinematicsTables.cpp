#include "readKinematicsTables.hpp"

#include "dictionaryIO.hpp"
#include "error.hpp"
#include "textTable.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>

namespace aqua
{

namespace
{

//- A table's data: times and one row of values (without the time) per frame.
struct Table
{
    std::string file;
    std::vector<double> time;
    std::vector<std::vector<double>> rows;
    std::vector<int> lines;     // the file's line of each row (1-based)
};

//- Read a table whose columns after "time [s]" must be `columns`.
Table readTable(const std::filesystem::path& path, const std::vector<std::string>& columns)
{
    Table t;
    t.file = path.string();
    if (!std::filesystem::exists(path))
    {
        throw FatalIOError("missing kinematics table " + path.filename().string()
                           + " (written by processKinematics)", SourceLocation{t.file, 0, 0});
    }
    const std::vector<std::string> lines = splitLines(readFileContents(path));
    std::string header;
    int headerLine = 0;
    for (std::size_t l = 0; l < lines.size(); ++l)
    {
        const int lineNo = static_cast<int>(l) + 1;
        const std::string& line = lines[l];
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        if (line[0] == '#')
        {
            if (t.rows.empty()) { header = line; headerLine = lineNo; }
            continue;
        }
        if (headerLine == 0)
        {
            throw FatalIOError("no '#' line naming the columns before the first row",
                               SourceLocation{t.file, lineNo, lineNo});
        }
        if (t.rows.empty())
        {
            // the column names: "# time [s]<TAB>name [unit]..."
            std::vector<std::string> names = splitFields(header.substr(1), '\t');
            std::vector<std::string> expected{"time [s]"};
            expected.insert(expected.end(), columns.begin(), columns.end());
            for (std::size_t c = 0; c < expected.size(); ++c)
            {
                if (c >= names.size() || names[c] != expected[c])
                {
                    throw FatalIOError("column " + std::to_string(c + 1) + " is \""
                                       + (c < names.size() ? names[c] : std::string()) + "\", expected \""
                                       + expected[c] + "\"", SourceLocation{t.file, headerLine, headerLine},
                                       expected[c]);
                }
            }
            if (names.size() != expected.size())
            {
                throw FatalIOError("the header names " + std::to_string(names.size()) + " columns, expected "
                                   + std::to_string(expected.size()), SourceLocation{t.file, headerLine, headerLine});
            }
        }
        const std::vector<std::string> fields = splitFields(line, '\t');
        if (fields.size() != columns.size() + 1)
        {
            throw FatalIOError("row of " + std::to_string(fields.size()) + " values, expected "
                               + std::to_string(columns.size() + 1) + " (time and "
                               + std::to_string(columns.size()) + " columns)", SourceLocation{t.file, lineNo, lineNo});
        }
        const double time = parseNumber(fields[0], t.file, lineNo, "1 (time [s])");
        std::vector<double> row(columns.size());
        for (std::size_t c = 0; c < columns.size(); ++c)
        {
            row[c] = parseNumber(fields[c + 1], t.file, lineNo, std::to_string(c + 2) + " (" + columns[c] + ")");
            if (!std::isfinite(row[c]))
            {
                throw FatalIOError("\"" + fields[c + 1] + "\" is not a finite number (column " + std::to_string(c + 2)
                                   + ")", SourceLocation{t.file, lineNo, lineNo}, columns[c]);
            }
        }
        if (!std::isfinite(time) || (!t.time.empty() && !(time > t.time.back())))
        {
            throw FatalIOError("time " + fields[0] + " does not follow the previous row's (times must increase)",
                               SourceLocation{t.file, lineNo, lineNo}, "time [s]");
        }
        t.time.push_back(time);
        t.rows.push_back(std::move(row));
        t.lines.push_back(lineNo);
    }
    if (t.rows.empty())
    {
        throw FatalIOError("the table has no rows", SourceLocation{t.file, static_cast<int>(lines.size()), 0});
    }
    return t;
}

std::vector<std::string> vectorColumns(const std::string& symbol, const std::string& unit)
{
    std::vector<std::string> c;
    for (const Segment s : allSegments)
    {
        for (const char* k : {"X", "Y", "Z"}) c.push_back(segmentName(s) + "." + symbol + k + " [" + unit + "]");
    }
    return c;
}

Matrix3d rotationOf(const Pose& M) { return M.topLeftCorner<3, 3>(); }
Vector3d originOf(const Pose& M) { return M.topRightCorner<3, 1>(); }

//- Cubic Hermite of values y0, y1 and derivatives d0, d1 on an interval of length h at s in [0, 1].
template<class T>
T hermite(const T& y0, const T& d0, const T& y1, const T& d1, double h, double s)
{
    const double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * y0 + (s3 - 2 * s2 + s) * h * d0 + (-2 * s3 + 3 * s2) * y1 + (s3 - s2) * h * d1;
}

} // namespace

SegmentKinematics readKinematicsTables(const std::filesystem::path& dir)
{
    std::vector<std::string> poseColumns;
    for (const Segment s : allSegments)
    {
        for (int r = 1; r <= 3; ++r)
        {
            for (int c = 1; c <= 3; ++c)
            {
                poseColumns.push_back(segmentName(s) + ".R" + std::to_string(r) + std::to_string(c) + " [-]");
            }
        }
        for (const char* x : {".x [m]", ".y [m]", ".z [m]"}) poseColumns.push_back(segmentName(s) + x);
    }
    const Table poses = readTable(dir / "poses.dat", poseColumns);

    SegmentKinematics K;
    K.time = poses.time;
    for (SegmentMotion& m : K.segments) m.resize(K.nFrames());
    for (std::size_t i = 0; i < K.nFrames(); ++i)
    {
        for (std::size_t s = 0; s < nSegments; ++s)
        {
            const double* v = poses.rows[i].data() + 12 * s;
            Pose& M = K.segments[s].M[i];
            M.setIdentity();
            for (int r = 0; r < 3; ++r)
            {
                for (int c = 0; c < 3; ++c) M(r, c) = v[3 * r + c];
                M(r, 3) = v[9 + r];
            }
            const Matrix3d R = rotationOf(M);
            const double err = (R.transpose() * R - Matrix3d::Identity()).norm();
            if (!(err < 1e-6) || !(R.determinant() > 0))
            {
                throw FatalIOError("the rotation of " + segmentName(allSegments[s]) + " is not a rotation (|R^T R - I| = "
                                   + std::to_string(err) + ", det R = " + std::to_string(R.determinant()) + ")",
                                   SourceLocation{poses.file, poses.lines[i], poses.lines[i]},
                                   segmentName(allSegments[s]) + ".R11 [-]");
            }
        }
    }

    auto vectors = [&](const char* file, const std::string& symbol, const std::string& unit,
                       std::vector<Vector3d> SegmentMotion::*member)
    {
        const Table t = readTable(dir / file, vectorColumns(symbol, unit));
        if (t.time.size() != K.nFrames())
        {
            throw FatalIOError(std::to_string(t.time.size()) + " rows, but poses.dat has "
                               + std::to_string(K.nFrames()), SourceLocation{t.file, t.lines.back(), t.lines.back()});
        }
        for (std::size_t i = 0; i < K.nFrames(); ++i)
        {
            if (std::abs(t.time[i] - K.time[i]) > 1e-9 * std::max(1.0, std::abs(K.time[i])))
            {
                throw FatalIOError("time " + std::to_string(t.time[i]) + " differs from poses.dat's "
                                   + std::to_string(K.time[i]) + " in the same row",
                                   SourceLocation{t.file, t.lines[i], t.lines[i]}, "time [s]");
            }
            for (std::size_t s = 0; s < nSegments; ++s)
            {
                (K.segments[s].*member)[i] = Vector3d(t.rows[i][3 * s], t.rows[i][3 * s + 1], t.rows[i][3 * s + 2]);
            }
        }
    };
    vectors("angularVelocities.dat", "omega", "rad/s", &SegmentMotion::omega);
    vectors("angularAccelerations.dat", "alpha", "rad/s^2", &SegmentMotion::alpha);
    vectors("linearVelocities.dat", "v", "m/s", &SegmentMotion::velocity);
    vectors("linearAccelerations.dat", "a", "m/s^2", &SegmentMotion::acceleration);
    return K;
}

SegmentState segmentState(const SegmentKinematics& K, Segment s, std::size_t i)
{
    const SegmentMotion& m = K[s];
    AQUA_CHECK(i < K.nFrames(), "frame inside the table");
    return SegmentState{m.M[i], m.omega[i], m.alpha[i], m.velocity[i], m.acceleration[i]};
}

Matrix3d nearestRotation(const Matrix3d& A)
{
    const Eigen::JacobiSVD<Matrix3d> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Matrix3d D = Matrix3d::Identity();
    D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
    return svd.matrixU() * D * svd.matrixV().transpose();
}

std::array<SegmentState, nSegments> kinematicsAt(const SegmentKinematics& K, double t)
{
    AQUA_CHECK(K.nFrames() > 0, "a table with frames");
    const double t0 = K.time.front(), t1 = K.time.back();
    const double tol = 1e-9 * std::max(t1 - t0, 1e-300);
    if (!(t >= t0 - tol && t <= t1 + tol))
    {
        throw FatalError("time " + std::to_string(t) + " s is outside the kinematics tables' times ["
                         + std::to_string(t0) + ", " + std::to_string(t1) + "] s");
    }
    t = std::clamp(t, t0, t1);
    // the interval [t_i, t_i+1] holding t
    const std::size_t i1 = static_cast<std::size_t>(std::upper_bound(K.time.begin(), K.time.end(), t) - K.time.begin());
    std::array<SegmentState, nSegments> out;
    if (i1 == 0 || K.time[i1 - 1] == t || i1 == K.nFrames())
    {
        const std::size_t i = (i1 == 0) ? 0 : i1 - 1;
        for (const Segment s : allSegments) out[static_cast<std::size_t>(s)] = segmentState(K, s, i);
        return out;
    }
    const std::size_t i0 = i1 - 1;
    const double h = K.time[i1] - K.time[i0];
    const double u = (t - K.time[i0]) / h;
    for (std::size_t s = 0; s < nSegments; ++s)
    {
        const SegmentMotion& m = K.segments[s];
        SegmentState& o = out[s];
        const Matrix3d R0 = rotationOf(m.M[i0]), R1 = rotationOf(m.M[i1]);
        const Matrix3d R = hermite<Matrix3d>(R0, skew(m.omega[i0]) * R0, R1, skew(m.omega[i1]) * R1, h, u);
        const Vector3d x = hermite<Vector3d>(originOf(m.M[i0]), m.velocity[i0], originOf(m.M[i1]), m.velocity[i1], h, u);
        o.M = makePose(nearestRotation(R), x);
        o.omega = hermite<Vector3d>(m.omega[i0], m.alpha[i0], m.omega[i1], m.alpha[i1], h, u);
        o.velocity = hermite<Vector3d>(m.velocity[i0], m.acceleration[i0], m.velocity[i1], m.acceleration[i1], h, u);
        o.alpha = (1 - u) * m.alpha[i0] + u * m.alpha[i1];
        o.acceleration = (1 - u) * m.acceleration[i0] + u * m.acceleration[i1];
    }
    return out;
}

} // namespace aqua
