# Start-up time, RSS and mapped libraries of `percept --version`, `stats kendall-w` and
# `metric psnr` against issue #18's goals (bench/README.md).
add_executable(startup_bench startup_bench.cpp)
target_link_libraries(startup_bench PRIVATE PNG::PNG percept_warnings)
# write_gray_png, shared with startup_libraries_test.
target_include_directories(startup_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(startup_bench PRIVATE PERCEPT_EXECUTABLE="$<TARGET_FILE:percept>")
add_dependencies(startup_bench percept)
