#include "solve_command.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>

#include "command.hpp"
#include "rotation_options.hpp"
#include "rotviz/core/euler.hpp"
#include "rotviz/pipeline/solve_report.hpp"
#include "rotviz/pipeline/terminal.hpp"
#include "rotviz/scene/json_writer.hpp"
#include "rotviz/scene/values.hpp"

namespace rotviz::cli {
namespace {

struct SolveOptions {
  RotationOptions rotation;
  bool json = false;
  std::string eulerOut;
  CLI::Option* eulerOutOption = nullptr;
};

int runSolve(const SolveOptions& options) {
  std::optional<EulerSequence> euler;
  if (options.eulerOutOption->count() > 0) {
    Result<EulerSequence> sequence = parseEulerSequence(options.eulerOut);
    if (!sequence) {
      return fail(withContext("--euler-out", sequence.error()));
    }
    euler = *sequence;
  }
  Result<RotationChoice> resolved = options.rotation.resolve();
  if (!resolved) {
    return fail(resolved.error());
  }
  const Composition& composition = resolved->composition;
  for (const ResolvedRotation& step : composition.steps) {
    for (const std::string& note : step.notes) {
      // Notes go to stderr with --json, so that stdout stays one JSON object.
      if (options.json) {
        std::cerr << "rotviz: note: " << terminalSafe(step.label + ": " + note) << "\n";
      }
    }
  }
  if (options.json) {
    std::cout << solveJson(*resolved, euler) << "\n";
    return 0;
  }

  std::ostringstream out;
  if (resolved->isDefaultExample) {
    out << "Tseng's example: the rotation taking v_i = (1, -1, 1)/sqrt(3) to v_f = (0, 0, -1)\n";
  }
  if (resolved->isComposition) {
    out << "Composition of " << composition.steps.size()
        << " transformations, the first given acting first: T = T" << composition.steps.size()
        << (composition.steps.size() > 2 ? " ... T2 T1" : " T1") << "\n";
    for (std::size_t i = 0; i < composition.steps.size(); ++i) {
      const ResolvedRotation& step = composition.steps[i];
      out << "\nStep " << i + 1 << ": " << describeSpec(step) << "\n\n";
      for (const std::string& note : step.notes) {
        out << "  note: " << note << "\n\n";
      }
      writeTransformText(out, step.transform, step.lambda, "  ", euler);
    }
    out << "\nResult T = T" << composition.steps.size() << " ... T1:\n\n";
    writeTransformText(out, composition.result, composition.lambda, "  ", euler);
  } else {
    const ResolvedRotation& step = composition.steps.front();
    if (step.from && step.to) {
      out << "  v_i = " << reportTuple(*step.from) << "\n  v_f = " << reportTuple(*step.to)
          << "\n\n";
    }
    for (const std::string& note : step.notes) {
      out << "  note: " << note << "\n\n";
    }
    writeTransformText(out, composition.result, composition.lambda, "  ", euler);
    if (step.from) {
      const Eigen::Vector3d image = composition.result.apply(step.from->normalized());
      out << "  "
          << "check: T v_i/|v_i|" << std::string(6, ' ') << reportTuple(image) << "\n";
    }
  }
  std::cout << out.str();
  return 0;
}

// solve's options, on its subcommand and into its flags.
void addSolveFlags(CLI::App& solve, SolveOptions& options) {
  options.rotation.addTo(solve);
  solve.add_flag("--json", options.json,
                 "print one JSON object: matrix, det, sigma, axis, angle_rad, angle_deg, "
                 "quaternion, scale, orthogonality_error (and steps for --rotation; euler with "
                 "--euler-out)");
  options.eulerOutOption =
      solve
          .add_option("--euler-out", options.eulerOut,
                      "also print the Euler angles in sequence SEQ (ZYX intrinsic, xyz extrinsic)")
          ->type_name("SEQ");
}

}  // namespace

std::function<int()> addSolveCommand(CLI::App& app) {
  return addCommand<SolveOptions>(
      app, "solve",
      "Print the decomposition of a rotation: matrix, det, sigma, axis, angle, "
      "quaternion, lambda (default: Tseng's v_i -> v_f example)",
      addSolveFlags, runSolve);
}

}  // namespace rotviz::cli
