# One static library per layer; the dependency arrows below are the architecture.
#   core <- geom <- sim (libsumo) <- scenario <- env <- drivers
#   core <- attack;  env + attack <- seam;  core <- store (SQLite);  seam + store + detect <- learn (LibTorch) <- cli
#   env <- detect (the defender's detectors: scores from poses, speeds and sampled actions) <- cli
#   core <- sweep (grid files, process pool) <- cli
#   sim <- gui (libtraci: replays in a separate sumo-gui process) <- cli
#   store <- report (statistics, tables, plots of `starling report`; no SQLite, no LibTorch) <- cli
function(starling_layer name)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(srcs)
    add_library(starling_${name} STATIC ${srcs})
  else()
    add_library(starling_${name} INTERFACE)
  endif()
  get_target_property(kind starling_${name} TYPE)
  if(kind STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(starling_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
  else()
    target_include_directories(starling_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(starling_${name} PRIVATE ${STARLING_WARNINGS})
  endif()
endfunction()

# target_link_libraries that also works while a layer has no sources yet (an INTERFACE library).
function(starling_link name)
  get_target_property(kind starling_${name} TYPE)
  if(kind STREQUAL "INTERFACE_LIBRARY")
    list(REMOVE_ITEM ARGN PUBLIC PRIVATE)
    target_link_libraries(starling_${name} INTERFACE ${ARGN})
  else()
    target_link_libraries(starling_${name} ${ARGN})
  endif()
endfunction()

starling_layer(core)
starling_link(core PUBLIC Eigen3::Eigen)

starling_layer(geom)
starling_link(geom PUBLIC starling_core)

# The bridge is the only code that includes libsumo.
starling_layer(sim)
starling_link(sim PUBLIC starling_geom PRIVATE SUMO::libsumocpp)

starling_layer(scenario)
starling_link(scenario PUBLIC starling_sim Boost::program_options)

starling_layer(env)
starling_link(env PUBLIC starling_scenario starling_geom)

# The defender's detectors: pure scores over poses and actions (no SUMO, no LibTorch, no SQLite).
starling_layer(detect)
starling_link(detect PUBLIC starling_env)

starling_layer(drivers)
starling_link(drivers PUBLIC starling_env)

starling_layer(attack)
starling_link(attack PUBLIC starling_core)

# The seam: propose, attack, execute.
starling_layer(seam)
starling_link(seam PUBLIC starling_env starling_attack)

# The replay client is the only code that includes libtraci (sumo-gui runs in its own process).
starling_layer(gui)
starling_link(gui PUBLIC starling_core PRIVATE starling_sim SUMO::libtracicpp)

# The run store is the only code that includes SQLite.
starling_layer(store)
starling_link(store PUBLIC starling_core PRIVATE SQLite::SQLite3)

# Grid files and the process pool of `starling sweep`.
starling_layer(sweep)
starling_link(sweep PUBLIC starling_core)

# The report: statistics and output of `starling report`, reading the store through its plain structs.
starling_layer(report)
starling_link(report PUBLIC starling_store)

if(STARLING_WITH_TORCH)
  find_package(Torch REQUIRED)
  # The learning layer is the only code that includes LibTorch.
  starling_layer(learn)
  # zlib: checkpoint integrity recomputes the CRC-32 of every record of the torch archive.
  find_package(ZLIB REQUIRED)
  starling_link(learn PUBLIC starling_seam starling_store starling_detect PRIVATE ${TORCH_LIBRARIES} ZLIB::ZLIB)
  target_include_directories(starling_learn SYSTEM PRIVATE ${TORCH_INCLUDE_DIRS})
  # The tanh and head kernels pass vectors between always-inlined helpers (learn/lanes.hpp): no
  # call crosses an ABI, so GCC's note that AVX vector arguments changed ABI does not apply.
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/learn/fast_tanh.cpp ${CMAKE_CURRENT_SOURCE_DIR}/learn/head_kernels.cpp
                              PROPERTIES COMPILE_OPTIONS "-Wno-psabi")
  # The flat optimiser loops vectorise only without errno; no contraction keeps every clone equal.
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/learn/flat_adam.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-ffp-contract=off")
endif()

file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(starling ${cli_srcs})
target_compile_options(starling PRIVATE ${STARLING_WARNINGS})
add_dependencies(starling git_commit)
target_include_directories(starling PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(starling PRIVATE starling_drivers starling_detect starling_seam starling_store starling_sweep starling_gui starling_report Boost::program_options)
if(STARLING_WITH_TORCH)
  target_link_libraries(starling PRIVATE starling_learn)
  target_compile_definitions(starling PRIVATE STARLING_WITH_TORCH=1)
endif()
