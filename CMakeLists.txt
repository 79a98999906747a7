cmake_minimum_required(VERSION 3.18)
project(uvswarm VERSION 0.1.0 LANGUAGES CXX)

option(UVSWARM_BUILD_PYTHON "Build the pybind11 extension uvswarm._core" ON)
option(UVSWARM_BUILD_TESTS "Build the C++ test executables (ctest)" OFF)
option(UVSWARM_BUILD_BENCH "Build the C++ micro-benchmarks" OFF)
option(UVSWARM_SANITIZE "Build with -fsanitize=address,undefined,float-cast-overflow" OFF)
option(UVSWARM_SANITIZE_THREAD "Build with -fsanitize=thread (ThreadSanitizer)" OFF)
# pybind11 links the module with -flto by default. The bindings are thin wrappers over the
# static core (compiled without LTO), so LTO buys nothing measurable at run time but costs a
# serial link of minutes on a 2-core machine (README "Install time"): off unless asked for.
option(UVSWARM_LTO "Link the Python module with LTO (pybind11's default)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(Boost 1.71 REQUIRED CONFIG)
find_package(fcl 0.7 REQUIRED CONFIG)
find_package(ompl 1.5 REQUIRED CONFIG)
find_package(Threads REQUIRED)
# HMAC-SHA256 of state messages (message_auth.cpp): the system's OpenSSL libcrypto, a
# well-reviewed implementation with constant-time compare (no home-made cryptography).
find_package(OpenSSL 1.1 REQUIRED COMPONENTS Crypto)

# OMPL's config exports variables only, and OMPL_LIBRARIES names Boost dev symlinks
# that need extra -dev packages (BUILD-NOTES trap 1): link libompl.so alone.
find_library(UVSWARM_OMPL_LIBRARY NAMES ompl HINTS ${OMPL_LIBRARY_DIRS} REQUIRED)
add_library(uvswarm_ompl INTERFACE)
target_include_directories(uvswarm_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(uvswarm_ompl INTERFACE ${UVSWARM_OMPL_LIBRARY})

file(GLOB UVSWARM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/src/*.cpp)
add_library(uvswarm_core STATIC ${UVSWARM_CORE_SOURCES})
target_include_directories(uvswarm_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cpp/include)
target_link_libraries(uvswarm_core PUBLIC Eigen3::Eigen Boost::headers fcl uvswarm_ompl Threads::Threads
                      OpenSSL::Crypto)
set_target_properties(uvswarm_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(uvswarm_core PRIVATE -Wall -Wextra -Wpedantic)
# Unity build of the many small core units (each is mostly the parse of Eigen, FCL and the
# project headers): batches of 8; the units that instantiate the filters stay alone so that
# they compile in parallel (README "Install time"). -DCMAKE_UNITY_BUILD=OFF builds unit by unit.
option(UVSWARM_UNITY "Unity build of the small core units" ON)
if(UVSWARM_UNITY)
  set_target_properties(uvswarm_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  set_source_files_properties(
    ${CMAKE_CURRENT_SOURCE_DIR}/cpp/src/ca_ukf2.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cpp/src/ca_ukf3.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/cpp/src/ctrv_ukf.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cpp/src/ctra_ukf.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/cpp/src/imm.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cpp/src/imm_tracker.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/cpp/src/track_manager.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cpp/src/ca_linear.cpp
    PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()
# `make sanitize` / `make tsan` (README, Development): every finding aborts the test (no recover).
if(UVSWARM_SANITIZE)
  set(UVSWARM_SAN_FLAGS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all)
  target_compile_options(uvswarm_core PUBLIC ${UVSWARM_SAN_FLAGS} -fno-omit-frame-pointer)
  target_link_options(uvswarm_core PUBLIC ${UVSWARM_SAN_FLAGS})
endif()
if(UVSWARM_SANITIZE_THREAD)
  target_compile_options(uvswarm_core PUBLIC -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(uvswarm_core PUBLIC -fsanitize=thread)
endif()

if(UVSWARM_BUILD_PYTHON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  if(NOT UVSWARM_LTO AND NOT DEFINED CMAKE_INTERPROCEDURAL_OPTIMIZATION)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)  # pybind11_add_module then adds no -flto
  endif()
  # A kept build tree (make's build/wheel) may cache the pybind11 of an earlier isolated
  # build environment that pip has deleted since: look it up again.
  if(pybind11_DIR AND NOT EXISTS "${pybind11_DIR}")
    unset(pybind11_DIR CACHE)
  endif()
  if(NOT pybind11_DIR)
    execute_process(COMMAND ${Python_EXECUTABLE} -m pybind11 --cmakedir
                    OUTPUT_VARIABLE pybind11_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
  endif()
  find_package(pybind11 2.10 REQUIRED CONFIG)
  file(GLOB UVSWARM_BIND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bindings/*.cpp)
  pybind11_add_module(_core ${UVSWARM_BIND_SOURCES})
  target_link_libraries(_core PRIVATE uvswarm_core)
  target_compile_options(_core PRIVATE -Wall -Wextra)
  # The bindings are thin wrappers (argument conversion, GIL release, calls into the -O3 core,
  # where the ukf / imm / ct filters are instantiated once: ca_ukf*.cpp, imm.cpp, ct*_ukf.cpp).
  # At -O3, GCC's back end on pybind11 code is a third of the module's compile time and buys
  # nothing measurable at run time (README "Install time"), so they are compiled at -O1.
  set(UVSWARM_BINDINGS_OPT "-O1" CACHE STRING "Optimisation flag of the binding units (not Debug)")
  target_compile_options(_core PRIVATE $<$<NOT:$<CONFIG:Debug>>:${UVSWARM_BINDINGS_OPT}>)
  target_compile_definitions(_core PRIVATE UVSWARM_VERSION="${PROJECT_VERSION}")
  # Unity build of the binding units in two groups of about equal compile time, so they still
  # use both cores: each unit spends ~10 s parsing pybind11 and Eigen before its own code.
  if(UVSWARM_UNITY)
    set_target_properties(_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
    set(_bind ${CMAKE_CURRENT_SOURCE_DIR}/bindings)
    set_source_files_properties(${_bind}/bind_ukf.cpp ${_bind}/bind_sim.cpp ${_bind}/bind_auth.cpp
      ${_bind}/bind_fence.cpp ${_bind}/bind_scale.cpp ${_bind}/module.cpp
      PROPERTIES UNITY_GROUP bind_a)
    set_source_files_properties(${_bind}/bind_predict.cpp ${_bind}/bind_planner.cpp
      ${_bind}/bind_channel.cpp ${_bind}/bind_common.cpp ${_bind}/bind_orca.cpp
      ${_bind}/bind_sweep.cpp PROPERTIES UNITY_GROUP bind_b)
  endif()
  install(TARGETS _core DESTINATION uvswarm)
endif()

if(UVSWARM_BUILD_TESTS)
  enable_testing()
  file(GLOB UVSWARM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpp/tests/test_*.cpp)
  foreach(src ${UVSWARM_TEST_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE uvswarm_core)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cpp/tests)
    target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic)
    add_test(NAME ${name} COMMAND ${name})
  endforeach()
endif()

if(UVSWARM_BUILD_BENCH)
  file(GLOB UVSWARM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  foreach(src ${UVSWARM_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE uvswarm_core)
  endforeach()
endif()
