find_package(GTest REQUIRED)
include(GoogleTest)

# Where tests find the authors' reference data and the project's own examples.
set(MEND_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder beside the checkout")
set(MEND_TEST_DEFINITIONS
  MEND_SHARED_DIR="${MEND_SHARED_DIR}"
  MEND_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MEND_BINARY="$<TARGET_FILE:mend>"
  $<$<BOOL:${MEND_SANITIZE}>:MEND_SANITIZED>)  # AddressSanitizer reserves more address space than any cap allows

# One executable per suite folder; the folder name is the CTest label.
function(mend_test_suite label)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${label}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(target mend_${label}_tests)
  add_executable(${target} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cpp)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(${target} PRIVATE mendlib nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE ${MEND_TEST_DEFINITIONS})
  if(NOT label STREQUAL "unit")
    add_dependencies(${target} mend)  # these suites run the binary
  endif()
  gtest_discover_tests(${target}
    PROPERTIES LABELS ${label}
    DISCOVERY_TIMEOUT 60
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

# The loopback Chat Completions server of the LLM tests (cpp-httplib), compiled once: httplib.h is slow to build.
# (cpp-httplib and what it links are found at the top level.)
add_library(mend_test_chat_server STATIC support/chat_server.cpp)
target_include_directories(mend_test_chat_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(mend_test_chat_server
  PUBLIC nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE PkgConfig::HTTPLIB PkgConfig::BROTLI ZLIB::ZLIB OpenSSL::SSL OpenSSL::Crypto)

mend_test_suite(unit)
target_link_libraries(mend_unit_tests PRIVATE mend_test_chat_server)
target_sources(mend_unit_tests PRIVATE support/grammar_samples.cpp)
mend_test_suite(integration)
target_link_libraries(mend_integration_tests PRIVATE mend_test_chat_server
  PkgConfig::HTTPLIB PkgConfig::BROTLI ZLIB::ZLIB OpenSSL::SSL OpenSSL::Crypto)  # console_test's client

# A real inference engine once (tests/engine/): CTest installs node-llama-cpp from npm first (a fixture), then
# runs the test against it; without Node.js both say so and the test is reported skipped.
add_executable(mend_engine_tests engine/llm_engine_test.cpp support/test_support.cpp)
target_include_directories(mend_engine_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(mend_engine_tests PRIVATE mendlib GTest::gtest GTest::gtest_main)
target_compile_definitions(mend_engine_tests PRIVATE ${MEND_TEST_DEFINITIONS})
set(MEND_LLAMA_ENGINE_DIR ${CMAKE_CURRENT_BINARY_DIR}/llama-engine)
add_test(NAME engine.setup COMMAND ${PROJECT_SOURCE_DIR}/scripts/setup-llama-engine ${MEND_LLAMA_ENGINE_DIR})
set_tests_properties(engine.setup PROPERTIES FIXTURES_SETUP llama_engine LABELS engine TIMEOUT 900)
add_test(NAME engine.real_llama_cpp COMMAND mend_engine_tests)
set_tests_properties(engine.real_llama_cpp PROPERTIES
  FIXTURES_REQUIRED llama_engine LABELS engine TIMEOUT 900
  ENVIRONMENT MEND_LLAMA_ENGINE_DIR=${MEND_LLAMA_ENGINE_DIR}
  SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
mend_test_suite(scenario)
mend_test_suite(slow)

# The console in a real browser (tests/browser/): CTest installs playwright-core from npm first (a fixture),
# then drives Debian's chromium through a review; screenshots go to browser-artifacts/. Skipped, with the
# reason, without Node.js 20+ or chromium.
set(MEND_BROWSER_DIR ${CMAKE_CURRENT_BINARY_DIR}/browser)
add_test(NAME browser.setup COMMAND ${PROJECT_SOURCE_DIR}/scripts/setup-browser-test ${MEND_BROWSER_DIR})
set_tests_properties(browser.setup PROPERTIES FIXTURES_SETUP browser LABELS browser TIMEOUT 600)
add_test(NAME browser.console
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser/run ${MEND_BROWSER_DIR} $<TARGET_FILE:mend> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/browser-artifacts)
set_tests_properties(browser.console PROPERTIES FIXTURES_REQUIRED browser LABELS browser TIMEOUT 300
  SKIP_RETURN_CODE 77 PASS_REGULAR_EXPRESSION "browser test: passed")

# The build enforces the layers: the same include of the planner compiles in the contingency module, which
# depends on the schedule module, and fails in the procedure module, which does not.
foreach(module IN ITEMS contingency procedure)
  add_library(mend_layer_probe_${module} OBJECT EXCLUDE_FROM_ALL layers/includes_planner.cpp)
  target_link_libraries(mend_layer_probe_${module} PRIVATE mend_${module})
  add_test(NAME layers.${module}_includes_planner
    COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target mend_layer_probe_${module})
  set_tests_properties(layers.${module}_includes_planner PROPERTIES LABELS layers RESOURCE_LOCK mend_build_tree)
endforeach()
set_tests_properties(layers.procedure_includes_planner PROPERTIES
  PASS_REGULAR_EXPRESSION "mend/schedule/planner.hpp: No such file or directory")

# docs/robustness.md is a table of commands with their exit codes and messages: every row is run.
add_test(NAME docs.robustness_table
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/check-robustness-table $<TARGET_FILE:mend>
          ${PROJECT_SOURCE_DIR}/docs/robustness.md ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.robustness_table PROPERTIES LABELS docs TIMEOUT 900
  PASS_REGULAR_EXPRESSION "robustness table: [1-9][0-9]* passed, 0 failed"
  ENVIRONMENT "MEND_SANITIZED=$<BOOL:${MEND_SANITIZE}>")

# The repository tests read and write the SQLite file directly too (an older schema, rows the API refuses).
target_link_libraries(mend_unit_tests PRIVATE SQLite::SQLite3)
