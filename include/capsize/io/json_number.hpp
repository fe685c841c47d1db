// A result number for JSON output: NaN and infinities (a quantity that is not defined for
// this input, e.g. an order of convergence from a divergent grid triplet) become null,
// since JSON has no NaN.
#pragma once

#include <cmath>

#include <nlohmann/json.hpp>

namespace capsize::io {

inline nlohmann::json number_or_null(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

}  // namespace capsize::io
