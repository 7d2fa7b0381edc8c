#include "hydroLoadsTable.hpp"

#include "dictionaryIO.hpp"
#include "error.hpp"
#include "textTable.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace aqua
{

namespace fs = std::filesystem;

HydroLoadsTable readHydroLoadsTable(const fs::path& path)
{
    HydroLoadsTable t;
    t.file = path.string();
    const std::vector<std::string> lines = splitLines(readFileContents(path));
    std::vector<std::string> names;
    int headerLine = 0;
    std::vector<int> col;       // force xyz, moment xyz, power: indices into a row
    const std::vector<std::string> wanted{"force.x [N]", "force.y [N]", "force.z [N]", "moment.x [N m]",
                                          "moment.y [N m]", "moment.z [N m]", "power [W]"};
    for (std::size_t l = 0; l < lines.size(); ++l)
    {
        const int lineNo = static_cast<int>(l) + 1;
        const std::string& line = lines[l];
        if (line.find_first_not_of(" \t") == std::string::npos) continue;
        if (line[0] == '#')
        {
            if (t.time.empty()) { names = splitFields(line.substr(1), '\t'); headerLine = lineNo; }
            continue;
        }
        if (col.empty())
        {
            if (names.empty() || names[0] != "time [s]")
            {
                throw FatalIOError("no '#' line naming the columns (time [s] first) before the first row",
                                   SourceLocation{t.file, lineNo, lineNo});
            }
            for (const std::string& w : wanted)
            {
                const auto it = std::find(names.begin(), names.end(), w);
                if (it == names.end())
                {
                    throw FatalIOError("no column \"" + w + "\" (a hydroLoads table has it)",
                                       SourceLocation{t.file, headerLine, headerLine}, w);
                }
                col.push_back(static_cast<int>(it - names.begin()));
            }
        }
        const std::vector<std::string> f = splitFields(line, '\t');
        if (f.size() != names.size())
        {
            throw FatalIOError("row of " + std::to_string(f.size()) + " values, the header names "
                               + std::to_string(names.size()), SourceLocation{t.file, lineNo, lineNo});
        }
        auto num = [&](int c) { return parseNumber(f[std::size_t(c)], t.file, lineNo, std::to_string(c + 1) + " (" + names[std::size_t(c)] + ")"); };
        const double time = num(0);
        if (!t.time.empty() && !(time > t.time.back()))
        {
            throw FatalIOError("time " + f[0] + " does not follow the previous row's (times must increase)",
                               SourceLocation{t.file, lineNo, lineNo}, "time [s]");
        }
        t.time.push_back(time);
        t.force.emplace_back(num(col[0]), num(col[1]), num(col[2]));
        t.moment.emplace_back(num(col[3]), num(col[4]), num(col[5]));
        t.power.push_back(num(col[6]));
    }
    if (t.time.empty()) throw FatalIOError("the table has no rows", SourceLocation{t.file, 0, 0});
    return t;
}

HydroLoadsTable readHydroLoads(const fs::path& dir, const std::string& patch)
{
    std::map<double, fs::path> starts;
    if (fs::is_directory(dir))
    {
        for (const auto& e : fs::directory_iterator(dir))
        {
            const std::string name = e.path().filename().string();
            char* end = nullptr;
            const double t = std::strtod(name.c_str(), &end);
            if (!name.empty() && end == name.c_str() + name.size() && fs::exists(e.path() / (patch + ".dat")))
            {
                starts[t] = e.path() / (patch + ".dat");
            }
        }
    }
    if (starts.empty())
    {
        throw FatalIOError("no hydroLoads table " + patch + ".dat in any start-time folder of " + dir.string()
                           + " (run pisoFoamLike with a hydroLoads function object, or hydroLoads)",
                           SourceLocation{dir.string(), 0, 0}, patch);
    }
    HydroLoadsTable all;
    for (const auto& [start, file] : starts)
    {
        HydroLoadsTable t = readHydroLoadsTable(file);
        all.file = all.file.empty() ? t.file : all.file + ", " + t.file;
        // a later run replaces the rows from its first time on
        std::size_t keep = 0;
        while (keep < all.time.size() && all.time[keep] < t.time.front()) ++keep;
        all.time.resize(keep);
        all.force.resize(keep);
        all.moment.resize(keep);
        all.power.resize(keep);
        all.time.insert(all.time.end(), t.time.begin(), t.time.end());
        all.force.insert(all.force.end(), t.force.begin(), t.force.end());
        all.moment.insert(all.moment.end(), t.moment.begin(), t.moment.end());
        all.power.insert(all.power.end(), t.power.begin(), t.power.end());
    }
    return all;
}

HydroLoadsSample hydroLoadsAt(const HydroLoadsTable& T, double t)
{
    AQUA_CHECK(!T.time.empty(), "a table with rows");
    const double t0 = T.time.front(), t1 = T.time.back();
    const double tol = 1e-9 * std::max(t1 - t0, 1e-300);
    if (!(t >= t0 - tol && t <= t1 + tol))
    {
        throw FatalError("time " + std::to_string(t) + " s is outside the hydroLoads table " + T.file + " ["
                         + std::to_string(t0) + ", " + std::to_string(t1) + "] s");
    }
    t = std::clamp(t, t0, t1);
    std::size_t i1 = static_cast<std::size_t>(std::lower_bound(T.time.begin(), T.time.end(), t) - T.time.begin());
    if (i1 == 0 || T.time[i1] == t)
    {
        return HydroLoadsSample{T.force[i1], T.moment[i1], T.power[i1]};
    }
    const std::size_t i0 = i1 - 1;
    const double u = (t - T.time[i0]) / (T.time[i1] - T.time[i0]);
    return HydroLoadsSample{(1 - u) * T.force[i0] + u * T.force[i1], (1 - u) * T.moment[i0] + u * T.moment[i1],
                            (1 - u) * T.power[i0] + u * T.power[i1]};
}

} // namespace aqua
