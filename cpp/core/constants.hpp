#pragma once
/// \file constants.hpp
/// Mathematical constants used across the core (one definition each).

namespace lieshape {

/// pi to double precision (the nearest double, as M_PI).
inline constexpr double kPi = 3.14159265358979323846;

}  // namespace lieshape
