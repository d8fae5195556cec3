#include "furrow/datasets/trajectory_io.hpp"

#include <cmath>

#include "furrow/core/atomic_file.hpp"
#include "furrow/core/errors.hpp"
#include "furrow/core/excerpt.hpp"
#include "furrow/core/format.hpp"
#include "text.hpp"

namespace furrow::datasets {
namespace {

using detail::LineLocation;
using detail::TextLine;

constexpr double kOrthonormalTolerance = 1e-3;

std::vector<TextLine> ReadPoseLines(const std::string& path) {
  std::vector<TextLine> lines = detail::ReadDataLines(path);
  if (lines.empty()) throw InputError(path, "", "holds no poses (empty or only comments)");
  return lines;
}

std::vector<std::string> FieldsOf(const TextLine& line, char sep, std::size_t min_count,
                                  std::size_t max_count, const std::string& path,
                                  const std::string& format) {
  std::vector<std::string> fields = detail::SplitFields(line.text, sep);
  if (fields.size() < min_count || fields.size() > max_count) {
    const std::string expected = min_count == max_count ? std::to_string(min_count)
                                                        : "at least " + std::to_string(min_count);
    throw InputError(
        path, LineLocation(line.number),
        format + " pose needs " + expected + " fields, got " + std::to_string(fields.size()));
  }
  return fields;
}

std::vector<double> NumbersOf(const std::vector<std::string>& fields, std::size_t first,
                              std::size_t count, const std::string& path, int line) {
  std::vector<double> values;
  for (std::size_t i = first; i < first + count; ++i) {
    values.push_back(detail::ParseNumber(fields[i], path, line, "field " + std::to_string(i + 1)));
  }
  return values;
}

void CheckPosition(const Eigen::Vector3d& t, const std::string& path, int line) {
  const double norm = t.stableNorm();
  if (norm > kMaxTrajectoryPositionM) {
    throw InputError(path, LineLocation(line),
                     "position " + General(norm, 3) + " m from the origin is beyond " +
                         General(kMaxTrajectoryPositionM, 3) + " m");
  }
}

// Files round quaternions to a few digits: within the tolerance of unit norm they are
// normalised, beyond it they are no rotation.
Pose PoseFromQuaternion(double qw, double qx, double qy, double qz, const Eigen::Vector3d& t,
                        const std::string& path, int line) {
  const Eigen::Quaterniond q(qw, qx, qy, qz);
  const double norm = q.coeffs().stableNorm();
  if (!(std::abs(norm - 1.0) <= kQuaternionNormTolerance)) {
    throw InputError(path, LineLocation(line),
                     "quaternion norm " + General(norm, 6) + " is not 1 (tolerance " +
                         General(kQuaternionNormTolerance, 1) + ")");
  }
  CheckPosition(t, path, line);
  return Pose(q, t);
}

Pose PoseFromRows(const std::vector<double>& v, const std::string& path, int line) {
  Matrix34d T;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c)
      T(r, c) = v[static_cast<std::size_t>(4 * r + c)];
  }
  const Eigen::Matrix3d R = T.leftCols<3>();
  const double error = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  // Written so that a NaN (an overflow of huge entries) fails too.
  if (!(error <= kOrthonormalTolerance) || !(R.determinant() > 0.0)) {
    throw InputError(path, LineLocation(line),
                     "rotation block is not orthonormal (|R^T R - I| = " + General(error, 6) +
                         ", det = " + General(R.determinant(), 6) + ")");
  }
  CheckPosition(T.col(3), path, line);
  return Pose(R, T.col(3));
}

void CheckIncreasing(const Trajectory& trajectory, const std::vector<TextLine>& lines,
                     const std::string& path) {
  for (std::size_t i = 1; i < trajectory.size(); ++i) {
    if (!(trajectory[i].t_s > trajectory[i - 1].t_s)) {
      throw InputError(path, LineLocation(lines[i].number),
                       "stamp " + Fixed(trajectory[i].t_s, 9) + " is not after the previous one (" +
                           Fixed(trajectory[i - 1].t_s, 9) + ", " +
                           LineLocation(lines[i - 1].number) + ")");
    }
  }
}

Trajectory ReadTum(const std::string& path) {
  const std::vector<TextLine> lines = ReadPoseLines(path);
  Trajectory trajectory;
  for (const TextLine& line : lines) {
    const auto v = NumbersOf(FieldsOf(line, ' ', 8, 8, path, "TUM"), 0, 8, path, line.number);
    const Eigen::Vector3d t(v[1], v[2], v[3]);
    trajectory.push_back({v[0], PoseFromQuaternion(v[7], v[4], v[5], v[6], t, path, line.number)});
  }
  CheckIncreasing(trajectory, lines, path);
  return trajectory;
}

Trajectory ReadEuroc(const std::string& path) {
  const std::vector<TextLine> lines = ReadPoseLines(path);
  Trajectory trajectory;
  for (const TextLine& line : lines) {
    const auto fields = FieldsOf(line, ',', 8, std::string::npos, path, "EuRoC");
    const double t_s = detail::ParseNanoseconds(fields[0], path, line.number);
    const auto v = NumbersOf(fields, 1, 7, path, line.number);
    const Eigen::Vector3d t(v[0], v[1], v[2]);
    trajectory.push_back({t_s, PoseFromQuaternion(v[3], v[4], v[5], v[6], t, path, line.number)});
  }
  CheckIncreasing(trajectory, lines, path);
  return trajectory;
}

