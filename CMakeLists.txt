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
find_package(SQLite3 REQUIRED)
find_package(CURL REQUIRED)
# cpp-httplib (Debian libcpp-httplib-dev): the HTTP clients and loopback servers of the tests and benchmarks.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
pkg_check_modules(BROTLI REQUIRED IMPORTED_TARGET GLOBAL libbrotlidec libbrotlienc)
find_package(ZLIB REQUIRED)
find_package(OpenSSL REQUIRED)

# The library: one static target per module under src/<module>/, linked in dependency order. A module compiles
# against its own include root and those of the modules it links, nothing else: each root is
# build/layers/<module>/, holding only the link mend/<module> -> include/mend/<module>. So an include that runs
# the wrong way (say <mend/schedule/planner.hpp> in the procedure module) fails with "No such file or directory"
# (tests/layers/ checks that it does). Third-party libraries are linked only where they are used.
set(MEND_LAYERS_DIR ${PROJECT_BINARY_DIR}/layers)
function(mend_module name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "DEPENDS;USES")
  set(target mend_${name})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  add_library(${target} STATIC ${sources})
  set(root ${MEND_LAYERS_DIR}/${name})
  file(MAKE_DIRECTORY ${root}/mend)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/include/mend/${name} ${root}/mend/${name} SYMBOLIC)
  target_include_directories(${target} PUBLIC ${root})
  list(TRANSFORM arg_DEPENDS PREPEND mend_ OUTPUT_VARIABLE module_deps)
  target_link_libraries(${target} PUBLIC ${module_deps} PRIVATE ${arg_USES})
  # For builds outside CMake's compiler (the fuzz targets): the module's own sources, include root and
  # libraries, and the modules it needs, itself last.
  set(closure)
  foreach(dep IN LISTS arg_DEPENDS)
    get_property(known GLOBAL PROPERTY MEND_MODULES)
    if(NOT dep IN_LIST known)
      message(FATAL_ERROR "module ${name} depends on ${dep}, which is not declared before it")
    endif()
    get_property(dep_closure GLOBAL PROPERTY MEND_MODULE_${dep}_CLOSURE)
    list(APPEND closure ${dep_closure})
  endforeach()
  list(APPEND closure ${name})
  list(REMOVE_DUPLICATES closure)
  set_property(GLOBAL APPEND PROPERTY MEND_MODULES ${name})
  set_property(GLOBAL PROPERTY MEND_MODULE_${name}_SOURCES ${sources})
  set_property(GLOBAL PROPERTY MEND_MODULE_${name}_ROOT ${root})
  set_property(GLOBAL PROPERTY MEND_MODULE_${name}_USES ${arg_USES})
  set_property(GLOBAL PROPERTY MEND_MODULE_${name}_CLOSURE ${closure})
endfunction()

mend_module(model)
mend_module(schedule    DEPENDS model)
mend_module(llm         DEPENDS model USES CURL::libcurl nlohmann_json::nlohmann_json)
mend_module(procedure   DEPENDS model USES nlohmann_json::nlohmann_json)
mend_module(io          DEPENDS model schedule USES yaml-cpp nlohmann_json::nlohmann_json)
mend_module(check       DEPENDS model schedule)
mend_module(export      DEPENDS model)
mend_module(viz         DEPENDS model schedule)
mend_module(contingency DEPENDS model procedure schedule)
mend_module(generate    DEPENDS model procedure schedule llm)
mend_module(repository  DEPENDS model procedure generate USES SQLite::SQLite3)
mend_module(execute     DEPENDS model schedule procedure contingency generate repository USES nlohmann_json::nlohmann_json)
mend_module(evaluate    DEPENDS model procedure schedule contingency generate repository execute)
mend_module(report      DEPENDS model schedule procedure io contingency generate repository execute)
target_link_libraries(mend_report PUBLIC nlohmann_json::nlohmann_json)  # its header hands out nlohmann::json
# The use cases every front end calls (the command line, the console): typed requests in, typed results out.
mend_module(usecase     DEPENDS model schedule procedure io check contingency llm generate repository execute evaluate viz report)
mend_module(serve       DEPENDS model schedule procedure contingency generate repository execute io viz report usecase
                        USES nlohmann_json::nlohmann_json Threads::Threads)

# Every folder under src/ is a module declared above, so none is left out of the layering.
get_property(MEND_MODULES GLOBAL PROPERTY MEND_MODULES)
file(GLOB MEND_SOURCE_FOLDERS LIST_DIRECTORIES true RELATIVE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/src/*)
foreach(folder IN LISTS MEND_SOURCE_FOLDERS)
  if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/src/${folder} AND NOT folder IN_LIST MEND_MODULES)
    message(FATAL_ERROR "src/${folder} is not a module: declare it with mend_module(${folder} DEPENDS ...) in CMakeLists.txt")
  endif()
endforeach()

# Convenience for the front ends, tests and benchmarks, which use every module.
add_library(mendlib INTERFACE)
list(TRANSFORM MEND_MODULES PREPEND mend_ OUTPUT_VARIABLE MEND_MODULE_TARGETS)
target_link_libraries(mendlib INTERFACE ${MEND_MODULE_TARGETS} Threads::Threads)

# The command-line tool: one binary, sub-commands self-register from apps/mend/cmd_*.cpp.
file(GLOB MEND_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/mend/*.cpp)
add_executable(mend ${MEND_APP_SOURCES})
target_link_libraries(mend PRIVATE mendlib CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(mend PRIVATE MEND_VERSION="${PROJECT_VERSION}" MEND_WEB_DIR="${PROJECT_SOURCE_DIR}/web")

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
