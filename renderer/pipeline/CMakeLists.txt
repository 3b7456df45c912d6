# The frame loop (G-buffer once per frame, every method, outlines) and the render verb's work.
target_sources(percept_render PRIVATE frame_renderer.cpp render_scene.cpp preview.cpp)
