// The OpenGL core-profile API as the renderer sees it: libOSMesa exports the GL entry points
// directly, so the prototypes are used as declared. Private to rotviz::render.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
