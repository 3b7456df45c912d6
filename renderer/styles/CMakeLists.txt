# Styles of thesis appendix B: thresholds, x-toon maps, compositing, the final colour pass.
target_sources(percept_render PRIVATE style.cpp)
