#include "readC3d.hpp"

#include "wholeNumber.hpp"

#include "error.hpp"

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

namespace aqua
{

namespace
{

std::vector<unsigned char> readBytes(const std::filesystem::path& file)
{
    std::ifstream is(file, std::ios::binary);
    if (!is)
    {
        throw FatalIOError("Cannot open the C3D file", SourceLocation{file.string()});
    }
    return std::vector<unsigned char>(std::istreambuf_iterator<char>(is), std::istreambuf_iterator<char>());
}

} // namespace

C3dFile readC3d(const std::filesystem::path& file, const C3dReadOptions& options)
{
    const std::string name = file.string();
    const std::vector<unsigned char> bytes = readBytes(file);
    auto fail = [&](const std::string& reason, std::size_t offset, const std::string& keyword = {})
    {
        throw FatalIOError(reason + " (at byte offset " + std::to_string(offset) + ")", SourceLocation{name}, keyword);
    };

    if (bytes.size() < 512) fail("Not a C3D file: " + std::to_string(bytes.size()) + " bytes, shorter than the 512-byte header", 0);
    if (bytes[1] != 0x50)
    {
        std::ostringstream os;
        os << "Not a C3D file: byte 2 is 0x" << std::hex << int(bytes[1]) << ", not 0x50";
        fail(os.str(), 1);
    }
    const int parameterBlock = bytes[0];
    if (parameterBlock < 2) fail("Not a C3D file: the parameter section would start in block " + std::to_string(parameterBlock), 0);

    const C3dParameters params(bytes, static_cast<std::size_t>(parameterBlock - 1) * 512, name);
    const C3dCodec& codec = params.codec();

    C3dFile c3d;
    c3d.processor = params.processor();
    c3d.parameters = params.parameters();
    MarkerData& m = c3d.markers;
    m.source = name;

    auto findParam = [&](const char* group, const char* key) { return params.find(group, key); };
    auto number = [&](const char* group, const char* key, double headerValue, bool asUnsigned = false)
    {
        const C3dParameter* p = findParam(group, key);
        return p ? params.number(*p, asUnsigned) : headerValue;
    };

    // Header words (1-based word w at byte 2(w-1))
    const int headerPoints = codec.uint16(&bytes[2]);
    const int headerAnalog = codec.uint16(&bytes[4]);
    const int headerFirst = codec.uint16(&bytes[6]);
    const int headerLast = codec.uint16(&bytes[8]);
    const double headerScale = codec.float32(&bytes[12]);
    const int headerDataStart = codec.uint16(&bytes[16]);
    const double headerRate = codec.float32(&bytes[20]);

    // A count or block number as an int; a float parameter outside int's range is bad input.
    auto wholeCount = [&](const char* group, const char* key, int headerValue)
    {
        const double v = number(group, key, headerValue, true);
        const auto n = wholeNumberAsInt(v);
        if (!n)
        {
            const C3dParameter* p = findParam(group, key);
            fail(std::string(group) + ":" + key + " must be a whole number, not " + std::to_string(v), p ? p->offset : 0,
                 std::string(group) + ":" + key);
        }
        return *n;
    };
    const int nPoints = wholeCount("POINT", "USED", headerPoints);
    auto rounded = [&](const C3dParameter& p, bool asUnsigned)
    {
        const double v = params.number(p, asUnsigned);
        const auto n = wholeNumberAsInt(std::round(v));
        if (!n) fail(p.fullName() + " must be a whole number, not " + std::to_string(v), p.offset, p.fullName());
        return *n;
    };
    if (nPoints != headerPoints)
    {
        c3d.warnings.push_back("POINT:USED is " + std::to_string(nPoints) + ", the header says "
                               + std::to_string(headerPoints) + " points; POINT:USED is used");
    }
    c3d.scale = number("POINT", "SCALE", headerScale);
    c3d.floatData = c3d.scale < 0;
    m.rate = number("POINT", "RATE", headerRate);
    if (!(m.rate > 0) || !std::isfinite(m.rate))
    {
        const C3dParameter* p = findParam("POINT", "RATE");
        fail("The point rate (POINT:RATE) is " + std::to_string(m.rate) + " Hz; it must be positive",
             p ? p->offset : 20, "POINT:RATE");
    }
    const int dataStartBlock = wholeCount("POINT", "DATA_START", headerDataStart);
    if (dataStartBlock < 2)
    {
        const C3dParameter* p = findParam("POINT", "DATA_START");
        fail("The data section would start in block " + std::to_string(dataStartBlock), p ? p->offset : 16, "POINT:DATA_START");
    }
    c3d.dataStart = static_cast<std::size_t>(dataStartBlock - 1) * 512;

    // Frames
    const int headerFrames = headerLast >= headerFirst ? headerLast - headerFirst + 1 : 0;
    int nFrames = headerFrames;
    m.firstFrame = headerFirst;
    const C3dParameter* actualStart = findParam("TRIAL", "ACTUAL_START_FIELD");
    const C3dParameter* actualEnd = findParam("TRIAL", "ACTUAL_END_FIELD");
    auto field = [](const C3dParameter& p)
    {
        auto word = [&](std::size_t i)
        {
            const auto w = i < p.values.size() ? wholeNumberAsInt(p.values[i]) : std::optional<int>(0);
            return w ? long(*w) & 0xffff : 0L;
        };
        return word(0) + 65536 * word(1);
    };
    if (actualStart && actualEnd && actualStart->type == 2 && actualEnd->type == 2)
    {
        m.firstFrame = static_cast<int>(field(*actualStart));
        nFrames = static_cast<int>(field(*actualEnd) - field(*actualStart) + 1);
    }
    else if (const C3dParameter* longFrames = findParam("POINT", "LONG_FRAMES"))
    {
        nFrames = rounded(*longFrames, false);
    }
    else if (const C3dParameter* frames = findParam("POINT", "FRAMES"))
    {
        nFrames = rounded(*frames, true);
    }
    if (nFrames != headerFrames && headerFrames != 65535)
    {
        c3d.warnings.push_back("The parameters declare " + std::to_string(nFrames) + " frames, the header "
                               + std::to_string(headerFrames) + "; the parameters are used");
    }
    if (nFrames < 0) fail("The file declares " + std::to_string(nFrames) + " frames", 8);
    c3d.nFramesDeclared = nFrames;

    // Analog samples stored after the points of each frame
    c3d.analogSamplesPerFrame = headerAnalog;
    if (const C3dParameter* used = findParam("ANALOG", "USED"))
    {
        c3d.nAnalogChannels = rounded(*used, true);
        c3d.analogRate = number("ANALOG", "RATE", 0);
        if (c3d.nAnalogChannels > 0)
        {
            const double ratio = c3d.analogRate / m.rate;
            const long perChannel = std::isfinite(ratio) && ratio < 1e9 ? std::lround(ratio) : 0;
            if (perChannel < 1 || std::abs(ratio - static_cast<double>(perChannel)) > 1e-6 * ratio
             || double(perChannel) * c3d.nAnalogChannels > double(std::numeric_limits<int>::max()))
            {
                c3d.warnings.push_back("ANALOG:RATE / POINT:RATE = " + std::to_string(ratio)
                                       + " is not a whole number; the header's analog count is used");
            }
            else
            {
                const int count = static_cast<int>(perChannel) * c3d.nAnalogChannels;
                if (count != headerAnalog)
                {
                    c3d.warnings.push_back("The ANALOG parameters give " + std::to_string(count) + " samples per frame, "
                                           "the header " + std::to_string(headerAnalog) + "; the parameters are used");
                }
                c3d.analogSamplesPerFrame = count;
            }
        }
        else
        {
            c3d.analogSamplesPerFrame = 0;
        }
    }

    // Labels
    m.labels.clear();
    for (int k = 1; static_cast<int>(m.labels.size()) < nPoints; ++k)
    {
        const std::string key = k == 1 ? "LABELS" : "LABELS" + std::to_string(k);
        const C3dParameter* p = findParam("POINT", key.c_str());
        if (!p) break;
        for (const std::string& s : p->strings)
        {
            if (static_cast<int>(m.labels.size()) < nPoints) m.labels.push_back(s);
        }
    }
    if (static_cast<int>(m.labels.size()) < nPoints)
    {
        c3d.warnings.push_back("POINT:LABELS names " + std::to_string(m.labels.size()) + " of the " + std::to_string(nPoints)
                               + " points; the others are called point<N>");
        while (static_cast<int>(m.labels.size()) < nPoints) m.labels.push_back("point" + std::to_string(m.labels.size() + 1));
    }

    // Units
    c3d.units = "mm";
    double unit = 1e-3;
    if (const C3dParameter* p = findParam("POINT", "UNITS"); p && !p->strings.empty() && !p->strings.front().empty())
    {
        c3d.units = p->strings.front();
        unit = lengthUnitInMetres(c3d.units);
        if (unit < 0)
        {
            throw FatalIOError("Unknown length unit \"" + c3d.units + "\" in POINT:UNITS (at byte offset "
                               + std::to_string(p->offset) + ")", SourceLocation{name}, "POINT:UNITS", {"mm", "cm", "m"});
        }
    }
    else
    {
        c3d.warnings.push_back("No POINT:UNITS; the coordinates are taken to be in mm");
    }

    // Data
    const std::size_t pointSize = c3d.floatData ? 16 : 8;
    const std::size_t analogSize = c3d.floatData ? 4 : 2;
    c3d.frameSize = static_cast<std::size_t>(nPoints) * pointSize + static_cast<std::size_t>(c3d.analogSamplesPerFrame) * analogSize;
    const std::size_t available = bytes.size() > c3d.dataStart ? bytes.size() - c3d.dataStart : 0;
    const std::size_t needed = static_cast<std::size_t>(nFrames) * c3d.frameSize;
    if (needed > available)
    {
        const std::size_t complete = c3d.frameSize ? available / c3d.frameSize : 0;
        const std::string what = "The file has " + std::to_string(bytes.size()) + " bytes, but its " + std::to_string(nFrames)
            + " frames of " + std::to_string(c3d.frameSize) + " bytes (" + std::to_string(nPoints) + " points, "
            + std::to_string(c3d.analogSamplesPerFrame) + " analog samples, " + (c3d.floatData ? "float" : "integer")
            + ") from byte " + std::to_string(c3d.dataStart) + " need " + std::to_string(c3d.dataStart + needed)
            + "; it holds " + std::to_string(complete) + " complete frames";
        if (!options.allowTruncated)
        {
            fail(what + ". The file is truncated (read it with allowTruncated to use the complete frames)", bytes.size(),
                 "POINT:FRAMES");
        }
        c3d.warnings.push_back(what + "; those are read");
        nFrames = static_cast<int>(complete);
    }

    m.resize(nFrames, nPoints);
    const double scale = std::abs(c3d.scale);
    for (int f = 0; f < nFrames; ++f)
    {
        const unsigned char* frame = &bytes[c3d.dataStart + static_cast<std::size_t>(f) * c3d.frameSize];
        for (int p = 0; p < nPoints; ++p)
        {
            const unsigned char* q = frame + static_cast<std::size_t>(p) * pointSize;
            double x, y, z;
            long word;
            if (c3d.floatData)
            {
                x = codec.float32(q);
                y = codec.float32(q + 4);
                z = codec.float32(q + 8);
                const double w = codec.float32(q + 12);
                if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || !std::isfinite(w)) continue;
                word = std::lround(w);
                if (word < -32768 || word > 32767) word = -1;
            }
            else
            {
                x = codec.int16(q) * c3d.scale;
                y = codec.int16(q + 2) * c3d.scale;
                z = codec.int16(q + 4) * c3d.scale;
                word = codec.int16(q + 6);
            }
            if (word < 0) continue;
            if (x == 0 && y == 0 && z == 0 && word == 0) continue;
            m.position(f, p) = unit * Vector3d(x, y, z);
            m.residual(f, p) = unit * scale * static_cast<double>(word & 0xff);
        }
    }
    return c3d;
}

} // namespace aqua
