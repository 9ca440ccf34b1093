// Copyright (c) 2026 The msseg authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef MSSEG_TOOL_OSMESA_LIBRARY_H
#define MSSEG_TOOL_OSMESA_LIBRARY_H

#include <GL/osmesa.h>
// osmesa.h includes GL/gl.h; the gl* entry points come from libOSMesa itself, not libGL (whose
// dispatch would not see the OSMesa context).

namespace msseg_tool {

// Every OSMesa and OpenGL function that `msseg render` calls.
#define MSSEG_OSMESA_FUNCTIONS(X)                                                                  \
  X(OSMesaCreateContextAttribs)                                                                    \
  X(OSMesaMakeCurrent)                                                                             \
  X(OSMesaDestroyContext)                                                                          \
  X(glBindTexture)                                                                                 \
  X(glClear)                                                                                       \
  X(glClearColor)                                                                                  \
  X(glColor3ub)                                                                                    \
  X(glColorPointer)                                                                                \
  X(glDeleteTextures)                                                                              \
  X(glDepthFunc)                                                                                   \
  X(glDisable)                                                                                     \
  X(glDisableClientState)                                                                          \
  X(glDrawArrays)                                                                                  \
  X(glEnable)                                                                                      \
  X(glEnableClientState)                                                                           \
  X(glFinish)                                                                                      \
  X(glGenTextures)                                                                                 \
  X(glGetError)                                                                                    \
  X(glLineWidth)                                                                                   \
  X(glLoadIdentity)                                                                                \
  X(glLoadMatrixd)                                                                                 \
  X(glMatrixMode)                                                                                  \
  X(glOrtho)                                                                                       \
  X(glPixelStorei)                                                                                 \
  X(glPolygonOffset)                                                                               \
  X(glShadeModel)                                                                                  \
  X(glTexCoordPointer)                                                                             \
  X(glTexEnvi)                                                                                     \
  X(glTexImage2D)                                                                                  \
  X(glTexParameteri)                                                                               \
  X(glVertexPointer)                                                                               \
  X(glViewport)

/// libOSMesa's entry points, loaded when first asked for. libOSMesa pulls in llvmpipe's
/// libLLVM, whose loading took 80 ms of every start of the tool: more than segmenting fandisk.
/// So only `msseg render` loads it.
struct Osmesa_library {
#define MSSEG_OSMESA_POINTER(name) decltype(&::name) name = nullptr;
  MSSEG_OSMESA_FUNCTIONS(MSSEG_OSMESA_POINTER)
#undef MSSEG_OSMESA_POINTER
};

/// the loaded library (`libOSMesa.so.8`, Debian 12's, or else `libOSMesa.so`).
/// \throws std::runtime_error naming what is missing
const Osmesa_library &osmesa();

} // namespace msseg_tool

#endif
