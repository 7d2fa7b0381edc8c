#include "readTrc.hpp"

#include "wholeNumber.hpp"

#include "dictionaryIO.hpp"
#include "error.hpp"
#include "textTable.hpp"

#include <cmath>

namespace aqua
{

MarkerData readTrc(const std::filesystem::path& file)
{
    const std::string name = file.string();
    const std::vector<std::string> lines = splitLines(readFileContents(file));
    auto fail = [&](const std::string& reason, int line, const std::string& keyword = {})
    {
        throw FatalIOError(reason, SourceLocation{name, line, line}, keyword);
    };
    if (lines.size() < 5) fail("An OpenSim TRC file has at least 5 header lines; this one has " + std::to_string(lines.size()) + " lines", 1);
    if (lines[0].rfind("PathFileType", 0) != 0) fail("Not an OpenSim TRC file: the first line does not start with PathFileType", 1);

    const std::vector<std::string> keys = splitFields(lines[1], '\t');
    const std::vector<std::string> values = splitFields(lines[2], '\t');
    auto value = [&](const std::string& key) -> const std::string&
    {
        for (std::size_t i = 0; i < keys.size(); ++i)
        {
            if (keys[i] == key)
            {
                if (i >= values.size() || values[i].empty()) fail("No value for " + key + " on line 3", 3, key);
                return values[i];
            }
        }
        fail("No " + key + " among the keywords of line 2", 2, key);
        return keys[0];     // not reached: fail() throws
    };

    MarkerData m;
    m.source = name;
    m.rate = parseNumber(value("DataRate"), name, 3, "DataRate");
    if (!(m.rate > 0)) fail("DataRate must be positive (Hz), not " + value("DataRate"), 3, "DataRate");
    const double nFramesDeclared = parseNumber(value("NumFrames"), name, 3, "NumFrames");
    const double nMarkersDeclared = parseNumber(value("NumMarkers"), name, 3, "NumMarkers");
    const std::string units = value("Units");
    const double unit = lengthUnitInMetres(units);
    if (unit < 0) throw FatalIOError("Unknown Units \"" + units + "\"", SourceLocation{name, 3, 3}, "Units", {"mm", "cm", "m"});

    // Line 4: Frame# Time name (blank) (blank) name ...
    const std::vector<std::string> header = splitFields(lines[3], '\t');
    if (header.size() < 2 || header[0] != "Frame#" || header[1] != "Time")
    {
        fail("Line 4 of a TRC file starts with Frame# and Time", 4);
    }
    for (std::size_t i = 2; i < header.size(); ++i)
    {
        if (!header[i].empty()) m.labels.push_back(header[i]);
    }
    const int nMarkers = m.nMarkers();
    if (wholeNumberAsInt(nMarkersDeclared) != nMarkers)
    {
        fail("NumMarkers is " + value("NumMarkers") + " but line 4 names " + std::to_string(nMarkers) + " markers", 4, "NumMarkers");
    }

    std::vector<std::vector<std::string>> rows;
    std::vector<int> rowLines;
    for (std::size_t r = 5; r < lines.size(); ++r)
    {
        if (lines[r].find_first_not_of(" \t\r") == std::string::npos) continue;
        rows.push_back(splitFields(lines[r], '\t'));
        rowLines.push_back(static_cast<int>(r) + 1);
    }
    const int nFrames = static_cast<int>(rows.size());
    if (wholeNumberAsInt(nFramesDeclared) != nFrames)
    {
        fail("NumFrames is " + value("NumFrames") + " but the file has " + std::to_string(nFrames) + " data rows", 3, "NumFrames");
    }

    m.resize(nFrames, nMarkers);
    for (int f = 0; f < nFrames; ++f)
    {
        std::vector<std::string>& row = rows[static_cast<std::size_t>(f)];
        const int line = rowLines[static_cast<std::size_t>(f)];
        while (static_cast<int>(row.size()) > 2 + 3 * nMarkers && row.back().empty()) row.pop_back();
        // Trailing missing markers may be left out of a row altogether.
        if (static_cast<int>(row.size()) > 2 + 3 * nMarkers || row.size() < 2)
        {
            fail("A data row has " + std::to_string(row.size()) + " fields; Frame#, Time and X Y Z of "
                 + std::to_string(nMarkers) + " markers are " + std::to_string(2 + 3 * nMarkers), line);
        }
        if (f == 0)
        {
            const auto first = wholeNumberAsInt(parseNumber(row[0], name, line, "Frame#"));
            if (!first) fail("Frame# must be a whole number, not " + row[0], line, "Frame#");
            m.firstFrame = *first;
        }
        for (int k = 0; k < nMarkers; ++k)
        {
            Vector3d x;
            bool missing = false;
            for (int c = 0; c < 3; ++c)
            {
                const std::size_t i = 2 + 3 * static_cast<std::size_t>(k) + static_cast<std::size_t>(c);
                const std::string column = m.labels[static_cast<std::size_t>(k)] + " " + "XYZ"[c];
                if (i >= row.size() || row[i].empty()) { missing = true; continue; }
                x[c] = parseNumber(row[i], name, line, column);
            }
            if (missing || !x.allFinite()) continue;
            m.position(f, k) = unit * x;
            m.residual(f, k) = 0;
        }
    }
    return m;
}

} // namespace aqua
