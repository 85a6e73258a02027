cmake_minimum_required(VERSION 3.22)
project(chute VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-fno-math-errno)  # sqrt inline, no errno branch; results unchanged
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(CHUTE_NATIVE "Tune for this CPU (-march=native)" ON)
option(CHUTE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(CHUTE_NATIVE AND NOT CHUTE_SANITIZE)
  add_compile_options(-march=native)
endif()
if(CHUTE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C HL)  # HL: dimension scales (H5DS)
find_package(tomlplusplus REQUIRED)

# The build's identity (git describe --dirty), refreshed at every build: sim/src/io/version.hpp.
set(CHUTE_STAMP ${CMAKE_BINARY_DIR}/generated/chute_stamp.hpp)
add_custom_target(chute_stamp
                  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CHUTE_STAMP}
                          -P ${CMAKE_SOURCE_DIR}/sim/cmake/stamp.cmake
                  BYPRODUCTS ${CHUTE_STAMP} COMMENT "stamping git describe --dirty")

file(GLOB_RECURSE CHUTE_SOURCES CONFIGURE_DEPENDS sim/src/*.cpp)
add_library(chute_lib STATIC ${CHUTE_SOURCES})
target_include_directories(chute_lib PUBLIC sim/src ${HDF5_INCLUDE_DIRS})
target_include_directories(chute_lib PRIVATE ${CMAKE_BINARY_DIR}/generated)
add_dependencies(chute_lib chute_stamp)
target_link_libraries(chute_lib PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus
                      ${HDF5_HL_LIBRARIES} ${HDF5_C_LIBRARIES})
target_compile_definitions(chute_lib PUBLIC CHUTE_VERSION="${PROJECT_VERSION}"
                           ${HDF5_C_DEFINITIONS})

add_executable(chute sim/apps/chute.cpp)
target_link_libraries(chute PRIVATE chute_lib)

enable_testing()
find_package(GTest REQUIRED)
file(GLOB_RECURSE CHUTE_TEST_SOURCES CONFIGURE_DEPENDS sim/tests/*.cpp)
add_executable(chute_tests ${CHUTE_TEST_SOURCES})
target_link_libraries(chute_tests PRIVATE chute_lib GTest::gtest_main)
target_compile_definitions(chute_tests PRIVATE CHUTE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           CHUTE_BINARY="$<TARGET_FILE:chute>")
include(GoogleTest)
gtest_discover_tests(chute_tests DISCOVERY_TIMEOUT 60)

file(GLOB CHUTE_BENCH_SOURCES CONFIGURE_DEPENDS sim/bench/*.cpp)
if(CHUTE_BENCH_SOURCES)
  add_executable(chute_bench ${CHUTE_BENCH_SOURCES})
  target_link_libraries(chute_bench PRIVATE chute_lib)
endif()
