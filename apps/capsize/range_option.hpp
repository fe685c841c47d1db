// Parsing of START:END:STEP option values (e.g. `--fr 0.05:0.45:0.01`), shared by the commands
// that sweep a parameter. InputError (exit 2) names the option and the text.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace capsize::cli {

/// "START:END:STEP" -> {START, END, STEP}; InputError unless exactly three numbers. `example`
/// is shown in the message (e.g. "0.05:0.45:0.01").
std::array<double, 3> parse_start_end_step(const std::string& option, const std::string& text, const std::string& example = {});

/// A single number, or START:END:STEP (END >= START, STEP > 0) expanded to START, START + STEP,
/// ... END inclusive.
std::vector<double> parse_value_or_range(const std::string& option, const std::string& text);

}  // namespace capsize::cli
