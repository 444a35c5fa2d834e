#include "gpu_mesh.hpp"

namespace rotviz::render {

namespace {

// Uploads the triangles' or edges' indices to `buffer`, bound to the bound vertex array; their
// count.
GLsizei uploadIndices(const Buffer& buffer, const std::vector<std::uint32_t>& indices) {
  gl::BindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffer.id());
  gl::BufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
                 GL_STATIC_DRAW);
  return static_cast<GLsizei>(indices.size());
}

}  // namespace

GpuMesh upload(const std::vector<float>& interleaved, const std::vector<std::uint32_t>& indices,
               const std::vector<std::uint32_t>& edges) {
  GpuMesh mesh;
  mesh.vao = makeVertexArray();
  mesh.vertices = makeBuffer();
  mesh.indices = makeBuffer();
  gl::BindVertexArray(mesh.vao.id());
  gl::BindBuffer(GL_ARRAY_BUFFER, mesh.vertices.id());
  gl::BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)),
                 interleaved.data(), GL_STATIC_DRAW);
  interleavedFloats(mesh.vertices, {3, 3}, 2);  // position, normal
  mesh.indexCount = uploadIndices(mesh.indices, indices);
  if (!edges.empty()) {
    mesh.edgeVao = makeVertexArray();
    mesh.edgeIndices = makeBuffer();
    gl::BindVertexArray(mesh.edgeVao.id());
    interleavedFloats(mesh.vertices, {3, 3}, 1);  // the positions alone
    mesh.edgeCount = uploadIndices(mesh.edgeIndices, edges);
  }
  gl::BindVertexArray(0);
  return mesh;
}

GpuMesh upload(const SurfaceMesh& mesh) {
  return upload(mesh.vertices, mesh.indices, {});
}

GpuMesh upload(const MeshData& data) {
  std::vector<float> interleaved;
  interleaved.reserve(data.positions.size() * 6);
  for (std::size_t i = 0; i < data.positions.size(); ++i) {
    const Eigen::Vector3f& p = data.positions[i];
    const Eigen::Vector3f& n = data.normals[i];
    interleaved.insert(interleaved.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
  }
  return upload(interleaved, data.indices, featureEdges(data, kOutlineCreaseDeg));
}

}  // namespace rotviz::render
