#include "syntheticC3d.hpp"

#include "dictionaryIO.hpp"
#include "error.hpp"
#include "writeC3d.hpp"

#include <algorithm>
#include <ostream>
#include <sstream>

namespace aqua
{

std::vector<MarkerGap> parseGaps(const std::string& spec, const std::string& option)
{
    static const std::vector<std::string> names{"IJ", "PX", "C7", "T8", "GH", "EL", "EM", "US", "RS", "M3"};
    std::vector<MarkerGap> gaps;
    std::stringstream all(spec);
    std::string item;
    while (std::getline(all, item, ','))
    {
        if (item.empty()) continue;
        std::stringstream one(item);
        std::string name, first, count;
        std::getline(one, name, ':');
        std::getline(one, first, ':');
        std::getline(one, count, ':');
        if (std::find(names.begin(), names.end(), name) == names.end())
        {
            throw FatalIOError("Unknown landmark \"" + name + "\" in the gap \"" + item + "\"", {"command line", 0, 0}, option, names);
        }
        try
        {
            std::size_t u = 0, v = 0;
            const int f = std::stoi(first, &u), n = std::stoi(count, &v);
            if (u != first.size() || v != count.size() || f < 0 || n <= 0) throw std::invalid_argument(item);
            gaps.push_back({name, f, n});
        }
        catch (const std::logic_error&)
        {
            throw FatalIOError("A gap is landmark:firstFrame:nFrames with firstFrame >= 0 and nFrames > 0, found \"" + item + "\"",
                               {"command line", 0, 0}, option);
        }
    }
    return gaps;
}

void writeSyntheticC3d(const KinematicsSettings& settings, const SyntheticC3dRequest& request, std::ostream& log)
{
    if (settings.source != "scaption" && settings.source != "sculling")
    {
        throw FatalIOError("-writeSyntheticC3d needs an analytic source, found \"" + settings.source + "\"",
                           {settings.dictFile, 0, 0}, "source", {"scaption", "sculling"});
    }
    if (!(request.noise >= 0)) throw FatalIOError("The noise must be 0 or more (m)", {"command line", 0, 0}, "noise");
    SyntheticMarkerOptions o;
    o.noise = request.noise;
    o.gaps = parseGaps(request.gaps, "gaps");
    std::function<std::array<Pose, nSegments>(double)> poses;
    if (settings.source == "scaption")
    {
        const ScaptionMotion motion(settings.skeleton, settings.scaption);
        poses = [motion](double t) { return motion.poses(t); };
        o.rate = settings.scaptionRate;
        o.duration = settings.scaptionDuration;
    }
    else
    {
        const ScullingMotion motion(settings.skeleton, settings.sculling);
        poses = [motion](double t) { return motion.poses(t); };
        o.rate = settings.scullingRate;
        o.duration = settings.scullingDuration;
    }
    const bool measured = !request.landmarks.empty() && std::filesystem::exists(request.landmarks);
    const Landmarks rest = measured ? frameLandmarks(readLandmarks(readDictionary(request.landmarks)))
                                    : syntheticLandmarks(settings.skeleton);
    log << "Markers placed at " << (measured ? "the landmarks of " + request.landmarks.string()
                                             : std::string("landmarks built on the skeleton's rest frames (no constant/landmarks)"))
        << '\n';
    const MarkerData markers = synthesizeMarkers(poses, restPoses(settings.skeleton), rest, o);
    for (const MarkerGap& g : o.gaps)
    {
        if (g.firstFrame + g.nFrames > markers.nFrames())
        {
            throw FatalIOError("The gap " + g.landmark + ":" + std::to_string(g.firstFrame) + ":" + std::to_string(g.nFrames)
                               + " ends after the last frame " + std::to_string(markers.nFrames() - 1), {"command line", 0, 0}, "gaps");
        }
    }
    writeC3d(request.file, markers);
    log << "Wrote " << markers.nFrames() << " frames of " << markers.nMarkers() << " synthetic markers at " << o.rate
        << " Hz (" << settings.source << ", noise " << o.noise << " m, " << o.gaps.size() << " gaps) to "
        << request.file.string() << '\n';
}

} // namespace aqua
