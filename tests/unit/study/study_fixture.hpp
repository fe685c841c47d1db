// Shared set-up of the study tests (study_test.cpp, analyses_test.cpp): study files written
// into a temporary folder, the bundled ONR tumblehome, and the InputError message of loading.
#pragma once

#include <filesystem>
#include <string>

#include "capsize/core/error.hpp"
#include "capsize/io/atomic_file.hpp"
#include "capsize/study/study.hpp"

namespace capsize::study::testing {

inline const std::string kSourceDir = CAPSIZE_SOURCE_DIR;
inline const std::string kOnrtShip = kSourceDir + "/examples/ships/onrt.yaml";

/// Writes `text` to <temp>/<folder>/<name> (atomically) and returns the path.
inline std::filesystem::path write_temp_file(const std::string& folder, const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / folder / name;
  io::write_file_atomic(path, text);
  return path;
}

/// A study of the bundled ONR tumblehome: "kind: study", "ship: ...", then `body`.
inline std::filesystem::path write_onrt_study(const std::string& folder, const std::string& name, const std::string& body) {
  return write_temp_file(folder, name, "kind: study\nship: " + kOnrtShip + "\n" + body);
}

/// The InputError message of load_study(path); empty when the file loads.
inline std::string load_error(const std::filesystem::path& path) {
  try {
    load_study(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

}  // namespace capsize::study::testing
