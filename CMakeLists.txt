cmake_minimum_required(VERSION 3.25)
project(mend VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 23)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(MEND_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MEND_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(MEND_BUILD_TESTS "Build the test suites" ON)
option(MEND_BUILD_BENCH "Build the benchmarks" ON)

add_compile_options(-Wall -Wextra -Wpedantic -Wno-missing-field-initializers)  # designated initialisers rely on defaults
if(MEND_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# One library: every module's sources under src/<module>/ (globbed so modules can grow independently).
file(GLOB_RECURSE MEND_LIB_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
add_library(mendlib STATIC ${MEND_LIB_SOURCES})
target_include_directories(mendlib PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(mendlib PUBLIC yaml-cpp nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(mendlib PUBLIC MEND_VERSION="${PROJECT_VERSION}")

# The command-line tool: one binary, sub-commands self-register from apps/mend/cmd_*.cpp.
file(GLOB MEND_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/mend/*.cpp)
add_executable(mend ${MEND_APP_SOURCES})
target_link_libraries(mend PRIVATE mendlib CLI11::CLI11)

if(MEND_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MEND_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MEND_FUZZ)
  add_subdirectory(fuzz)
endif()
