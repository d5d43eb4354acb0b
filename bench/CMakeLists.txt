# Benchmarks, not tests: each reports against a baseline measured in the same run.
find_package(benchmark REQUIRED)
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${STARLING_WARNINGS})
  target_link_libraries(${name} PRIVATE starling_drivers starling_seam benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE STARLING_SOURCE_DIR="${STARLING_SOURCE_DIR}")
  if(name MATCHES "^learn_" AND TARGET starling_learn)
    target_link_libraries(${name} PRIVATE starling_learn)
    target_compile_definitions(${name} PRIVATE STARLING_BENCH_LEARN=1)
  endif()
endforeach()

# Not a benchmark: prints the drive-feel rows of docs/observation.md ("Vehicle dynamics compared
# with MetaDrive") from the model itself. `cmake --build build --target drive_feel && build/bench/drive_feel`
add_executable(drive_feel drive_feel.cpp)
target_compile_options(drive_feel PRIVATE ${STARLING_WARNINGS})
target_link_libraries(drive_feel PRIVATE starling_env)
