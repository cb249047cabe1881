cmake_minimum_required(VERSION 3.20)
project(valo_native LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
find_package(GTest REQUIRED)
find_package(glm REQUIRED)
find_package(PNG REQUIRED)
find_package(SDL2 REQUIRED)
find_package(nlohmann_json REQUIRED)
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)

# The GLSL files are shared with the TypeScript core; the twin reads them from ../shaders.
set(VALO_SHADER_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shaders")

add_library(valo_core
  src/gl/shader_source.cpp
  src/gl/program.cpp
  src/gl/egl_context.cpp
  src/gl/buffer.cpp
  src/gl/vertex_array.cpp
  src/gl/framebuffer.cpp
  src/gl/state.cpp
  src/gl/texture.cpp
  src/gl/bc.cpp
  src/gl/etc.cpp
  src/gl/mipmaps.cpp
  src/gl/image.cpp
  src/scene/math.cpp
  src/scene/bounds.cpp
  src/scene/node.cpp
  src/scene/camera.cpp
  src/scene/orbit_controls.cpp
  src/render/frame_uniforms.cpp
  src/render/renderer.cpp
  src/render/height_map.cpp
  src/format/valo_file.cpp
  src/fbx/assimp_scene.cpp
  src/app/viewer.cpp
  src/app/options.cpp
)
target_include_directories(valo_core PUBLIC src)
target_link_libraries(valo_core PUBLIC PkgConfig::EPOXY PkgConfig::EGL glm::glm PNG::PNG nlohmann_json::nlohmann_json PkgConfig::ASSIMP)
target_compile_options(valo_core PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(valo_core PUBLIC VALO_SHADER_DIR="${VALO_SHADER_DIR}" VALO_NATIVE_SHADER_DIR="${CMAKE_CURRENT_SOURCE_DIR}/shaders")

add_executable(valo-native-render src/app/valo_native_render.cpp)
target_link_libraries(valo-native-render PRIVATE valo_core)
add_executable(valo-tess-capture src/app/valo_tess_capture.cpp)
target_link_libraries(valo-tess-capture PRIVATE valo_core)
add_executable(valo-tess-bench src/app/valo_tess_bench.cpp)
target_link_libraries(valo-tess-bench PRIVATE valo_core)
add_executable(valo-native src/app/valo_native.cpp)
target_link_libraries(valo-native PRIVATE valo_core SDL2::SDL2)

enable_testing()
add_executable(valo_tests tests/shader_source_test.cpp tests/program_test.cpp tests/stages_test.cpp tests/draw_test.cpp tests/state_test.cpp
  tests/scene_test.cpp tests/valo_file_test.cpp tests/renderer_test.cpp tests/bc_test.cpp)
target_link_libraries(valo_tests PRIVATE valo_core GTest::gtest GTest::gtest_main)
target_compile_definitions(valo_tests PRIVATE VALO_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/../tests/browser/fixtures" VALO_PUBLIC="${CMAKE_CURRENT_SOURCE_DIR}/../public")
include(GoogleTest)
gtest_discover_tests(valo_tests)
# 16 patches at level 2: equal spacing makes 6 triangles of each.
add_test(NAME valo-tess-bench.CountsTheGeneratedTriangles COMMAND valo-tess-bench --patches 16 --level 2 --frames 1)
set_tests_properties(valo-tess-bench.CountsTheGeneratedTriangles PROPERTIES PASS_REGULAR_EXPRESSION "\"trianglesPerFrame\":96,")
