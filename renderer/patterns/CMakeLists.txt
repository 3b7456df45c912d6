# Pattern sources: Gabor noise (2D and solid), the media gallery, fractalization (CPU only).
target_sources(percept_render PRIVATE
  image.cpp
  random.cpp
  tileable_noise.cpp
  gabor_noise.cpp
  poisson_disk.cpp
  fractalize.cpp
  image_io.cpp
  tileability.cpp
  contact_sheet.cpp
  fractalization_stimuli.cpp
  gallery.cpp
  media/media_common.cpp
  media/pigments.cpp
  media/paint.cpp
  media/paper.cpp
  media/hatching.cpp
  media/cross_hatching.cpp
  media/dots.cpp
  media/near_regular.cpp
  media/irregular.cpp
  media/noise.cpp
  media/grid.cpp)
target_include_directories(percept_render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(percept_render PRIVATE OpenImageIO::OpenImageIO Threads::Threads)
