// Move-only owners of GL objects: each buffer, vertex array, texture, renderbuffer, framebuffer
// and program has exactly one owner, which deletes it; a moved-from owner is empty (id 0).
// Private to rotviz::render.
#pragma once

#include <utility>

#include "gl.hpp"

namespace rotviz::render {

template <void (*Delete)(GLuint)>
class GlObject {
 public:
  GlObject() = default;
  explicit GlObject(GLuint id) : id_(id) {}
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;
  GlObject(GlObject&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
  GlObject& operator=(GlObject&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, 0);
    }
    return *this;
  }
  ~GlObject() { reset(); }

  [[nodiscard]] GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }
  void reset() {
    if (id_ != 0) {
      Delete(id_);
      id_ = 0;
    }
  }

 private:
  GLuint id_ = 0;
};

namespace detail {
inline void deleteBuffer(GLuint id) {
  gl::DeleteBuffers(1, &id);
}
inline void deleteVertexArray(GLuint id) {
  gl::DeleteVertexArrays(1, &id);
}
inline void deleteTexture(GLuint id) {
  gl::DeleteTextures(1, &id);
}
inline void deleteRenderbuffer(GLuint id) {
  gl::DeleteRenderbuffers(1, &id);
}
inline void deleteFramebuffer(GLuint id) {
  gl::DeleteFramebuffers(1, &id);
}
inline void deleteProgram(GLuint id) {
  gl::DeleteProgram(id);
}
inline void deleteShader(GLuint id) {
  gl::DeleteShader(id);
}
}  // namespace detail

using Buffer = GlObject<detail::deleteBuffer>;
using VertexArray = GlObject<detail::deleteVertexArray>;
using Texture = GlObject<detail::deleteTexture>;
using Renderbuffer = GlObject<detail::deleteRenderbuffer>;
using Framebuffer = GlObject<detail::deleteFramebuffer>;
using Program = GlObject<detail::deleteProgram>;
using Shader = GlObject<detail::deleteShader>;

// A new object of `Object`'s kind, named by its glGen* function.
template <typename Object>
Object generated(void (*gen)(GLsizei, GLuint*)) {
  GLuint id = 0;
  gen(1, &id);
  return Object(id);
}
inline Buffer makeBuffer() {
  return generated<Buffer>(gl::GenBuffers);
}
inline VertexArray makeVertexArray() {
  return generated<VertexArray>(gl::GenVertexArrays);
}
inline Texture makeTexture() {
  return generated<Texture>(gl::GenTextures);
}
inline Renderbuffer makeRenderbuffer() {
  return generated<Renderbuffer>(gl::GenRenderbuffers);
}
inline Framebuffer makeFramebuffer() {
  return generated<Framebuffer>(gl::GenFramebuffers);
}

}  // namespace rotviz::render
