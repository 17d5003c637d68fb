cmake_minimum_required(VERSION 3.16)
project(crossquad LANGUAGES CXX)

# One file, two targets (../shared/DESIGN.md):
#   native      crossquad_core (static library), crossquad_tests (GoogleTest, CTest),
#               crossquad_bench (native timing tool), crossquad_layout_picture (debugging)
#   Emscripten  crossquad.mjs + crossquad.wasm (ES module, Embind), from the same core
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(CROSSQUAD_SANITIZE "Build native tests with AddressSanitizer and UBSan" OFF)

# Eigen from Debian's libeigen3-dev. Under the Emscripten toolchain the find root is
# the sysroot, so look outside it (header-only, no -I/usr/include added).
find_package(Eigen3 3.3 REQUIRED NO_MODULE NO_CMAKE_FIND_ROOT_PATH)

file(GLOB_RECURSE CROSSQUAD_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(crossquad_core STATIC ${CROSSQUAD_CORE_SOURCES})
target_include_directories(crossquad_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(crossquad_core PUBLIC Eigen3::Eigen)
if(NOT MSVC)
  target_compile_options(crossquad_core PRIVATE -Wall -Wextra -Wpedantic)
endif()

if(EMSCRIPTEN)
  # Native WebAssembly exceptions on every TU and the link: without an exception flag
  # C++ catch blocks never run (TOOLCHAIN.md section 3, P7); the bindings catch every
  # exception and return it as a value (pattern 1). Not -fexceptions: its JavaScript
  # exception handling wraps every call that may throw in a JS trampoline (invoke_*),
  # a round trip out of WebAssembly and back per call, and makes the module 20% larger
  # (1,189 KB against 956 KB). Node 20 and the browsers of the demo (Chromium 95+,
  # Firefox 100+, Safari 15.2+) run native exceptions.
  target_compile_options(crossquad_core PUBLIC -fwasm-exceptions)
  add_executable(crossquad_wasm bindings/embind.cpp)
  target_link_libraries(crossquad_wasm PRIVATE crossquad_core)
  set_target_properties(crossquad_wasm PROPERTIES OUTPUT_NAME crossquad SUFFIX ".mjs")
  # ENVIRONMENT=web,worker plus the pre-js is what loads in Node 20 too (P4, P5).
  # DYNAMIC_EXECUTION=0: Embind's glue without new Function / eval, so the library runs
  # under a Content-Security-Policy without 'unsafe-eval' (tests/e2e checks that).
  target_link_options(crossquad_wasm PRIVATE --bind -fwasm-exceptions
    -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createCrossquadModule
    -sENVIRONMENT=web,worker
    -sALLOW_MEMORY_GROWTH=1 -sMAXIMUM_MEMORY=2GB
    -sDYNAMIC_EXECUTION=0
    --pre-js ${CMAKE_CURRENT_SOURCE_DIR}/bindings/node-wasm-binary.pre.js)
  set_property(TARGET crossquad_wasm APPEND PROPERTY LINK_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/bindings/node-wasm-binary.pre.js)
  add_custom_command(TARGET crossquad_wasm POST_BUILD COMMAND ${CMAKE_COMMAND} -E copy_if_different
    ${CMAKE_CURRENT_SOURCE_DIR}/bindings/crossquad.d.mts $<TARGET_FILE_DIR:crossquad_wasm>/crossquad.d.mts)
else()
  if(CROSSQUAD_SANITIZE)
    target_compile_options(crossquad_core PUBLIC -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    target_link_options(crossquad_core PUBLIC -fsanitize=address,undefined)
  endif()
  find_package(GTest REQUIRED)
  enable_testing()
  file(GLOB CROSSQUAD_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/cpp/*.cpp)
  add_executable(crossquad_tests ${CROSSQUAD_TEST_SOURCES})
  target_link_libraries(crossquad_tests PRIVATE crossquad_core GTest::gtest GTest::gtest_main)
  target_compile_definitions(crossquad_tests PRIVATE CROSSQUAD_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  include(GoogleTest)
  gtest_discover_tests(crossquad_tests DISCOVERY_TIMEOUT 60)

  file(GLOB CROSSQUAD_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/native/*.cpp)
  if(CROSSQUAD_BENCH_SOURCES)
    add_executable(crossquad_bench ${CROSSQUAD_BENCH_SOURCES})
    target_link_libraries(crossquad_bench PRIVATE crossquad_core)
  endif()
  # Debugging aid: the layout picture of a crossquad-mesh file (tools/layout_picture.cpp).
  add_executable(crossquad_layout_picture tools/layout_picture.cpp)
  target_link_libraries(crossquad_layout_picture PRIVATE crossquad_core)
endif()
