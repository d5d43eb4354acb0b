# Benchmarks, not tests: each reports against a baseline measured in the same run.
find_package(benchmark REQUIRED)
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(TARGET starling_learn)
  # The learning benchmarks' same-run baseline: a LibTorch matrix product (matmul_baseline.hpp).
  find_package(Torch REQUIRED)
  add_library(starling_bench_baseline STATIC matmul_baseline.cpp)
  target_compile_options(starling_bench_baseline PRIVATE ${STARLING_WARNINGS})
  target_include_directories(starling_bench_baseline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(starling_bench_baseline SYSTEM PRIVATE ${TORCH_INCLUDE_DIRS})
  target_link_libraries(starling_bench_baseline PUBLIC starling_learn PRIVATE ${TORCH_LIBRARIES})
endif()
foreach(src ${bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${STARLING_WARNINGS})
  target_link_libraries(${name} PRIVATE starling_drivers starling_seam benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE STARLING_SOURCE_DIR="${STARLING_SOURCE_DIR}")
  if(name MATCHES "^learn_" AND TARGET starling_learn)
    target_link_libraries(${name} PRIVATE starling_learn starling_bench_baseline)
    target_compile_definitions(${name} PRIVATE STARLING_BENCH_LEARN=1)
  endif()
endforeach()

# Not a benchmark: prints the drive-feel rows of docs/observation.md ("Vehicle dynamics compared
# with MetaDrive") from the model itself. `cmake --build build --target drive_feel && build/bench/drive_feel`
add_executable(drive_feel drive_feel.cpp)
target_compile_options(drive_feel PRIVATE ${STARLING_WARNINGS})
target_link_libraries(drive_feel PRIVATE starling_env)
