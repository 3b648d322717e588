add_library(mps
  lattice.cpp
  neighbour_search.cpp
  scene.cpp
  scene_keys.cpp
  geometry.cpp
  solver.cpp
  models/builtin.cpp
  models/viscous_hold.cpp
  schemes/weakly_compressible.cpp
  schemes/semi_implicit.cpp
  operators/pressure_poisson_amg.cpp
  health.cpp
  boundaries/inflow.cpp
  boundaries/outflow.cpp
  observers/observers.cpp
  observers/fluid_fraction.cpp
  observers/sections.cpp
  io/h5.cpp
  io/snapshot_writer.cpp
  io/checkpoint.cpp
  io/run_record.cpp
  io/atomic_file.cpp
  io/probe_log.cpp
  run.cpp
  machine_scaling.cpp
)
target_include_directories(mps PUBLIC ${CMAKE_SOURCE_DIR})
target_include_directories(mps SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(mps PUBLIC OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json Eigen3::Eigen hwy::hwy ${HDF5_C_LIBRARIES})
# hypre (the semi-implicit scheme's algebraic multigrid) and the MPI it is built on, in one file
set_source_files_properties(operators/pressure_poisson_amg.cpp PROPERTIES INCLUDE_DIRECTORIES "${HYPRE_INCLUDE_DIR}"
  COMPILE_DEFINITIONS "OMPI_SKIP_MPICXX;MPICH_SKIP_MPICXX")  # MPI's C interface only
target_link_libraries(mps PRIVATE ${HYPRE_LIBRARY} MPI::MPI_C)
target_compile_definitions(mps PUBLIC WEIRLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}" WEIRLAB_BINARY_DIR="${CMAKE_BINARY_DIR}")

# The files that run once per run or per output (the command line, the scene, the start lattice,
# the run loop, the files written, the section profiles) build at -O1: about half their compile
# time and the same results, since no optimisation level reorders floating point without
# -ffast-math. The step's files keep -O3.
set_source_files_properties(main.cpp scene.cpp scene_keys.cpp geometry.cpp lattice.cpp run.cpp observers/sections.cpp
  io/h5.cpp io/snapshot_writer.cpp io/checkpoint.cpp io/run_record.cpp io/atomic_file.cpp io/probe_log.cpp
  PROPERTIES COMPILE_OPTIONS $<$<CONFIG:Release>:-O1>)

add_executable(mps_cli main.cpp)
set_target_properties(mps_cli PROPERTIES OUTPUT_NAME mps)
target_link_libraries(mps_cli PRIVATE mps CLI11::CLI11)
