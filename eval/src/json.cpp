#include "furrow/eval/json.hpp"

#include <limits>

namespace furrow::eval {
namespace {

// Statistics as keys prefix + {rmse, mean, median, std, min, max} + suffix; null when empty.
void WriteStats(JsonWriter* json, const ErrorStats& stats, const std::string& prefix = "",
                const std::string& suffix = "") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const bool any = stats.count > 0;
  json->Number(prefix + "rmse" + suffix, any ? stats.rmse : nan);
  json->Number(prefix + "mean" + suffix, any ? stats.mean : nan);
  json->Number(prefix + "median" + suffix, any ? stats.median : nan);
  json->Number(prefix + "std" + suffix, any ? stats.std : nan);
  json->Number(prefix + "min" + suffix, any ? stats.min : nan);
  json->Number(prefix + "max" + suffix, any ? stats.max : nan);
}

void WriteAlignment(JsonWriter* json, const Alignment& alignment) {
  json->String("alignment", AlignmentModeName(alignment.mode));
  json->Number("scale", alignment.scale);
  json->BeginObject("T_ref_est");
  const Eigen::Vector3d& t = alignment.T_ref_est.translation();
  const Eigen::Quaterniond& q = alignment.T_ref_est.quaternion();
  json->NumberArray("t", {t.x(), t.y(), t.z()});
  json->NumberArray("q_xyzw", {q.x(), q.y(), q.z(), q.w()});
  json->EndObject();
}

void WriteRpe(JsonWriter* json, const RpeConfig& config, const RpeResult& rpe) {
  json->BeginObject("rpe");
  json->Number("delta", config.delta);
  json->String("unit", config.unit == RpeUnit::kFrames ? "frames" : "m");
  json->String("pairs", config.all_pairs ? "all" : "consecutive");
  json->Integer("count", static_cast<long long>(rpe.trans.count));
  WriteStats(json, rpe.trans, "trans_");
  WriteStats(json, rpe.rot_deg, "rot_", "_deg");
  json->EndObject();
}

void WriteKitti(JsonWriter* json, const KittiDrift& drift) {
  json->BeginObject("kitti");
  json->Number("t_err_pct", drift.t_err_pct);
  json->Number("r_err_deg_per_100m", drift.r_err_deg_per_100m);
  json->Integer("segments", static_cast<long long>(drift.segments));
  json->BeginArray("per_length");
  for (const KittiLengthDrift& d : drift.per_length) {
    json->BeginObject();
    json->Number("length_m", d.length_m);
    json->Integer("segments", static_cast<long long>(d.segments));
    json->Number("t_err_pct", d.t_err_pct);
    json->Number("r_err_deg_per_100m", d.r_err_deg_per_100m);
    json->EndObject();
  }
  json->EndArray();
  json->EndObject();
}

}  // namespace

void WriteJson(const EvalResult& result, const std::string& name, JsonWriter* out) {
  JsonWriter& json = *out;
  json.BeginObject();
  if (!name.empty()) json.String("estimate", name);
  json.Bool("valid", result.valid);
  if (!result.valid) json.String("reason", result.reason);
  WriteAlignment(&json, result.alignment);
  json.Integer("matched", static_cast<long long>(result.matched));
  json.Integer("ref_dropped", static_cast<long long>(result.ref_dropped));
  json.Integer("est_dropped", static_cast<long long>(result.est_dropped));
  json.BeginObject("ate");
  WriteStats(&json, result.ate);
  json.EndObject();
  json.BeginObject("ate_rot_deg");
  WriteStats(&json, result.ate_rot_deg);
  json.EndObject();
  WriteRpe(&json, result.rpe_config, result.rpe);
  if (result.kitti) WriteKitti(&json, *result.kitti);
  json.Number("length_m", result.ref_length_m);
  json.Number("est_length_m", result.est_length_m);
  json.Number("duration_s", result.duration_s);
  json.EndObject();
}

std::string ToJson(const EvalResult& result, const std::string& name, int indent) {
  JsonWriter json(indent);
  WriteJson(result, name, &json);
  return json.str();
}

}  // namespace furrow::eval
