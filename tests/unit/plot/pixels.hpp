// Pixel counting for the figure tests that render a PNG and look for a series' colour.
#pragma once

#include <cmath>
#include <cstddef>

#include "capsize/plot/figure.hpp"
#include "capsize/plot/image.hpp"

namespace capsize::plot::testing {

/// Pixels within `tol` of colour c in every channel.
inline std::size_t count_color(const Image& img, Color c, int tol = 24) {
  std::size_t n = 0;
  for (const auto& p : img.pixels) {
    if (std::abs(p.r - c.r * 255.0) <= tol && std::abs(p.g - c.g * 255.0) <= tol && std::abs(p.b - c.b * 255.0) <= tol) ++n;
  }
  return n;
}

}  // namespace capsize::plot::testing
