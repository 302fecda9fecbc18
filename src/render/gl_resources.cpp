#include "render/gl_resources.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "core/file_read.h"

namespace nvh {
namespace {

std::string ReadText(const std::filesystem::path& path) {
  return ReadWholeFile(path, "shader file missing or unreadable");
}

std::string ShaderLog(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(length > 0 ? length : 1), '\0');
  glGetShaderInfoLog(shader, length, nullptr, log.data());
  return log.c_str();
}

std::string ProgramLog(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(length > 0 ? length : 1), '\0');
  glGetProgramInfoLog(program, length, nullptr, log.data());
  return log.c_str();
}

}  // namespace

GLuint CompileShaderFile(const std::filesystem::path& path, GLenum stage) {
  const std::string source = ReadText(path);
  const char* text = source.c_str();
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = ShaderLog(shader);
    glDeleteShader(shader);
    throw InputError(path.string(), "shader does not compile:\n" + log);
  }
  return shader;
}

ShaderProgram::ShaderProgram(const std::filesystem::path& dir, const std::string& vert,
                             const std::string& frag, const std::string& geom) {
  std::vector<GLuint> stages;
  auto release = [&] {
    for (GLuint s : stages) glDeleteShader(s);
  };
  try {
    stages.push_back(CompileShaderFile(dir / vert, GL_VERTEX_SHADER));
    if (!geom.empty()) stages.push_back(CompileShaderFile(dir / geom, GL_GEOMETRY_SHADER));
    stages.push_back(CompileShaderFile(dir / frag, GL_FRAGMENT_SHADER));
  } catch (...) {
    release();
    throw;
  }
  id_ = glCreateProgram();
  for (GLuint s : stages) glAttachShader(id_, s);
  glLinkProgram(id_);
  release();
  GLint ok = GL_FALSE;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = ProgramLog(id_);
    glDeleteProgram(id_);
    id_ = 0;
    throw InputError((dir / vert).string() + " + " + frag, "shader program does not link:\n" + log);
  }
}

ShaderProgram::~ShaderProgram() {
  if (id_ != 0) glDeleteProgram(id_);
}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& o) noexcept {
  if (this != &o) {
    if (id_ != 0) glDeleteProgram(id_);
    id_ = o.id_;
    o.id_ = 0;
  }
  return *this;
}

Framebuffer::Framebuffer(int width, int height) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > kMaxSize || height > kMaxSize) {
    throw InputError("figure size", std::to_string(width) + "x" + std::to_string(height) +
                                        " px; expected 1.." + std::to_string(kMaxSize) +
                                        " in each direction");
  }
  glGenFramebuffers(1, &msaa_fbo_);
  glGenRenderbuffers(1, &msaa_colour_);
  glGenRenderbuffers(1, &msaa_depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, msaa_colour_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, kSamples, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, msaa_depth_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, kSamples, GL_DEPTH_COMPONENT24, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_colour_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth_);
  const GLenum msaa_status = glCheckFramebufferStatus(GL_FRAMEBUFFER);

  glGenFramebuffers(1, &resolve_fbo_);
  glGenRenderbuffers(1, &resolve_colour_);
  glBindRenderbuffer(GL_RENDERBUFFER, resolve_colour_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_colour_);
  const GLenum resolve_status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (msaa_status != GL_FRAMEBUFFER_COMPLETE || resolve_status != GL_FRAMEBUFFER_COMPLETE) {
    Release();
    throw InputError("figure size", "the GL driver refused a " + std::to_string(width) + "x" +
                                        std::to_string(height) + " multisampled framebuffer");
  }
}

Framebuffer::~Framebuffer() {
  Release();
}

void Framebuffer::Release() {
  if (msaa_fbo_ != 0) glDeleteFramebuffers(1, &msaa_fbo_);
  if (resolve_fbo_ != 0) glDeleteFramebuffers(1, &resolve_fbo_);
  if (msaa_colour_ != 0) glDeleteRenderbuffers(1, &msaa_colour_);
  if (msaa_depth_ != 0) glDeleteRenderbuffers(1, &msaa_depth_);
  if (resolve_colour_ != 0) glDeleteRenderbuffers(1, &resolve_colour_);
  msaa_fbo_ = resolve_fbo_ = msaa_colour_ = msaa_depth_ = resolve_colour_ = 0;
}

void Framebuffer::Bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
  glViewport(0, 0, width_, height_);
}

Image Framebuffer::Resolve() const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  Image bottom_up(width_, height_);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.rgba.data());
  // GL's first row is the bottom one; Image's is the top one.
  Image image(width_, height_);
  const size_t row = static_cast<size_t>(width_) * 4;
  for (int y = 0; y < height_; ++y) {
    std::copy_n(bottom_up.rgba.begin() + static_cast<std::ptrdiff_t>((height_ - 1 - y) * row), row,
                image.rgba.begin() + static_cast<std::ptrdiff_t>(y * row));
  }
  return image;
}

VertexBatch::VertexBatch(const std::vector<int>& layout) {
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  for (int n : layout) stride_floats_ += n;
  int offset = 0;
  for (size_t i = 0; i < layout.size(); ++i) {
    glEnableVertexAttribArray(static_cast<GLuint>(i));
    glVertexAttribPointer(
        static_cast<GLuint>(i), layout[i], GL_FLOAT, GL_FALSE,
        stride_floats_ * static_cast<GLsizei>(sizeof(float)),
        reinterpret_cast<const void*>(static_cast<size_t>(offset) * sizeof(float)));
    offset += layout[i];
  }
  glBindVertexArray(0);
}

VertexBatch::~VertexBatch() {
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
}

void VertexBatch::Upload(const std::vector<float>& data) {
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(),
               GL_STREAM_DRAW);
  count_ = static_cast<GLsizei>(data.size() / static_cast<size_t>(stride_floats_));
}

void VertexBatch::Draw(GLenum mode) const {
  if (count_ == 0) return;
  glBindVertexArray(vao_);
  glDrawArrays(mode, 0, count_);
  glBindVertexArray(0);
}

}  // namespace nvh
