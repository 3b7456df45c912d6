# Stylization methods behind one interface, created by name (registry.cpp).
target_sources(percept_render PRIVATE registry.cpp plain_method.cpp
  pattern_spec.cpp pattern_method.cpp
  shower_door.cpp texture_mapping.cpp solid_noise.cpp solid_texture.cpp
  similarity_fit.cpp dynamic_2d.cpp npr_gabor_noise.cpp npr_gabor.cpp
  advection_sequence.cpp advection.cpp gbuffer_pattern.cpp)
