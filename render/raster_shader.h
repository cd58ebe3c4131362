// Internal to solobench_render (not for other targets): the Rasterizer's one shader program,
// its vertex attribute locations and modes, and the compile step that reports the driver's log.
// Callers include this in place of <GL/osmesa.h>, so every file sees the same GL prototypes.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
// osmesa.h brings GL/gl.h, which brings GL/glext.h with the 3.3 entry points libOSMesa exports

namespace solobench::render::internal {

// location of each vertex attribute; 2–5 the instance's model matrix columns, 6 its colour
enum Attrib : GLuint { kPos = 0, kNormal = 1, kModel0 = 2, kRgba = 6 };

// modes of the one shader program
enum Mode : GLint { kLit = 0, kGround = 1, kFlat = 2 };

// sources of the one program's two stages
extern const char* const kVertexShader;
extern const char* const kFragmentShader;

// Compiles one shader in the current context; throws std::runtime_error with the info log when
// it does not compile.
GLuint CompileShader(GLenum type, const char* source);

}  // namespace solobench::render::internal
