// Angle constants, one definition for every module.
#pragma once

namespace furrow {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kRadToDeg = 180.0 / kPi;  ///< degrees per radian
inline constexpr double kDegToRad = kPi / 180.0;  ///< radians per degree

}  // namespace furrow
