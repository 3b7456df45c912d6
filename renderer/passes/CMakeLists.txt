# Passes: the scene on the GPU, the G-buffer (with exact motion vectors and masks), outlines.
target_sources(percept_render PRIVATE scene_gpu.cpp gbuffer_pass.cpp outline_pass.cpp buffer_names.cpp)
