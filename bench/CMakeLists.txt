# Benchmarks: each bench/*.cpp is one program; `make bench` builds and runs them all.
file(GLOB MEND_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${MEND_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(bench_${name} ${source})
  target_link_libraries(bench_${name} PRIVATE mendlib)
  target_compile_definitions(bench_${name} PRIVATE MEND_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
                                                   MEND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
# The console's load benchmark talks HTTP to the server it runs.
target_link_libraries(bench_console_load PRIVATE PkgConfig::HTTPLIB PkgConfig::BROTLI ZLIB::ZLIB OpenSSL::SSL
                                                  OpenSSL::Crypto nlohmann_json::nlohmann_json)
# The flexible job-shop benchmark reads the instances' index (instances.json).
target_link_libraries(bench_fjsp PRIVATE nlohmann_json::nlohmann_json)
