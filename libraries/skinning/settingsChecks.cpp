#include "settingsChecks.hpp"

#include <algorithm>
#include <sstream>

namespace aqua
{

void checkKeywords(const Dictionary& dict, const std::vector<std::string>& valid)
{
    for (const Entry& e : dict.entries())
    {
        if (e.keyword() == "FoamFile") continue;
        if (std::find(valid.begin(), valid.end(), e.keyword()) == valid.end())
        {
            e.fail("Unknown keyword \"" + e.keyword() + "\"", valid);
        }
    }
}

double boundedDouble(const Dictionary& dict, const std::string& key, double deflt, double lo, double hi,
                     const std::string& unit)
{
    const Entry* e = dict.find(key);
    if (!e) return deflt;
    const double v = e->get<double>();
    if (!(v >= lo && v <= hi))
    {
        std::ostringstream os;
        os << key << " " << v << " is out of range: it must lie in [" << lo << ", " << hi << "] " << unit;
        e->fail(os.str());
    }
    return v;
}

} // namespace aqua