Trajectory ReadKitti(const std::string& path, const std::string& times_path) {
  const std::vector<TextLine> lines = ReadPoseLines(path);
  Trajectory trajectory;
  for (const TextLine& line : lines) {
    const auto v = NumbersOf(FieldsOf(line, ' ', 12, 12, path, "KITTI"), 0, 12, path, line.number);
    trajectory.push_back(
        {static_cast<double>(trajectory.size()), PoseFromRows(v, path, line.number)});
  }
  if (times_path.empty()) return trajectory;
  const std::vector<double> times = ReadTimes(times_path);
  if (times.size() != trajectory.size()) {
    throw InputError(times_path, "",
                     "holds " + std::to_string(times.size()) + " stamps but " + path + " holds " +
                         std::to_string(trajectory.size()) + " poses");
  }
  for (std::size_t i = 0; i < times.size(); ++i)
    trajectory[i].t_s = times[i];
  return trajectory;
}

std::string PoseLine(const StampedPose& sp, TrajectoryFormat format) {
  FURROW_CHECK(sp.pose.IsFinite(), "writing a non-finite pose");
  const Eigen::Vector3d& t = sp.pose.translation();
  const Eigen::Quaterniond& q = sp.pose.quaternion();
  if (format == TrajectoryFormat::kKitti) {
    const Matrix34d T = sp.pose.Matrix34();
    std::string line;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c)
        line += (line.empty() ? "" : " ") + Shortest(T(r, c));
    }
    return line + "\n";
  }
  if (format == TrajectoryFormat::kTum) {
    return Fixed(sp.t_s, 9) + " " + Shortest(t.x()) + " " + Shortest(t.y()) + " " +
           Shortest(t.z()) + " " + Shortest(q.x()) + " " + Shortest(q.y()) + " " + Shortest(q.z()) +
           " " + Shortest(q.w()) + "\n";
  }
  return detail::FormatNanoseconds(sp.t_s) + "," + Shortest(t.x()) + "," + Shortest(t.y()) + "," +
         Shortest(t.z()) + "," + Shortest(q.w()) + "," + Shortest(q.x()) + "," + Shortest(q.y()) +
         "," + Shortest(q.z()) + "\n";
}

}  // namespace

std::string FormatName(TrajectoryFormat format) {
  return NameOf(kTrajectoryFormatNames, format);
}

TrajectoryFormat DetectTrajectoryFormat(const std::string& path) {
  const TextLine first = ReadPoseLines(path).front();
  if (first.text.find(',') != std::string::npos) return TrajectoryFormat::kEuroc;
  const std::size_t n = detail::SplitFields(first.text).size();
  if (n == 12) return TrajectoryFormat::kKitti;
  if (n == 8) return TrajectoryFormat::kTum;
  throw InputError(path, LineLocation(first.number),
                   "cannot tell the trajectory format: " + std::to_string(n) +
                       " fields (TUM has 8, KITTI 12, EuRoC csv uses commas)");
}

Trajectory ReadTrajectory(const std::string& path, TrajectoryFormat format,
                          const std::string& times_path) {
  switch (format) {
    case TrajectoryFormat::kTum:
      return ReadTum(path);
    case TrajectoryFormat::kKitti:
      return ReadKitti(path, times_path);
    case TrajectoryFormat::kEuroc:
      return ReadEuroc(path);
  }
  FURROW_CHECK(false, "unhandled trajectory format");
}

Trajectory ReadTrajectoryAuto(const std::string& path, const std::string& times_path) {
  return ReadTrajectory(path, DetectTrajectoryFormat(path), times_path);
}

void WriteTrajectory(const std::string& path, const Trajectory& trajectory,
                     TrajectoryFormat format) {
  std::string contents;
  if (format == TrajectoryFormat::kTum) contents = "# t_s x y z qx qy qz qw\n";
  if (format == TrajectoryFormat::kEuroc) {
    contents = "#timestamp [ns],p_x [m],p_y [m],p_z [m],q_w [],q_x [],q_y [],q_z []\n";
  }
  for (const StampedPose& sp : trajectory)
    contents += PoseLine(sp, format);
  WriteFileAtomic(path, contents);
}

/// Stamps beyond this many seconds are another unit (epoch nanoseconds are about 1.8e18).
constexpr double kMaxStampS = 1e11;

std::vector<double> ReadTimes(const std::string& path) {
  const std::vector<TextLine> lines = detail::ReadDataLines(path);
  std::vector<double> times;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto fields = detail::SplitFields(lines[i].text);
    if (fields.size() != 1) {
      throw InputError(path, LineLocation(lines[i].number),
                       "expected one stamp, got " + std::to_string(fields.size()) + " fields");
    }
    times.push_back(detail::ParseNumber(fields[0], path, lines[i].number, "stamp"));
    if (std::abs(times[i]) > kMaxStampS) {
      throw InputError(path, LineLocation(lines[i].number),
                       "stamp " + fields[0] + " is not a time in seconds (|t| > 1e11 s, 3000 " +
                           "years; nanoseconds?)");
    }
    if (i > 0 && !(times[i] > times[i - 1])) {
      throw InputError(path, LineLocation(lines[i].number),
                       "stamp " + Excerpt(fields[0]) + " is not after the previous one (" +
                           LineLocation(lines[i - 1].number) + "): stamps must increase");
    }
  }
  return times;
}

void WriteTimes(const std::string& path, const std::vector<double>& times) {
  std::string contents;
  for (double t : times)
    contents += Fixed(t, 9) + "\n";
  WriteFileAtomic(path, contents);
}

}  // namespace furrow::datasets
