#pragma once
// The one way render/ sees OpenGL: the 4.5 core-profile declarations. libOSMesa exports every
// core entry point, so prototypes are linked directly (no loader, no second GL provider).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
