# libFuzzer targets for the procedure parsers (MEND_FUZZ=ON). They are built with clang++ whatever compiler
# builds the rest, through custom commands, with -fsanitize=fuzzer,address,undefined. Run one with e.g.
#   build/fuzz/fuzz_code -max_total_time=600 build/fuzz/corpus_code examples/procedures
find_program(MEND_CLANGXX NAMES clang++ clang++-14 REQUIRED)
set(MEND_FUZZ_SOURCES
  ${PROJECT_SOURCE_DIR}/src/model/diagnostic.cpp
  ${PROJECT_SOURCE_DIR}/src/model/number.cpp
  ${PROJECT_SOURCE_DIR}/src/model/text_input.cpp
  ${PROJECT_SOURCE_DIR}/src/model/value.cpp
  ${PROJECT_SOURCE_DIR}/src/procedure/procedure.cpp
  ${PROJECT_SOURCE_DIR}/src/procedure/text.cpp
  ${PROJECT_SOURCE_DIR}/src/procedure/literal.cpp
  ${PROJECT_SOURCE_DIR}/src/procedure/fields.cpp
  ${PROJECT_SOURCE_DIR}/src/procedure/code_syntax.cpp
  ${PROJECT_SOURCE_DIR}/src/procedure/tree_syntax.cpp
  ${PROJECT_SOURCE_DIR}/src/procedure/ops_syntax.cpp
  ${PROJECT_SOURCE_DIR}/src/procedure/extract.cpp)
set(MEND_FUZZ_FLAGS -std=c++2b -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer -Wall -Wextra -Wno-missing-field-initializers
  -isystem ${CMAKE_CURRENT_SOURCE_DIR}/compat -I${PROJECT_SOURCE_DIR}/include -I${PROJECT_SOURCE_DIR}/src/procedure)
foreach(target code tree ops extract)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/fuzz_${target})
  add_custom_command(OUTPUT ${out}
    COMMAND ${MEND_CLANGXX} ${MEND_FUZZ_FLAGS} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${target}.cpp ${MEND_FUZZ_SOURCES} -o ${out}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${target}.cpp ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_common.hpp ${MEND_FUZZ_SOURCES}
    COMMENT "clang++ libFuzzer target fuzz_${target}"
    VERBATIM)
  add_custom_target(fuzz_${target} ALL DEPENDS ${out})
endforeach()
