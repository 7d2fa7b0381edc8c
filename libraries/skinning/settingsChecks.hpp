// Small checks shared by the skinning applications' dictionaries.
#pragma once

#include "dictionary.hpp"

#include <string>
#include <vector>

namespace aqua
{

//- A FatalIOError at the first entry of `dict` whose keyword is not in `valid` (listed).
void checkKeywords(const Dictionary& dict, const std::vector<std::string>& valid);

//- dict's `key` (or `deflt`) as a double in [lo, hi]; a FatalIOError at the entry otherwise.
double boundedDouble(const Dictionary& dict, const std::string& key, double deflt, double lo, double hi,
                     const std::string& unit);

} // namespace aqua
