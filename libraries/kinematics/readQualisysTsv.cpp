#include "readQualisysTsv.hpp"

#include "dictionaryIO.hpp"
#include "error.hpp"
#include "textTable.hpp"
#include "wholeNumber.hpp"

#include <cmath>
#include <limits>

namespace aqua
{

MarkerData readQualisysTsv(const std::filesystem::path& file)
{
    const std::string name = file.string();
    const std::vector<std::string> lines = splitLines(readFileContents(file));
    auto fail = [&](const std::string& reason, int line, const std::string& keyword = {})
    {
        throw FatalIOError(reason, SourceLocation{name, line, line}, keyword);
    };

    MarkerData m;
    m.source = name;
    int nFrames = -1, nMarkersDeclared = -1, namesLine = 0;
    std::size_t row = 0;
    bool haveNames = false;
    for (; row < lines.size(); ++row)
    {
        const std::vector<std::string> f = splitFields(lines[row], '\t');
        const int line = static_cast<int>(row) + 1;
        if (f.empty() || (f.size() == 1 && f[0].empty())) continue;
        const std::string& key = f[0];
        if (!key.empty() && (std::isdigit(static_cast<unsigned char>(key[0])) || key[0] == '-' || key == "Frame")) break;
        if (key == "NO_OF_FRAMES" || key == "FREQUENCY" || key == "NO_OF_MARKERS")
        {
            if (f.size() < 2) fail("No value for " + key, line, key);
            const double v = parseNumber(f[1], name, line, key);
            if (key == "FREQUENCY")
            {
                if (!(v > 0) || !std::isfinite(v)) fail("FREQUENCY must be positive (Hz), not " + f[1], line, key);
                m.rate = v;
            }
            else
            {
                if (v < 0 || v != std::floor(v) || v > std::numeric_limits<int>::max())
                {
                    fail(key + " must be a whole number up to " + std::to_string(std::numeric_limits<int>::max())
                         + ", not " + f[1], line, key);
                }
                (key == "NO_OF_FRAMES" ? nFrames : nMarkersDeclared) = static_cast<int>(v);
            }
        }
        else if (key == "MARKER_NAMES")
        {
            m.labels.assign(f.begin() + 1, f.end());
            while (!m.labels.empty() && m.labels.back().empty()) m.labels.pop_back();
            haveNames = true;
            namesLine = line;
        }
    }
    if (m.rate <= 0) fail("No FREQUENCY line in the header of the Qualisys TSV file", 0, "FREQUENCY");
    if (nFrames < 0) fail("No NO_OF_FRAMES line in the header of the Qualisys TSV file", 0, "NO_OF_FRAMES");
    if (!haveNames) fail("No MARKER_NAMES line in the header of the Qualisys TSV file", 0, "MARKER_NAMES");
    const int nMarkers = m.nMarkers();
    if (nMarkersDeclared >= 0 && nMarkersDeclared != nMarkers)
    {
        fail("NO_OF_MARKERS is " + std::to_string(nMarkersDeclared) + " but MARKER_NAMES lists " + std::to_string(nMarkers),
             namesLine, "MARKER_NAMES");
    }
    if (row < lines.size() && lines[row].rfind("Frame", 0) == 0) ++row;

    m.resize(nFrames, nMarkers);
    int frame = 0;
    for (; row < lines.size(); ++row)
    {
        const int line = static_cast<int>(row) + 1;
        if (lines[row].find_first_not_of(" \t\r") == std::string::npos) continue;
        std::vector<std::string> f = splitFields(lines[row], '\t');
        if (static_cast<int>(f.size()) == 3 * nMarkers + 3 && f.back().empty()) f.pop_back();
        std::size_t first = 0;
        if (static_cast<int>(f.size()) == 3 * nMarkers + 2) first = 2;
        else if (static_cast<int>(f.size()) != 3 * nMarkers)
        {
            fail("A data row has " + std::to_string(f.size()) + " fields; with " + std::to_string(nMarkers)
                 + " markers it should have " + std::to_string(3 * nMarkers) + " (X Y Z each) or "
                 + std::to_string(3 * nMarkers + 2) + " (Frame and Time first)", line);
        }
        if (frame >= nFrames)
        {
            fail("More data rows than NO_OF_FRAMES " + std::to_string(nFrames), line, "NO_OF_FRAMES");
        }
        if (first == 2 && frame == 0)
        {
            const auto firstFrame = wholeNumberAsInt(parseNumber(f[0], name, line, "Frame"));
            if (!firstFrame) fail("Frame must be a whole number, not " + f[0], line, "Frame");
            m.firstFrame = *firstFrame;
        }
        for (int k = 0; k < nMarkers; ++k)
        {
            Vector3d x;
            bool missing = false;
            for (int c = 0; c < 3; ++c)
            {
                const std::string& s = f[first + 3 * static_cast<std::size_t>(k) + static_cast<std::size_t>(c)];
                const std::string column = m.labels[static_cast<std::size_t>(k)] + " " + "XYZ"[c];
                if (s.empty() || s == "NaN" || s == "nan") { missing = true; continue; }
                x[c] = parseNumber(s, name, line, column);
            }
            if (missing || !x.allFinite() || (x.array() == 0).all()) continue;
            m.position(frame, k) = 1e-3 * x;
            m.residual(frame, k) = 0;
        }
        ++frame;
    }
    if (frame != nFrames)
    {
        fail("NO_OF_FRAMES is " + std::to_string(nFrames) + " but the file has " + std::to_string(frame) + " data rows",
             static_cast<int>(lines.size()), "NO_OF_FRAMES");
    }
    return m;
}

} // namespace aqua
