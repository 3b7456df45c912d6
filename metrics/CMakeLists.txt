# libpercept_metrics: GLCM, ACE, image-quality metrics (temporal coherence: issue 10).
add_library(percept_metrics
  common/luma_image.cpp
  common/registry.cpp
  io/read_luma.cpp
  glcm/displacements.cpp
  glcm/glcm.cpp
  glcm/triple_pass.cpp
  glcm/pass_plan.cpp
  glcm/pair_range.cpp
  glcm/haralick.cpp
  glcm/ace.cpp
  iqa/plane.cpp
  iqa/psnr.cpp
  iqa/ssim.cpp
  iqa/uqi.cpp
  iqa/vifp.cpp
  iqa/vif.cpp
  iqa/steerable_pyramid.cpp
  iqa/sp5_filters.cpp
  iqa/spatial_steerable_pyramid.cpp
  iqa/wsnr.cpp
  iqa/nqm.cpp
  iqa/wavelet97.cpp
  iqa/vsnr.cpp
  batch/manifest_pairs.cpp
  batch/run_batch.cpp
  cli/register.cpp
  cli/glcm_command.cpp
  cli/ace_command.cpp
  cli/quality_commands.cpp
  cli/batch_command.cpp)
target_include_directories(percept_metrics PUBLIC include)
target_link_libraries(percept_metrics
  PUBLIC percept_core percept_formats
  PRIVATE percept_warnings OpenImageIO::OpenImageIO opencv_core Eigen3::Eigen
  Threads::Threads)
add_subdirectory(temporal)
