# Tests that need an OpenGL context (label gl).
