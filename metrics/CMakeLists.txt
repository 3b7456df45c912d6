# libpercept_metrics: GLCM, ACE, image-quality metrics (temporal coherence: issue 10, in
# temporal/). It reads PNG and EXR itself; OpenCV's DFT and OpenImageIO's other formats sit in
# two dlopen'ed modules next to the executables (docs/architecture.md, "How verbs are loaded").
add_library(percept_metrics
  common/luma_image.cpp
  common/registry.cpp
  io/read_luma.cpp
  io/png_reader.cpp
  io/exr_reader.cpp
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
  iqa/dft.cpp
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
  PRIVATE percept_warnings PNG::PNG OpenEXR::OpenEXR Eigen3::Eigen Threads::Threads)

# The modules, built beside the executables (build/release/cli; installed in libexec/percept).
add_library(percept_metrics_dft MODULE iqa/dft_module.cpp)
target_link_libraries(percept_metrics_dft PRIVATE opencv_core percept_warnings)
add_library(percept_metrics_oiio MODULE io/oiio_module.cpp)
target_include_directories(percept_metrics_oiio PRIVATE include)  # RawImage, header only
target_link_libraries(percept_metrics_oiio PRIVATE OpenImageIO::OpenImageIO percept_warnings)
foreach(module percept_metrics_dft percept_metrics_oiio)
  string(REPLACE "_" "-" file ${module})
  set_target_properties(${module} PROPERTIES PREFIX "" OUTPUT_NAME ${file}
                        LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/cli
                        CXX_VISIBILITY_PRESET hidden)
  add_dependencies(percept_metrics ${module})  # whatever links the metrics finds them built
endforeach()
install(TARGETS percept_metrics_dft percept_metrics_oiio
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/percept)
add_subdirectory(temporal)
