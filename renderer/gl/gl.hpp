#pragma once
// The generated OpenGL 4.5 core loader (glad); include this instead of any system GL header.
#include <glad/gl.h>
