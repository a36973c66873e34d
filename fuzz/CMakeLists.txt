# libFuzzer targets (MEND_FUZZ=ON), each on the module whose readers it tries: the procedure parsers, the
# io readers (cells, state, schedules, contingencies), the LLM client's answer reader and the console. They are built with clang++ whatever compiler builds the
# rest, through custom commands, with -fsanitize=fuzzer,address,undefined; each module's sources, include root
# and libraries come from its mend_module() declaration, so a target compiles exactly the modules it links.
# Run one with a memory cap, e.g.
#   build/fuzz/fuzz_code -rss_limit_mb=2048 -max_total_time=600 build/fuzz/corpus/code fuzz/seeds/code
# `fuzz_replay` (a test) runs every target over fuzz/regressions/<target>/, the inputs that once failed.
find_program(MEND_CLANGXX NAMES clang++ clang++-14 REQUIRED)
set(MEND_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
set(MEND_FUZZ_FLAGS -std=c++2b -g -O1 ${MEND_FUZZ_SANITIZERS} -Wall -Wextra -Wno-missing-field-initializers
  -isystem ${CMAKE_CURRENT_SOURCE_DIR}/compat)

# The compile options that the libraries `modules` use ask of their users (pkg-config's -D flags), in `out`.
function(mend_fuzz_use_flags out modules)
  set(flags)
  foreach(needed IN LISTS modules)
    get_property(uses GLOBAL PROPERTY MEND_MODULE_${needed}_USES)
    foreach(use IN LISTS uses)
      get_target_property(options ${use} INTERFACE_COMPILE_OPTIONS)
      if(options)
        list(APPEND flags ${options})
      endif()
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES flags)
  set(${out} ${flags} PARENT_SCOPE)
endfunction()

# One object per source of a module, compiled with clang++ for fuzzing; one custom target drives them so that
# the fuzz programs that share a module do not compile it twice.
function(mend_fuzz_objects module)
  get_property(sources GLOBAL PROPERTY MEND_MODULE_${module}_SOURCES)
  get_property(closure GLOBAL PROPERTY MEND_MODULE_${module}_CLOSURE)
  set(includes)
  foreach(needed IN LISTS closure)
    get_property(root GLOBAL PROPERTY MEND_MODULE_${needed}_ROOT)
    list(APPEND includes -I${root})
  endforeach()
  mend_fuzz_use_flags(use_flags "${closure}")
  set(objects)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/objects/${module})
  foreach(source IN LISTS sources)
    get_filename_component(stem ${source} NAME_WE)
    set(object ${CMAKE_CURRENT_BINARY_DIR}/objects/${module}/${stem}.o)
    add_custom_command(OUTPUT ${object}
      COMMAND ${MEND_CLANGXX} ${MEND_FUZZ_FLAGS} -fsanitize=fuzzer-no-link ${use_flags} ${includes}
              -MD -MF ${object}.d -c ${source} -o ${object}
      DEPENDS ${source}
      DEPFILE ${object}.d
      COMMENT "clang++ (fuzz) ${module}/${stem}.cpp"
      VERBATIM)
    list(APPEND objects ${object})
  endforeach()
  add_custom_target(fuzz_objects_${module} DEPENDS ${objects})
  set_property(GLOBAL PROPERTY MEND_FUZZ_${module}_OBJECTS ${objects})
endfunction()

get_property(MEND_MODULES GLOBAL PROPERTY MEND_MODULES)
foreach(module IN LISTS MEND_MODULES)
  mend_fuzz_objects(${module})
endforeach()

file(GLOB MEND_FUZZ_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)

# fuzz_<name> from fuzz_<name>.cpp, linked with `module` and every module it depends on.
set(MEND_FUZZ_TARGETS)
function(mend_fuzz_target name module)
  get_property(closure GLOBAL PROPERTY MEND_MODULE_${module}_CLOSURE)
  set(includes)
  set(objects)
  set(libraries)
  foreach(needed IN LISTS closure)
    get_property(root GLOBAL PROPERTY MEND_MODULE_${needed}_ROOT)
    get_property(module_objects GLOBAL PROPERTY MEND_FUZZ_${needed}_OBJECTS)
    get_property(uses GLOBAL PROPERTY MEND_MODULE_${needed}_USES)
    list(APPEND includes -I${root})
    list(APPEND objects ${module_objects})
    foreach(use IN LISTS uses)
      get_target_property(type ${use} TYPE)
      if(NOT type STREQUAL "INTERFACE_LIBRARY")
        list(APPEND libraries $<TARGET_LINKER_FILE:${use}>)
      else()
        # pkg-config's imported targets are interfaces that name the library files themselves.
        get_target_property(linked ${use} INTERFACE_LINK_LIBRARIES)
        if(linked)
          list(APPEND libraries ${linked})
        endif()
      endif()
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES libraries)
  mend_fuzz_use_flags(use_flags "${closure}")
  set(source ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/fuzz_${name})
  add_custom_command(OUTPUT ${out}
    COMMAND ${MEND_CLANGXX} ${MEND_FUZZ_FLAGS} -fsanitize=fuzzer ${use_flags} ${includes}
            -DMEND_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ${source} ${objects} ${libraries} -o ${out}
    DEPENDS ${source} ${MEND_FUZZ_HEADERS} ${objects}
    COMMENT "clang++ libFuzzer target fuzz_${name}"
    VERBATIM)
  add_custom_target(fuzz_${name} ALL DEPENDS ${out})
  foreach(needed IN LISTS closure)
    add_dependencies(fuzz_${name} fuzz_objects_${needed})
  endforeach()
  set(MEND_FUZZ_TARGETS ${MEND_FUZZ_TARGETS} ${name} PARENT_SCOPE)
endfunction()

# The procedure parsers (round-trip oracle in fuzz_common.hpp).
mend_fuzz_target(code procedure)
mend_fuzz_target(tree procedure)
mend_fuzz_target(ops procedure)
mend_fuzz_target(extract procedure)
# The readers of the io module (fuzz_io.hpp: files on disk, the example cell as context).
mend_fuzz_target(cell_yaml io)
mend_fuzz_target(cell_json io)
mend_fuzz_target(cell_authors io)
mend_fuzz_target(state io)
mend_fuzz_target(schedule_json io)
mend_fuzz_target(schedule_csv io)
mend_fuzz_target(contingency io)
mend_fuzz_target(scenario io)
# The LLM client's reader of Chat Completions replies (what a server reports is quoted without the key).
mend_fuzz_target(llm_answer llm)
# The console's HTTP server, over loopback (raw requests; no 5xx, still answering).
mend_fuzz_target(console serve)

# Every input that once made a target fail is replayed by that target (libFuzzer runs files given as
# arguments once each, and exits non-zero when one fails).
if(MEND_BUILD_TESTS)
  foreach(name IN LISTS MEND_FUZZ_TARGETS)
    set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    if(IS_DIRECTORY ${regressions})
      file(GLOB inputs CONFIGURE_DEPENDS ${regressions}/*)
      add_test(NAME fuzz_replay.${name} COMMAND ${CMAKE_CURRENT_BINARY_DIR}/fuzz_${name} -rss_limit_mb=2048 ${inputs})
      set_tests_properties(fuzz_replay.${name} PROPERTIES LABELS fuzz)
    endif()
  endforeach()
endif()
