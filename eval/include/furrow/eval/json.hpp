// Machine-readable form of an EvalResult, the object `furrow eval --json` prints per estimate:
// alignment, matched, ate {rmse, mean, median, std, min, max} (m), ate_rot_deg, rpe {delta,
// unit, trans_rmse, rot_rmse_deg, ...}, kitti {t_err_pct, r_err_deg_per_100m, segments} when
// segments exist, length_m. Non-finite numbers are written as null.
#pragma once

#include <string>

#include "furrow/core/json.hpp"
#include "furrow/eval/eval.hpp"

namespace furrow::eval {

/// One JSON object, one member per line; `name` (e.g. the estimate's file) is written as key
/// "estimate" when given. `indent` is the number of spaces the object's lines are indented by.
std::string ToJson(const EvalResult& result, const std::string& name = "", int indent = 0);

/// The same object as the next value of `json` (an element of an array, or the document).
void WriteJson(const EvalResult& result, const std::string& name, JsonWriter* json);

}  // namespace furrow::eval
