#include "range_option.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "capsize/core/error.hpp"

namespace capsize::cli {
namespace {

/// The numbers between the colons; empty when any is not a number.
std::vector<double> split_numbers(const std::string& text) {
  std::vector<double> v;
  std::size_t start = 0;
  try {
    while (start <= text.size()) {
      const std::size_t end = std::min(text.find(':', start), text.size());
      std::size_t used = 0;
      const std::string item = text.substr(start, end - start);
      v.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument("trailing characters");
      start = end + 1;
    }
  } catch (const std::exception&) {
    v.clear();
  }
  return v;
}

}  // namespace

std::array<double, 3> parse_start_end_step(const std::string& option, const std::string& text, const std::string& example) {
  const auto v = split_numbers(text);
  if (v.size() != 3) {
    throw InputError(fmt::format("{}: expected START:END:STEP{}, found '{}'", option, example.empty() ? "" : ", e.g. " + example, text));
  }
  return {v[0], v[1], v[2]};
}

std::vector<double> parse_value_or_range(const std::string& option, const std::string& text) {
  if (text.find(':') == std::string::npos) {
    try {
      std::size_t used = 0;
      const double v = std::stod(text, &used);
      if (used == text.size()) return {v};
    } catch (const std::exception&) {
    }
    throw InputError(fmt::format("{}: expected a number or START:END:STEP, found '{}'", option, text));
  }
  const auto v = split_numbers(text);
  if (v.size() != 3 || !(v[2] > 0.0) || v[1] < v[0]) {
    throw InputError(fmt::format("{}: expected START:END:STEP with END >= START, STEP > 0, found '{}'", option, text));
  }
  std::vector<double> out;
  for (int i = 0; v[0] + i * v[2] <= v[1] + 1e-9 * v[2]; ++i) out.push_back(v[0] + i * v[2]);
  return out;
}

}  // namespace capsize::cli
