cmake_minimum_required(VERSION 3.20)
project(valo_native LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# AddressSanitizer and UBSan on every target (a RelWithDebInfo build gives readable reports):
#   cmake -S native -B build/native-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVALO_SANITIZE=ON
option(VALO_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(VALO_SANITIZE)
  set(VALO_SANITIZE_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_options(${VALO_SANITIZE_FLAGS})
  add_link_options(${VALO_SANITIZE_FLAGS})
  add_compile_definitions(VALO_SANITIZE=1)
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
find_package(ZLIB REQUIRED)

# ufbx reads FBX for the twin (docs/native.md says why it replaced Assimp there): one C file,
# vendored as released (third_party/ufbx/README.md), built without the project's warnings.
add_library(ufbx STATIC third_party/ufbx/ufbx.c)
target_include_directories(ufbx SYSTEM PUBLIC third_party/ufbx)
set_target_properties(ufbx PROPERTIES C_STANDARD 99 POSITION_INDEPENDENT_CODE ON)
# The parts of ufbx valo does not call are left out (smaller and quicker to build).
target_compile_definitions(ufbx PRIVATE UFBX_NO_GEOMETRY_CACHE UFBX_NO_ANIMATION_BAKING UFBX_NO_SCENE_EVALUATION UFBX_NO_FORMAT_OBJ UFBX_NO_INDEX_GENERATION)
if(VALO_SANITIZE)
  # ufbx's bit reader relies on x86-64 shifts wrapping; UFBX_UBSAN is its own switch that
  # masks them, so UBSan reports only real faults. -O1 halves the sanitized compile.
  target_compile_definitions(ufbx PRIVATE UFBX_UBSAN)
  target_compile_options(ufbx PRIVATE -O1)
elseif(CMAKE_BUILD_TYPE STREQUAL "Debug")
  target_compile_options(ufbx PRIVATE -O1)
endif()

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
  src/image/bc.cpp
  src/image/etc.cpp
  src/image/mipmaps.cpp
  src/image/decode.cpp
  src/image/compress.cpp
  src/scene/math.cpp
  src/scene/bounds.cpp
  src/scene/node.cpp
  src/scene/camera.cpp
  src/scene/orbit_controls.cpp
  src/scene/curve.cpp
  src/scene/transform_rig.cpp
  src/scene/clip.cpp
  src/scene/deform.cpp
  src/scene/animation_player.cpp
  src/scene/primitives.cpp
  src/scene/staging.cpp
  src/render/frame_uniforms.cpp
  src/render/renderer.cpp
  src/render/modes.cpp
  src/render/frustum.cpp
  src/render/wireframe.cpp
  src/render/programs.cpp
  src/render/resources.cpp
  src/render/draw_list.cpp
  src/render/draw_paths.cpp
  src/render/height_map.cpp
  src/render/shadows.cpp
  src/format/valo_file.cpp
  src/fbx/fbx_check.cpp
  src/fbx/assimp_scene.cpp
  src/fbx/axes.cpp
  src/fbx/convert.cpp
  src/fbx/textures.cpp
  src/fbx/weld.cpp
  src/app/viewer.cpp
  src/app/options.cpp
)
target_include_directories(valo_core PUBLIC src)
target_link_libraries(valo_core PUBLIC PkgConfig::EPOXY PkgConfig::EGL glm::glm PNG::PNG nlohmann_json::nlohmann_json PkgConfig::ASSIMP ZLIB::ZLIB ufbx)
target_compile_options(valo_core PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(valo_core PUBLIC VALO_SHADER_DIR="${VALO_SHADER_DIR}" VALO_NATIVE_SHADER_DIR="${CMAKE_CURRENT_SOURCE_DIR}/shaders")

add_executable(valo-native-render src/app/valo_native_render.cpp)
target_link_libraries(valo-native-render PRIVATE valo_core)
add_executable(valo-native-info src/app/valo_native_info.cpp)
target_link_libraries(valo-native-info PRIVATE valo_core)
add_executable(valo-tess-capture src/app/valo_tess_capture.cpp)
target_link_libraries(valo-tess-capture PRIVATE valo_core)
add_executable(valo-tess-bench src/app/valo_tess_bench.cpp)
target_link_libraries(valo-tess-bench PRIVATE valo_core)
add_executable(valo-native src/app/valo_native.cpp)
target_link_libraries(valo-native PRIVATE valo_core SDL2::SDL2)
add_executable(valo-fuzz-target src/app/valo_fuzz_target.cpp)
target_link_libraries(valo-fuzz-target PRIVATE valo_core)
target_compile_options(valo-fuzz-target PRIVATE -Wall -Wextra -Wpedantic)
# sanitizer/lsan.supp, compiled into the fuzz target's __lsan_default_suppressions(): the
# harness's children honour it whatever their environment.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/lsan.supp" VALO_LSAN_SUPPRESSIONS)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/lsan.supp")
file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/generated/lsan_suppressions.h"
  CONTENT "// Generated by native/CMakeLists.txt from native/sanitizer/lsan.supp.\n#pragma once\nconstexpr const char* kValoLsanSuppressions = R\"valo_lsan(@VALO_LSAN_SUPPRESSIONS@)valo_lsan\";\n" @ONLY)
target_include_directories(valo-fuzz-target PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")

enable_testing()
add_executable(valo_tests tests/shader_source_test.cpp tests/program_test.cpp tests/stages_test.cpp tests/draw_test.cpp tests/state_test.cpp
  tests/scene_test.cpp tests/valo_file_test.cpp tests/renderer_test.cpp tests/bc_test.cpp tests/fbx_check_test.cpp tests/curve_test.cpp tests/shadows_test.cpp tests/textures_test.cpp)
target_link_libraries(valo_tests PRIVATE valo_core GTest::gtest GTest::gtest_main)
target_compile_definitions(valo_tests PRIVATE VALO_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/../tests/gl/fixtures" VALO_PUBLIC="${CMAKE_CURRENT_SOURCE_DIR}/../public" VALO_VECTORS="${CMAKE_CURRENT_SOURCE_DIR}/../tests/vectors")
include(GoogleTest)
# The sanitizer build's tests: eglTerminate unloads Mesa's DRI driver, and LeakSanitizer then
# reports what the driver's globals held (its one-time initialisation) as leaked, with
# "<unknown module>" frames that no suppression can name. Preloading the driver keeps it
# mapped, so its globals are scanned and nothing is reported; libasan must come first.
# sanitizer/lsan.supp holds the third-party leaks that are suppressed, each with its reason.
set(VALO_TEST_ENV "")
if(VALO_SANITIZE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE VALO_LIBASAN OUTPUT_STRIP_TRAILING_WHITESPACE)
  find_file(VALO_MESA_DRIVER swrast_dri.so PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri /usr/lib64/dri /usr/lib/dri NO_DEFAULT_PATH)
  set(VALO_TEST_ENV "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/lsan.supp")
  if(VALO_MESA_DRIVER)
    list(APPEND VALO_TEST_ENV "LD_PRELOAD=${VALO_LIBASAN} ${VALO_MESA_DRIVER}")
  else()
    message(WARNING "swrast_dri.so not found: the sanitizer build's GL tests may report Mesa's driver globals as leaks")
  endif()
endif()
gtest_discover_tests(valo_tests TEST_LIST VALO_GTESTS)
if(VALO_SANITIZE)
  # After discovery (PROPERTIES would split the two variables into separate arguments).
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/valo_tests_environment.cmake" "set_tests_properties(\${VALO_GTESTS} PROPERTIES ENVIRONMENT [==[${VALO_TEST_ENV}]==])\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${CMAKE_CURRENT_BINARY_DIR}/valo_tests_environment.cmake")
endif()
# The fuzz target's verdicts: real inputs, and test-only targets that crash, hang, throw,
# flood stderr or (in the sanitizer build) trip ASan, UBSan and LSan.
add_executable(valo_fuzz_selftest src/app/valo_fuzz_target.cpp)
target_link_libraries(valo_fuzz_selftest PRIVATE valo_core)
target_include_directories(valo_fuzz_selftest PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_compile_definitions(valo_fuzz_selftest PRIVATE VALO_FUZZ_SELF_TEST=1)
function(valo_fuzz_test name exe target input expect)
  add_test(NAME valo-fuzz-target.${name} COMMAND sh -c "printf '%s\\n' \"$1\" | \"$0\" --target ${target} --timeout-ms 3000" $<TARGET_FILE:${exe}> "${input}")
  set_tests_properties(valo-fuzz-target.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${expect}" ENVIRONMENT "${VALO_TEST_ENV}")
endfunction()
set(VALO_DEFAULT "${CMAKE_CURRENT_SOURCE_DIR}/../public/default")
valo_fuzz_test(ReadsTheDefaultValo valo-fuzz-target valo "${VALO_DEFAULT}/valo-default.valo" "valo-default.valo\tok\t15 nodes, 7 meshes, 174 triangles")
valo_fuzz_test(ReadsTheDefaultFbx valo-fuzz-target fbx "${VALO_DEFAULT}/valo-default.fbx" "valo-default.fbx\tok\t")
valo_fuzz_test(RefusesAFbxAsValo valo-fuzz-target valo "${VALO_DEFAULT}/valo-default.fbx" "\terror:VALO_NOT_VALO\t")
valo_fuzz_test(DecodesTheDefaultTga valo-fuzz-target image "${VALO_DEFAULT}/crate.tga" "crate.tga\tok\t")
valo_fuzz_test(RefusesAFbxAsImage valo-fuzz-target image "${VALO_DEFAULT}/valo-default.fbx" "\terror:IMAGE_DECODE\t")
valo_fuzz_test(MissingFile valo-fuzz-target valo "${VALO_DEFAULT}/no-such-file.valo" "\terror:FILE_READ\t")
valo_fuzz_test(EmptyPath valo-fuzz-target fbx "" "^\terror:FILE_READ\t")
valo_fuzz_test(Directory valo-fuzz-target fbx "${VALO_DEFAULT}" "\terror:FILE_READ\t.*not a regular file")
valo_fuzz_test(Exception valo_fuzz_selftest self-throw x "^x\texception\tthrown on purpose\n$")
valo_fuzz_test(Abort valo_fuzz_selftest self-abort x "^x\tcrash\tSIGABRT")
valo_fuzz_test(Hang valo_fuzz_selftest self-hang x "^x\thang\tno verdict after 3000 ms")
valo_fuzz_test(NoisyStderr valo_fuzz_selftest self-noisy x "^x\tok\tnoisy\n$")
if(VALO_SANITIZE)
  valo_fuzz_test(Segv valo_fuzz_selftest self-segv x "^x\tsanitizer\tERROR: AddressSanitizer: SEGV")
  valo_fuzz_test(HeapOverflow valo_fuzz_selftest self-heap-overflow x "^x\tsanitizer\tERROR: AddressSanitizer: heap-buffer-overflow")
  valo_fuzz_test(UndefinedBehaviour valo_fuzz_selftest self-ub x "^x\tsanitizer\t.*runtime error: signed integer overflow")
  valo_fuzz_test(Leak valo_fuzz_selftest self-leak x "^x\tsanitizer\tERROR: LeakSanitizer: detected memory leaks")
  # Assimp's own leak is suppressed by the copy of lsan.supp compiled into the target, with
  # no LSAN_OPTIONS naming the file (as the fuzz harness runs it).
  valo_fuzz_test(AssimpLeakSuppressed valo_fuzz_selftest self-assimp-leak x "^x\tok\tAssimp refused it: ")
  set_tests_properties(valo-fuzz-target.AssimpLeakSuppressed PROPERTIES ENVIRONMENT "LSAN_OPTIONS=")
else()
  valo_fuzz_test(Segv valo_fuzz_selftest self-segv x "^x\tcrash\tSIGSEGV")
endif()

# 16 patches at level 2: equal spacing makes 6 triangles of each.
add_test(NAME valo-tess-bench.CountsTheGeneratedTriangles COMMAND valo-tess-bench --patches 16 --level 2 --frames 1)
set_tests_properties(valo-tess-bench.CountsTheGeneratedTriangles PROPERTIES PASS_REGULAR_EXPRESSION "\"trianglesPerFrame\":96," ENVIRONMENT "${VALO_TEST_ENV}")
