// libFuzzer target: the rotation spec parser (`--rotation` strings), the value parsers behind
// every flag (numbers, lists, vectors, angles with units) and the resolution of a parsed spec
// into a transformation. Nothing may crash, hang or trip ASan/UBSan; a spec that parses must
// resolve to an error or to an orthogonal matrix.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "rotviz/core/orthogonal.hpp"
#include "rotviz/scene/rotation_spec.hpp"
#include "rotviz/scene/values.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  (void)rotviz::parseNumber(text);
  (void)rotviz::parseNumberList(text, 9);
  (void)rotviz::parseVector3(text);
  (void)rotviz::parseAngleRad(text);
  const rotviz::Result<rotviz::RotationSpec> spec = rotviz::parseRotationSpec(text, "--rotation");
  if (spec) {
    const rotviz::Result<rotviz::Composition> composition = rotviz::resolveComposition({*spec});
    if (composition) {
      const Eigen::Matrix3d& m = composition->result.matrix();
      // A resolved rotation is orthogonal (to the tolerance the matrix form accepts).
      if (!(rotviz::orthogonalityError(m) < 1e-6) || !std::isfinite(m.sum())) {
        std::abort();
      }
    }
  }
  return 0;
}
