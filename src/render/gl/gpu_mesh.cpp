#include "gpu_mesh.hpp"

namespace rotviz::render {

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
  gl::EnableVertexAttribArray(0);
  gl::VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  gl::EnableVertexAttribArray(1);
  gl::VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                          bufferOffset(3 * sizeof(float)));
  gl::BindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.indices.id());
  gl::BufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
                 GL_STATIC_DRAW);
  mesh.indexCount = static_cast<GLsizei>(indices.size());
  if (!edges.empty()) {
    mesh.edgeVao = makeVertexArray();
    mesh.edgeIndices = makeBuffer();
    gl::BindVertexArray(mesh.edgeVao.id());
    gl::BindBuffer(GL_ARRAY_BUFFER, mesh.vertices.id());
    gl::EnableVertexAttribArray(0);
    gl::VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    gl::BindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.edgeIndices.id());
    gl::BufferData(GL_ELEMENT_ARRAY_BUFFER,
                   static_cast<GLsizeiptr>(edges.size() * sizeof(std::uint32_t)), edges.data(),
                   GL_STATIC_DRAW);
    mesh.edgeCount = static_cast<GLsizei>(edges.size());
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
