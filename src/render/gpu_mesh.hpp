#pragma once
// A Mesh uploaded to the GPU: vertex array, vertex buffer and index buffer.
#include "render/gl_object.hpp"
#include "render/mesh.hpp"

namespace rotviz {

class GpuMesh {
 public:
  GpuMesh();
  explicit GpuMesh(const Mesh& mesh) : GpuMesh() { upload(mesh); }
  /// Replaces the contents (buffers are re-specified, so streaming per frame is fine).
  void upload(const Mesh& mesh);
  /// Draws `count` indices starting at index `first` (all of them by default); returns how
  /// many it drew.
  GLsizei draw(GLsizei first = 0, GLsizei count = -1) const;
  GLsizei index_count() const { return index_count_; }

 private:
  GlVertexArray vao_;
  GlBuffer vertices_;
  GlBuffer indices_;
  GLsizei index_count_ = 0;
};

}  // namespace rotviz
