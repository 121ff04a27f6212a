#include "ui/render/BarePointDraw.h"

#include <vtk_glew.h>  // VTK's GL loader: the entry points VTK loaded for this context

#include <stdexcept>
#include <string>

namespace ghostlab::ui {
namespace {

GLuint compile(GLenum kind, const char* source) {
  const GLuint s = glCreateShader(kind);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    throw std::runtime_error(std::string("bare point draw: shader does not compile: ") + log);
  }
  return s;
}

GLuint link(const char* vertex, const char* fragment) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex), fs = compile(GL_FRAGMENT_SHADER, fragment);
  const GLuint p = glCreateProgram();
  glAttachShader(p, vs);
  glAttachShader(p, fs);
  glBindAttribLocation(p, 0, "xyz");
  glBindAttribLocation(p, 1, "rgba");
  glLinkProgram(p);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    glDeleteProgram(p);
    throw std::runtime_error("bare point draw: program does not link");
  }
  return p;
}

const char* kGreyVertex = R"(#version 150
in vec3 xyz;
uniform mat4 mvp;
void main() { gl_Position = mvp * vec4(xyz, 1.0); }
)";
const char* kGreyFragment = R"(#version 150
out vec4 colour;
void main() { colour = vec4(0.6, 0.6, 0.6, 1.0); }
)";
const char* kColourVertex = R"(#version 150
in vec3 xyz;
in vec4 rgba;
uniform mat4 mvp;
out vec4 c;
void main() { gl_Position = mvp * vec4(xyz, 1.0); c = rgba; }
)";
const char* kColourFragment = R"(#version 150
in vec4 c;
out vec4 colour;
void main() { colour = c; }
)";

}  // namespace

struct BarePointDraw::Impl {
  std::size_t n = 0;
  GLuint buffers[2] = {0, 0};
  GLuint vao[2] = {0, 0};  // [0]: xyz only, [1]: xyz + rgba
  GLuint programs[2] = {0, 0};
  bool hasColours = false;
};

BarePointDraw::BarePointDraw(const float* xyz, const std::uint8_t* rgba, std::size_t n) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.n = n;
  m.hasColours = rgba != nullptr;
  m.programs[0] = link(kGreyVertex, kGreyFragment);
  m.programs[1] = link(kColourVertex, kColourFragment);
  glGenBuffers(2, m.buffers);
  glBindBuffer(GL_ARRAY_BUFFER, m.buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(12 * n), xyz, GL_STATIC_DRAW);
  if (m.hasColours) {
    glBindBuffer(GL_ARRAY_BUFFER, m.buffers[1]);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(4 * n), rgba, GL_STATIC_DRAW);
  }
  glGenVertexArrays(2, m.vao);
  for (int k = 0; k < 2; ++k) {
    glBindVertexArray(m.vao[k]);
    glBindBuffer(GL_ARRAY_BUFFER, m.buffers[0]);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 12, nullptr);
    if (k == 1 && m.hasColours) {
      glBindBuffer(GL_ARRAY_BUFFER, m.buffers[1]);
      glEnableVertexAttribArray(1);
      glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, 4, nullptr);
    }
  }
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

BarePointDraw::~BarePointDraw() {
  Impl& m = *impl_;
  glDeleteVertexArrays(2, m.vao);
  glDeleteBuffers(2, m.buffers);
  for (GLuint p : m.programs) glDeleteProgram(p);
}

void BarePointDraw::draw(const Eigen::Matrix4f& worldToClip, unsigned framebuffer, int width, int height, bool coloured) {
  Impl& m = *impl_;
  const int k = coloured && m.hasColours ? 1 : 0;
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, width, height);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glPointSize(1.0f);
  glClearColor(0.08f, 0.08f, 0.10f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glUseProgram(m.programs[k]);
  glUniformMatrix4fv(glGetUniformLocation(m.programs[k], "mvp"), 1, GL_FALSE, worldToClip.data());
  glBindVertexArray(m.vao[k]);
  glDrawArrays(GL_POINTS, 0, GLsizei(m.n));
  glBindVertexArray(0);
  glUseProgram(0);
}

std::size_t BarePointDraw::size() const { return impl_->n; }

}  // namespace ghostlab::ui
