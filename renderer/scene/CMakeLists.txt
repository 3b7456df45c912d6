# Scenes as data: meshes (procedural + OBJ), keyframed curves, camera, the scene JSON reader.
target_sources(percept_render PRIVATE math.cpp mesh.cpp procedural_meshes.cpp pitcher.cpp
  obj_loader.cpp animation.cpp scene.cpp scene_config.cpp)
target_link_libraries(percept_render PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE tinyobjloader::tinyobjloader)
