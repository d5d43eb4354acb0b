# python: the `starling` package for Debian's /usr/bin/python3 (pybind11 from pybind11-dev, numpy
# from python3-numpy). Built into <build>/python/starling: the C++ extension `_core` (env, seam,
# attack and store layers; no LibTorch) and `_policy` (the learning layer) next to the pure-Python modules, so that
# `PYTHONPATH=<build>/python /usr/bin/python3 -c "import starling"` works.
set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for (Debian's)")
find_package(pybind11 CONFIG REQUIRED)

# The layers linked into a shared module are compiled as position-independent code.
foreach(layer core geom sim scenario env attack seam store detect)
  set_target_properties(starling_${layer} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endforeach()

set(STARLING_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/starling)
pybind11_add_module(starling_python MODULE src/module.cpp)
set_target_properties(starling_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${STARLING_PYTHON_DIR})
target_compile_options(starling_python PRIVATE ${STARLING_WARNINGS})
target_link_libraries(starling_python PRIVATE starling_seam starling_store)

# starling._policy: a trained checkpoint's policy (starling.Policy), the only module with the
# learning layer and LibTorch in it, imported when a Policy is first made.
set(starling_python_modules starling_python)
if(STARLING_WITH_TORCH)
  set_target_properties(starling_learn PROPERTIES POSITION_INDEPENDENT_CODE ON)
  pybind11_add_module(starling_python_policy MODULE src/policy_module.cpp)
  set_target_properties(starling_python_policy PROPERTIES OUTPUT_NAME _policy LIBRARY_OUTPUT_DIRECTORY ${STARLING_PYTHON_DIR})
  target_compile_options(starling_python_policy PRIVATE ${STARLING_WARNINGS})
  target_link_libraries(starling_python_policy PRIVATE starling_learn)
  list(APPEND starling_python_modules starling_python_policy)
endif()

file(GLOB starling_py_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/starling/*.py)
set(starling_py_outputs)
foreach(src ${starling_py_sources})
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT ${STARLING_PYTHON_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${STARLING_PYTHON_DIR}/${name}
                     DEPENDS ${src})
  list(APPEND starling_py_outputs ${STARLING_PYTHON_DIR}/${name})
endforeach()
add_custom_target(starling_python_package ALL DEPENDS ${starling_py_outputs} ${starling_python_modules})
