// Floating-point constants the numeric layer shares.
#pragma once

#include <limits>

namespace harmonid::numeric {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kEps = std::numeric_limits<double>::epsilon();

}  // namespace harmonid::numeric
