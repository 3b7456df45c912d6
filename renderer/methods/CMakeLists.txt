# Stylization methods behind one interface, created by name (registry.cpp).
target_sources(percept_render PRIVATE registry.cpp plain_method.cpp)
