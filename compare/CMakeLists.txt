# compare: both methods' results on common sections, and their agreement (docs/compare.md).
add_library(compare_lib
  csv_table.cpp
  run_results.cpp
  time_average.cpp
  profile.cpp
  metrics.cpp
  comparison.cpp
  snapshot.cpp
  writers.cpp
)
target_link_libraries(compare_lib PUBLIC mps)

# compare runs once per comparison: -O1 (mps/CMakeLists.txt), about half the compile time.
set_source_files_properties(csv_table.cpp run_results.cpp time_average.cpp profile.cpp metrics.cpp comparison.cpp snapshot.cpp
  writers.cpp main.cpp PROPERTIES COMPILE_OPTIONS $<$<CONFIG:Release>:-O1>)

add_executable(compare_cli main.cpp)
set_target_properties(compare_cli PROPERTIES OUTPUT_NAME compare)
target_link_libraries(compare_cli PRIVATE compare_lib CLI11::CLI11)
