# Fuzzing the scene parser (clang + libFuzzer). Configure separately:
#   CXX=clang++-14 cmake -S sim/fuzz -B build-fuzz && cmake --build build-fuzz -j2
#   build-fuzz/fuzz_scene -max_total_time=600 sim/fuzz/corpus sim/scenes/tests sim/scenes/paper
cmake_minimum_required(VERSION 3.22)
project(chute_fuzz LANGUAGES C CXX)  # C: FindHDF5 compiles a C probe
set(CMAKE_CXX_STANDARD 20)
find_package(tomlplusplus REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C HL)  # [state] files are read while parsing
set(SRC ${CMAKE_CURRENT_SOURCE_DIR}/..)
file(GLOB SCENE_SOURCES ${SRC}/src/io/scene*.cpp)
add_executable(fuzz_scene fuzz_scene.cpp ${SCENE_SOURCES} ${SRC}/src/io/h5_reader.cpp
                          ${SRC}/src/io/h5_writer.cpp ${SRC}/src/io/output_path.cpp)
target_include_directories(fuzz_scene PRIVATE ${SRC}/src /usr/include/eigen3 ${HDF5_INCLUDE_DIRS})
target_compile_definitions(fuzz_scene PRIVATE ${HDF5_C_DEFINITIONS})
target_compile_options(fuzz_scene PRIVATE -O1 -g -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_scene PRIVATE tomlplusplus::tomlplusplus ${HDF5_HL_LIBRARIES}
                                         ${HDF5_C_LIBRARIES})
