// Scores of ALGORITHM.md 3.4, written as DBoW2's ScoringObject classes compute them: a merge
// over the two sorted vectors, accumulating over the words both contain.
#include "furrow/vocab/bow.hpp"

#include <cfloat>
#include <cmath>

namespace furrow::vocab {
namespace {

const double kLogEps = std::log(DBL_EPSILON);

/// Calls f(v_i, w_i) for every word present in both vectors, in word order.
template <typename F>
void ForCommon(const BowVector& v, const BowVector& w, F&& f) {
  auto a = v.begin();
  auto b = w.begin();
  while (a != v.end() && b != w.end()) {
    if (a->word == b->word) {
      f(a->weight, b->weight);
      ++a;
      ++b;
    } else if (a->word < b->word) {
      ++a;
    } else {
      ++b;
    }
  }
}

double ScoreKl(const BowVector& v, const BowVector& w) {
  // sum over v's words: v_i ln(v_i / w_i) where w has the word, v_i (ln v_i - ln eps) elsewhere.
  double score = 0.0;
  auto b = w.begin();
  for (const BowEntry& a : v) {
    while (b != w.end() && b->word < a.word)
      ++b;
    if (b != w.end() && b->word == a.word) {
      if (a.weight != 0.0 && b->weight != 0.0) score += a.weight * std::log(a.weight / b->weight);
    } else if (a.weight != 0.0) {
      score += a.weight * (std::log(a.weight) - kLogEps);
    }
  }
  return score;
}

}  // namespace

double Score(const BowVector& v, const BowVector& w, Scoring scoring) {
  double s = 0.0;
  switch (scoring) {
    case Scoring::kL1:  // ||v - w||_1 = 2 + sum over common (|v_i - w_i| - |v_i| - |w_i|)
      ForCommon(v, w,
                [&](double a, double b) { s += std::fabs(a - b) - std::fabs(a) - std::fabs(b); });
      return -s / 2.0;
    case Scoring::kL2:  // ||v - w||_2 = sqrt(2 - 2 v.w); DBoW2 returns 1 - sqrt(1 - v.w)
      ForCommon(v, w, [&](double a, double b) { s += a * b; });
      return s >= 1.0 ? 1.0 : 1.0 - std::sqrt(1.0 - s);
    case Scoring::kChiSquare:
      ForCommon(v, w, [&](double a, double b) {
        if (a + b != 0.0) s += a * b / (a + b);
      });
      return 2.0 * s;
    case Scoring::kKl:
      return ScoreKl(v, w);
    case Scoring::kBhattacharyya:
      ForCommon(v, w, [&](double a, double b) { s += std::sqrt(a * b); });
      return s;
    case Scoring::kDot:
      ForCommon(v, w, [&](double a, double b) { s += a * b; });
      return s;
  }
  return s;
}

Norm NormFor(Scoring scoring) {
  if (scoring == Scoring::kL2) return Norm::kL2;
  if (scoring == Scoring::kDot) return Norm::kNone;
  return Norm::kL1;
}

void Normalize(BowVector& v, Norm norm) {
  double n = 0.0;
  if (norm == Norm::kL1) {
    for (const BowEntry& e : v)
      n += std::fabs(e.weight);
  } else if (norm == Norm::kL2) {
    for (const BowEntry& e : v)
      n += e.weight * e.weight;
    n = std::sqrt(n);
  }
  if (n > 0.0) {
    for (BowEntry& e : v)
      e.weight /= n;
  }
}

std::string ToString(Weighting w) {
  return NameOf(kWeightingNames, w);
}
std::string ToString(Scoring s) {
  return NameOf(kScoringNames, s);
}

}  // namespace furrow::vocab
