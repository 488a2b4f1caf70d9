#pragma once
// The OpenGL 4.5 core API for render/'s sources: glvnd's libOpenGL exports every core entry point, so
// prototypes from glcorearb.h suffice (no loader). Private to render/.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
