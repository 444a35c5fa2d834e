// A surface uploaded to the GPU: its vertex array (positions and normals), its triangles, and
// for meshes the feature edges drawn as outlines. Private to rotviz::render.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "geometry.hpp"
#include "gl_objects.hpp"
#include "rotviz/scene/mesh.hpp"

namespace rotviz::render {

struct GpuMesh {
  VertexArray vao;
  Buffer vertices;
  Buffer indices;
  GLsizei indexCount = 0;
  VertexArray edgeVao;
  Buffer edgeIndices;
  GLsizei edgeCount = 0;
};

// Interleaved position and normal (6 floats a vertex), triangles, and edges (index pairs).
GpuMesh upload(const std::vector<float>& interleaved, const std::vector<std::uint32_t>& indices,
               const std::vector<std::uint32_t>& edges);
// A generated surface, without edges.
GpuMesh upload(const SurfaceMesh& mesh);
// A loaded mesh, with its feature edges (faces meeting at more than 30 degrees, and boundaries).
GpuMesh upload(const MeshData& data);

// GL takes offsets into a bound buffer as pointers.
inline const void* bufferOffset(std::size_t bytes) {
  return reinterpret_cast<const void*>(bytes);  // NOLINT(performance-no-int-to-ptr)
}

// The bound vertex array's attributes 0, 1, … read from `buffer` as interleaved floats, of
// `sizes` components each; the first `enabled` of them are enabled.
inline void interleavedFloats(const Buffer& buffer, std::initializer_list<GLint> sizes,
                              std::size_t enabled) {
  GLint stride = 0;
  for (const GLint size : sizes) {
    stride += size;
  }
  gl::BindBuffer(GL_ARRAY_BUFFER, buffer.id());
  GLuint index = 0;
  std::size_t offset = 0;
  for (const GLint size : sizes) {
    if (index < enabled) {
      gl::EnableVertexAttribArray(index);
      gl::VertexAttribPointer(index, size, GL_FLOAT, GL_FALSE,
                              static_cast<GLsizei>(stride * sizeof(float)), bufferOffset(offset));
    }
    offset += static_cast<std::size_t>(size) * sizeof(float);
    ++index;
  }
}

}  // namespace rotviz::render
