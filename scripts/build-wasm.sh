#!/usr/bin/env bash
# npm run build:wasm: the C++ twin compiled by Debian's emscripten (3.1.6) to WebGL2, for the
# viewer's ?core=wasm. Writes public/wasm/valo-native.{js,wasm}; the shaders in shaders/ are
# embedded, so the twin reads the very files the TS core uses.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v em++ >/dev/null; then
  echo "build:wasm needs emscripten: apt-get install -y emscripten (or run: bash scripts/setup.sh test)" >&2
  exit 1
fi
out=public/wasm
inc=build/wasm/include
mkdir -p "$out" "$inc"
# Header-only libraries from Debian, without the rest of /usr/include (which is not emscripten's).
for lib in glm nlohmann stb; do ln -sfn "/usr/include/$lib" "$inc/$lib"; done
src=native/src
sources=(
  gl/shader_source.cpp gl/program.cpp gl/buffer.cpp gl/vertex_array.cpp gl/framebuffer.cpp gl/state.cpp
  gl/texture.cpp image/bc.cpp image/etc.cpp image/mipmaps.cpp image/decode.cpp image/compress.cpp
  scene/math.cpp scene/bounds.cpp scene/node.cpp scene/camera.cpp scene/curve.cpp scene/transform_rig.cpp
  scene/clip.cpp scene/deform.cpp scene/animation_player.cpp scene/primitives.cpp scene/staging.cpp
  render/frame_uniforms.cpp render/renderer.cpp render/modes.cpp render/frustum.cpp render/wireframe.cpp render/programs.cpp
  render/resources.cpp render/draw_list.cpp render/draw_paths.cpp render/height_map.cpp render/shadows.cpp
  format/valo_file.cpp app/viewer.cpp app/options.cpp app/web_main.cpp
)
# Rebuild only when a source, header or shader is newer than the module.
if [ -f "$out/valo-native.js" ] && [ -z "$(find native/src shaders scripts/build-wasm.sh -newer "$out/valo-native.js" -type f | head -1)" ]; then
  echo "public/wasm/valo-native.js is up to date"
  exit 0
fi
export NODE_PATH=/usr/share/nodejs
# Exceptions on: the core reports bad files and shaders with typed errors the page shows.
em++ -std=c++17 -O2 -fexceptions -Wall -Wextra -I"$src" -I"$inc" -DGLM_FORCE_PURE -DVALO_SHADER_DIR='"/shaders"' \
  "${sources[@]/#/$src/}" \
  -fexceptions -sUSE_WEBGL2=1 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2 -sALLOW_MEMORY_GROWTH=1 \
  -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createValoNative -sENVIRONMENT=web \
  -sEXPORTED_FUNCTIONS=_valo_create,_valo_load,_valo_pose,_valo_error,_valo_set_camera,_valo_set_view,_valo_render,_valo_stat,_malloc,_free \
  -sEXPORTED_RUNTIME_METHODS=ccall,cwrap,HEAPU8,UTF8ToString,stringToUTF8,lengthBytesUTF8 \
  --embed-file shaders@/shaders \
  -o "$out/valo-native.js"
echo "wrote $out/valo-native.js and valo-native.wasm"
