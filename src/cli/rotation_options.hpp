// The rotation options shared by `solve`, `render` and `animate` (README.md): one form of
// --axis/--angle, --from/--to, --matrix, --quat, --euler, or repeated --rotation SPECs, plus
// --tol and --orthonormalize for matrices. Nothing given means the default example.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "rotviz/pipeline/resolved_scene.hpp"

namespace rotviz::cli {

class RotationOptions {
 public:
  // Registers the flags on a subcommand; values are read back by resolve() after parsing.
  void addTo(CLI::App& app);

  // The flags as specs (none: no rotation flag given) and matrix options.
  [[nodiscard]] Result<RotationOverrides> overrides() const;
  // `fallback` (a scene file's rotations) is used when no rotation flag was given; the default
  // example when neither is.
  [[nodiscard]] Result<RotationChoice> resolve(
      const std::vector<RotationSpec>& fallback = {}) const;

 private:
  struct Flag {
    const char* key;   // the spec key it fills
    const char* name;  // "--axis"
    std::string value;
    CLI::Option* option = nullptr;
  };
  std::vector<Flag> flags_;
  bool improper_ = false;
  CLI::Option* improperOption_ = nullptr;
  std::vector<std::string> rotations_;
  std::string tol_;
  CLI::Option* tolOption_ = nullptr;
  bool orthonormalize_ = false;
};

}  // namespace rotviz::cli
