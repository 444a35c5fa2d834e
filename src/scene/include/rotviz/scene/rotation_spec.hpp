// Rotation specs: a rotation as a user writes it, before the core decomposes it.
//
// The same grammar serves the command-line flags (--axis 0,0,1 --angle 30deg) and the
// `--rotation` specs of compositions ("axis=0,0,1;angle=30deg"): a set of named fields, each
// remembering where it came from, so that every message names the input. Keys:
//   axis=X,Y,Z angle=A [improper[=true|false]] [sigma=±1]   T(σ, n, θ); A as parseAngleRad
//   from=X,Y,Z to=X,Y,Z [half-turn-axis=X,Y,Z] the rotation taking one direction to the other
//   matrix=a11,a12,…,a33                       row-major, validated against the tolerance
//   quat=W,X,Y,Z                               normalised; zero is an error
//   euler=SEQ:A,B,C                            ZYX intrinsic, xyz extrinsic (SciPy's naming)
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "rotviz/base/result.hpp"
#include "rotviz/core/euler.hpp"
#include "rotviz/core/orthogonal.hpp"

namespace rotviz {

// One field of a spec: key, text value, and the label that names it in messages
// ("--axis", or "--rotation 2 (\"axis=…\"): axis").
struct SpecField {
  std::string key;
  std::string value;
  std::string label;
};

struct AxisAngleForm {
  Eigen::Vector3d axis;
  double angleRad;
  int sigma;
};
struct FromToForm {
  Eigen::Vector3d from;
  Eigen::Vector3d to;
  std::optional<Eigen::Vector3d> halfTurnAxis;
};
struct MatrixForm {
  Eigen::Matrix3d matrix;
};
struct QuaternionForm {
  Eigen::Quaterniond quaternion;
};
struct EulerForm {
  EulerSequence sequence;
  Eigen::Vector3d anglesRad;
};

struct RotationSpec {
  std::variant<AxisAngleForm, FromToForm, MatrixForm, QuaternionForm, EulerForm> form;
  std::string label;  // names the spec as a whole in messages
};

// The keys a spec may use, in the order the help text gives them.
const std::vector<std::string>& rotationSpecKeys();

// Builds a spec from fields; checks each value, unknown keys (with a suggestion), duplicates,
// missing partners (axis without angle) and conflicting forms. `label` names the whole spec.
Result<RotationSpec> specFromFields(const std::vector<SpecField>& fields, const std::string& label);

// Parses "key=value;key=value" (a flag key such as `improper` may stand alone).
Result<RotationSpec> parseRotationSpec(std::string_view text, const std::string& label);

// The default example of rotviz (Tseng's): v_i = (1, −1, 1)/√3 → v_f = (0, 0, −1).
RotationSpec defaultExampleSpec();

// A spec made into a transformation.
struct ResolvedRotation {
  Orthogonal transform;
  double lambda = 1.0;                  // |v_f|/|v_i| for from/to; 1 otherwise
  std::optional<Eigen::Vector3d> from;  // the vectors of a from/to spec, as given
  std::optional<Eigen::Vector3d> to;
  // Facts the user should be told: the half-turn axis chosen for antiparallel vectors, the
  // orthonormalisation of a matrix.
  std::vector<std::string> notes;
  std::string label;
};

Result<ResolvedRotation> resolveRotation(const RotationSpec& spec,
                                         const MatrixOptions& matrixOptions = {});

// A list of rotations applied in order (the first acts first): T = T_k ⋯ T_2 T_1.
struct Composition {
  std::vector<ResolvedRotation> steps;
  Orthogonal result;
  double lambda = 1.0;  // the product of the steps' λ
};

Result<Composition> resolveComposition(const std::vector<RotationSpec>& specs,
                                       const MatrixOptions& matrixOptions = {});

}  // namespace rotviz
