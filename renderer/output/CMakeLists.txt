# Output: PNG/EXR through OpenImageIO, video through ffmpeg, SHA-256, the manifest.
target_sources(percept_render PRIVATE image_io.cpp process.cpp video.cpp sha256.cpp manifest.cpp)
target_link_libraries(percept_render PRIVATE OpenImageIO::OpenImageIO OpenSSL::Crypto)
