// Trajectory files the field uses: TUM (`t x y z qx qy qz qw`, `#` comments), KITTI (12 numbers,
// row-major 3x4 T_w_c, one pose a line, stamps from a separate times file or the index), EuRoC
// csv (`ns, px, py, pz, qw, qx, qy, qz[, ...]`, extra columns ignored, `#` header). Reading
// validates every line (field count, numbers that parse whole and are finite, KITTI rotation
// orthonormal within 1e-3, quaternion norm 1 within kQuaternionNormTolerance (then normalised),
// positions within kMaxTrajectoryPositionM of the origin, TUM/EuRoC stamps strictly increasing)
// and throws InputError naming the file and line; writing is atomic and keeps full precision.
#pragma once

#include <string>
#include <vector>

#include "furrow/core/enum_names.hpp"
#include "furrow/core/frame.hpp"

namespace furrow::datasets {

/// Quaternions with | |q| - 1 | within this are normalised (files round them to a few digits);
/// beyond it a line is rejected.
inline constexpr double kQuaternionNormTolerance = 1e-3;
/// Largest distance of a position from the origin, m: UTM and ECEF coordinates stay below 2e7.
inline constexpr double kMaxTrajectoryPositionM = 1e8;

enum class TrajectoryFormat { kTum, kKitti, kEuroc };
/// The formats' names in messages and on the command line (--format).
inline constexpr EnumName<TrajectoryFormat> kTrajectoryFormatNames[] = {
    {TrajectoryFormat::kTum, "tum"},
    {TrajectoryFormat::kKitti, "kitti"},
    {TrajectoryFormat::kEuroc, "euroc"}};
std::string FormatName(TrajectoryFormat format);  ///< its name in kTrajectoryFormatNames
/// Detects the format from the first data line: commas -> EuRoC, 12 fields -> KITTI, 8 -> TUM.
/// Throws InputError when the file cannot be read, holds no data line or fits no format.
TrajectoryFormat DetectTrajectoryFormat(const std::string& path);

/// KITTI files carry no stamps: t_s is the line index unless `times_path` is given (then the
/// times file must hold one stamp per pose). A file without any pose is an InputError.
Trajectory ReadTrajectory(const std::string& path, TrajectoryFormat format,
                          const std::string& times_path = "");
Trajectory ReadTrajectoryAuto(const std::string& path, const std::string& times_path = "");
/// Writes atomically: TUM stamps as %.9f, EuRoC stamps as integer nanoseconds, every pose value
/// in the shortest form that reads back exactly. KITTI drops the stamps (see WriteTimes).
void WriteTrajectory(const std::string& path, const Trajectory& trajectory,
                     TrajectoryFormat format);

/// Reads a KITTI/furrow `times.txt` (one number a line, strictly increasing; may be empty).
std::vector<double> ReadTimes(const std::string& path);
/// Writes a `times.txt` (one %.9f stamp a line), atomically.
void WriteTimes(const std::string& path, const std::vector<double>& times);

}  // namespace furrow::datasets
