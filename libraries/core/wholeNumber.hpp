// A number read from a file as a count or an index. Casting a double outside int's range to
// int is undefined behaviour, so readers convert through this and report the rest as bad input.
#pragma once

#include <cmath>
#include <limits>
#include <optional>

namespace aqua
{

//- `v` as an int if it is a whole number within int's range; otherwise nothing.
inline std::optional<int> wholeNumberAsInt(double v)
{
    if (!std::isfinite(v) || v != std::floor(v)) return std::nullopt;
    if (v < double(std::numeric_limits<int>::min()) || v > double(std::numeric_limits<int>::max())) return std::nullopt;
    return static_cast<int>(v);
}

} // namespace aqua
