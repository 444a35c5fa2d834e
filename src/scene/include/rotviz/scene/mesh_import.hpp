// The child-process import behind loadMesh (MeshImport::ChildProcess): assimp runs in a
// forked child, which sends its result back through a pipe as a "mesh reply". Exposed for
// the tests of each way the child can end and for the fuzz target of the reply decoder.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "rotviz/base/result.hpp"
#include "rotviz/scene/mesh.hpp"

namespace rotviz {

using MeshResult = Result<std::shared_ptr<const MeshData>>;

// Runs `import` in a forked child under the limits' time and memory, and returns what it
// sent back. Errors name `name`: the child was killed by a signal (a crash in assimp), ran
// past maxImportSeconds, ran out of maxImportMemoryBytes, exited without a reply, or sent a
// reply that does not decode. The child's stdout and stderr go to /dev/null (assimp's and a
// sanitizer's reports would break rotviz's one-line messages) unless limits.importOutput.
MeshResult importInChildProcess(const std::function<MeshResult()>& import, const std::string& name,
                                const MeshLimits& limits);

// The reply, in the host's byte order (the same program on both ends):
//   "RVMESH1\n", then 'E', u32 length, the message
//               or   'M', u64 vertex count V, u64 index count I,
//                     f32 positions[3V], f32 normals[3V], u32 indices[I]
// writeMeshReply hands it to `sink` in pieces (false from the sink stops it and returns false);
// encodeMeshReply collects it in a string.
bool writeMeshReply(const MeshResult& result,
                    const std::function<bool(const void*, std::size_t)>& sink);
std::string encodeMeshReply(const MeshResult& result);

// Decodes a reply and checks what loadMesh promises (triangles within the limit, indices in
// range, finite positions and normals); anything else is an error naming `name`.
MeshResult decodeMeshReply(std::string_view reply, const std::string& name,
                           const MeshLimits& limits);

// The largest reply a mesh within the limits can have (3 vertices per triangle at most).
std::size_t maxMeshReplyBytes(const MeshLimits& limits);

}  // namespace rotviz
