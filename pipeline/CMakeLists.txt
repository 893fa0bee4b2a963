# Campaign manager: library (tested by tests/pipeline) + `campaign` executable.
file(READ ${CMAKE_SOURCE_DIR}/schemas/db_schema.sql SLURRY_DB_SCHEMA)
file(READ ${CMAKE_SOURCE_DIR}/schemas/campaign_spec.yaml SLURRY_CAMPAIGN_SCHEMA)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/embedded_schemas.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_schemas.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_SOURCE_DIR}/schemas/db_schema.sql ${CMAKE_SOURCE_DIR}/schemas/campaign_spec.yaml)

add_library(slurry_pipeline STATIC
  run_schema.cpp campaign_spec.cpp identity.cpp database.cpp executor.cpp executor_slurm.cpp statistics.cpp
  series.cpp benchmarks.cpp table.cpp manager.cpp queries.cpp report.cpp report_plot.cpp report_tank.cpp util.cpp views.cpp progress_view.cpp
  benchmark_export.cpp calibrate.cpp)
target_include_directories(slurry_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/schemas
  ${CMAKE_BINARY_DIR}/generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(slurry_pipeline PUBLIC
  SLURRY_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SLURRY_PIPELINE_VERSION="${PROJECT_VERSION}")
target_link_libraries(slurry_pipeline PUBLIC yaml-cpp SQLite::SQLite3 spdlog::spdlog fmt::fmt)
target_compile_options(slurry_pipeline PRIVATE -Wall -Wextra)

add_executable(campaign main.cpp)
target_link_libraries(campaign PRIVATE slurry_pipeline CLI11::CLI11)
