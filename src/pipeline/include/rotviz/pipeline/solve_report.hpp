// What `rotviz solve` reports of an orthogonal transformation: the matrix, det, σ, the axis and
// angle, the quaternion and rotation vector, Euler angles on request, the length ratio and the
// orthogonality error; as JSON keys (17 significant digits) or as aligned text for people.
#pragma once

#include <optional>
#include <ostream>
#include <string>

#include "rotviz/core/euler.hpp"
#include "rotviz/core/orthogonal.hpp"
#include "rotviz/pipeline/resolved_scene.hpp"
#include "rotviz/scene/json_writer.hpp"
#include "rotviz/scene/rotation_spec.hpp"

namespace rotviz {

// The transformation's keys into the object being written.
void writeTransformJson(JsonWriter& json, const Orthogonal& t, double lambda,
                        const std::optional<EulerSequence>& euler);
// The object `rotviz solve --json` prints: the transformation's keys, and for a composition its
// "steps", each factor's keys.
std::string solveJson(const RotationChoice& rotation, const std::optional<EulerSequence>& euler);
// The transformation as lines, each begun with `indent`.
void writeTransformText(std::ostream& out, const Orthogonal& t, double lambda,
                        const std::string& indent, const std::optional<EulerSequence>& euler);
// A vector as the text report writes it: "(x, y, z)", 6 decimals, no −0.
std::string reportTuple(const Eigen::VectorXd& v);
// A factor as the report names it: its spec, or "the rotation taking v_i = … to v_f = …".
std::string describeSpec(const ResolvedRotation& step);

}  // namespace rotviz
